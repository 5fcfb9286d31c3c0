#include "auvnet/learn/io/trained_model.h"

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/trainer.h"
#include "run_files.h"
#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

TrainedModel load_trained_model(const fs::path& run, torch::Device device) {
  TrainedModel trained;
  const fs::path settings = run / "run.json";
  trained.dataset = parse_run_settings(read_text(settings), settings).dataset;
  trained.preset = parse_learn_preset(read_text(preset_copy(run)), preset_copy(run));
  trained.model = AuvNet(trained.preset.model);
  trained.epochs_done = load_model_parameters(trained.model, checkpoint_file(run), device);
  trained.model->to(device);
  trained.model->eval();
  return trained;
}

}  // namespace auvnet::learn
