#include "auvnet/learn/io/fit_new_shapes.h"

#include <nlohmann/json.hpp>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/trained_model.h"
#include "auvnet/learn/io/training_set_file.h"
#include "run_training.h"
#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

FitResult fit_new_shapes(const NewShapesFitOptions& o, const FitCallbacks& callbacks) {
  auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  if (o.epochs < 1) throw LearnError("a fit of new shapes needs at least one epoch");
  // Also refuses the trained run itself as the output: the run is never written.
  if (fs::exists(checkpoint_file(o.out))) throw LearnError(o.out.string() + ": already holds a run; choose another folder");
  const TrainedModel base = load_trained_model(o.run, torch::kCPU);
  LearnPreset preset = base.preset;

  say("loading " + base.dataset.string() + " and " + o.dataset.string());
  std::vector<TrainingShape> shapes = load_training_set(base.dataset);
  const std::vector<TrainingShape> added = load_training_set(o.dataset);
  check_training_set(added, preset.model, o.dataset);
  const size_t copies = o.copies > 0 ? static_cast<size_t>(o.copies) : std::max<size_t>(1, shapes.size() / added.size());
  for (const TrainingShape& shape : added) {
    for (size_t c = 0; c < copies; ++c) {
      shapes.push_back(shape);  // the copies share the tensors
      shapes.back().textured = o.textured;
    }
  }

  // The run's last stage, as long as asked, its prior off as at the end of training.
  Stage last = preset.schedule.stages.back();
  last.epochs = o.epochs;
  last.weights.prior = 0.0;
  last.prior_epochs = -1;
  TrainingOptions training = preset.training;
  training.seed = o.seed;
  training.freeze_generators = true;
  Trainer trainer(preset.model, training, Schedule{{last}}, std::move(shapes), o.device);
  trainer.load_model(checkpoint_file(o.run));

  fs::create_directories(o.out);
  write_text(preset_copy(o.out), preset.text);
  const nlohmann::json settings = {
      {"format", "auvnet-run"}, {"version", 1}, {"dataset", fs::absolute(o.dataset).lexically_normal().string()},
      {"preset", preset.name}, {"epochs_scale", 1.0}, {"seed", o.seed},
      {"fitted_on", {{"run", fs::absolute(o.run).lexically_normal().string()}, {"epochs", o.epochs},
                     {"copies", copies}, {"textured", o.textured}}}};
  write_text(o.out / "run.json", settings.dump(2) + "\n");
  write_text(o.out / "losses.jsonl", "");
  say(std::to_string(added.size()) + " new shapes x " + std::to_string(copies) + " beside " +
      std::to_string(trainer.shapes().size() - added.size() * copies) + " training shapes, " + std::to_string(o.epochs) +
      " epochs of the last stage, generators fixed" + (o.textured ? "" : ", no colour loss for the new shapes"));
  // The previews show the new shapes (the first copy of each, on the trainer's device).
  std::vector<TrainingShape> shown;
  const size_t first_new = trainer.shapes().size() - added.size() * copies;
  for (size_t i = 0; i < std::min<size_t>(4, added.size()); ++i) shown.push_back(trainer.shapes()[first_new + i * copies]);
  return train_run(trainer, preset, o.out, shown, callbacks);
}

}  // namespace auvnet::learn
