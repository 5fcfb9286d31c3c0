#include "auvnet/learn/io/fit.h"

#include <sstream>
#include <vector>
#include <nlohmann/json.hpp>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/preset_file.h"
#include "auvnet/learn/io/training_set_file.h"
#include "auvnet/learn/precision.h"
#include "auvnet/geometry/atomic_file.h"
#include "run_files.h"
#include "run_lock.h"
#include "run_training.h"
#include "text_file.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace auvnet::learn {

fs::path checkpoint_file(const fs::path& run) { return run / "checkpoint.pt"; }
fs::path preset_copy(const fs::path& run) { return run / "preset.toml"; }

namespace {

// A new run's settings; `write`: also its files (rank 0, or a fit alone).
RunSettings start_run(const FitOptions& o, const LearnPreset& preset, bool write) {
  if (write && fs::exists(checkpoint_file(o.run))) {
    throw LearnError(o.run.string() + ": already holds a run; continue it with --resume or choose another --out");
  }
  if (o.dataset.empty()) throw LearnError("a new run needs a dataset");
  RunSettings s;
  s.dataset = fs::absolute(o.dataset).lexically_normal();
  s.preset_name = preset.name;
  s.epochs_scale = o.epochs_scale;
  s.seed = o.seed;
  s.min_prior_steps = o.min_prior_steps;
  if (!write) return s;
  fs::create_directories(o.run);
  write_text(preset_copy(o.run), preset.text);
  json settings = {{"format", "auvnet-run"}, {"version", 1}, {"dataset", s.dataset.string()},
                   {"preset", s.preset_name}, {"epochs_scale", s.epochs_scale}, {"seed", s.seed}};
  if (s.min_prior_steps >= 0) settings["min_prior_steps"] = s.min_prior_steps;
  write_text(o.run / "run.json", settings.dump(2) + "\n");
  write_text(o.run / "losses.jsonl", "");
  return s;
}

RunSettings resumed_run(const FitOptions& o) {
  const fs::path file = o.run / "run.json";
  if (!fs::exists(checkpoint_file(o.run))) throw LearnError(o.run.string() + ": no checkpoint to resume from");
  RunSettings s = parse_run_settings(read_text(file), file);
  if (!o.dataset.empty()) s.dataset = o.dataset;
  return s;
}

// Keeps the log lines of the epochs the checkpoint has (a crash may have logged later ones). A
// process killed while appending leaves a torn last line: dropped, as its epoch is redone. A
// damaged line before the last is refused: the log is not the run's.
void trim_log(const fs::path& log, int epochs_done, const std::function<void(const std::string&)>& say) {
  write_text(log, kept_log_lines(fs::exists(log) ? read_text(log) : std::string(), epochs_done, log, say));
}

// What a killed process leaves in the run folder and no later write replaces: the checkpoint's
// temporary file and those of the atomic writers. Called with the run's lock held.
void remove_stale_files(const fs::path& run) {
  std::error_code ignored;
  fs::remove(run / ("." + checkpoint_file(run).filename().string() + ".tmp"), ignored);
  geometry::remove_stale_temporaries(run);
  geometry::remove_stale_temporaries(run / "previews");
}

}  // namespace

FitResult fit(const FitOptions& o, const FitCallbacks& caller) {
  // Joined first, so a rank that cannot reach the others fails before loading anything.
  std::shared_ptr<DataParallel> parallel;
  if (o.group) check_process_group(*o.group);
  if (o.group && o.group->world_size > 1) parallel = std::make_shared<DataParallel>(*o.group);
  const bool writer = !parallel || parallel->rank() == 0;
  FitCallbacks callbacks = caller;
  if (!writer) callbacks.message = nullptr, callbacks.on_step = nullptr, callbacks.on_epoch = nullptr;
  auto say = [&](const std::string& text) {
    if (callbacks.message) callbacks.message(text);
  };
  if (o.resume && !fs::is_directory(o.run)) throw LearnError(o.run.string() + ": no run folder to resume");
  std::optional<RunLock> lock;  // held by the writer until the fit returns or throws
  if (writer) {
    lock.emplace(o.run);
    remove_stale_files(o.run);
  }
  LearnPreset preset;
  RunSettings settings;
  if (o.resume) {
    settings = resumed_run(o);
    preset = parse_learn_preset(read_text(preset_copy(o.run)), preset_copy(o.run));
    preset.name = settings.preset_name;  // the copy's file name is "preset"; report the original
    if (!o.preset.empty() && load_learn_preset(o.preset).text != preset.text) {
      throw LearnError(o.run.string() + ": the run was made with another preset than '" + o.preset + "'");
    }
  } else {
    preset = load_learn_preset(o.preset);
    settings = start_run(o, preset, writer);
  }
  say("loading " + settings.dataset.string());
  std::vector<TrainingShape> shapes = load_training_set(settings.dataset);
  check_training_set(shapes, preset.model, settings.dataset);
  TrainingOptions training = preset.training;
  training.seed = settings.seed;
  training.shapes_per_step = o.shapes_per_step;
  if (settings.min_prior_steps >= 0) training.min_prior_steps = settings.min_prior_steps;
  const Schedule scaled = preset.schedule.scaled(settings.epochs_scale);
  // Steps, not epochs, split the charts: with several shapes a step (ranks, shapes_per_step) an epoch has fewer.
  const Schedule schedule = scaled.with_min_prior_steps(
      training.min_prior_steps,
      steps_per_epoch(static_cast<int>(shapes.size()), shapes_per_update(o.shapes_per_step, parallel.get())));
  for (size_t s = 0; s < schedule.stages.size(); ++s) {
    if (schedule.stages[s].prior_epochs == scaled.stages[s].prior_epochs) continue;
    say(std::string(s == 0 ? "the prior" : "stage " + std::to_string(s + 1) + "'s prior") + " runs " +
        std::to_string(schedule.stages[s].prior_epochs) + " epochs instead of " +
        std::to_string(scaled.stages[s].prior_epochs) + ": at least " + std::to_string(training.min_prior_steps) +
        " steps (min_prior_steps) to split the charts");
  }
  Trainer trainer(preset.model, training, schedule, std::move(shapes), o.device, parallel);
  const fs::path log = o.run / "losses.jsonl";
  if (o.resume) {
    trainer.load(checkpoint_file(o.run));
    if (writer) trim_log(log, trainer.epoch(), say);
    say("resuming at epoch " + std::to_string(trainer.epoch() + 1) + ", step " + std::to_string(trainer.step_in_epoch()));
  }
  say(std::to_string(trainer.shapes().size()) + " shapes, " + std::to_string(trainer.schedule().total_epochs()) +
      " epochs, preset " + preset.name + ", " + precision_name(training.precision) +
      (trainer.shapes_per_update() > 1 ? ", " + std::to_string(trainer.shapes_per_update()) + " shapes per step" +
                                             (parallel ? " over " + std::to_string(parallel->world_size()) + " ranks" : "")
                                       : ""));
  const size_t shown = std::min<size_t>(static_cast<size_t>(std::max(0, o.preview_shapes)), trainer.shapes().size());
  return train_run(trainer, preset, o.run, {trainer.shapes().begin(), trainer.shapes().begin() + shown}, callbacks);
}

}  // namespace auvnet::learn
