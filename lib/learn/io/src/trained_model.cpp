#include "auvnet/learn/io/trained_model.h"

#include <nlohmann/json.hpp>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
#include "auvnet/learn/trainer.h"
#include "text_file.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

TrainedModel load_trained_model(const fs::path& run, torch::Device device) {
  TrainedModel trained;
  const fs::path settings = run / "run.json";
  try {
    trained.dataset = nlohmann::json::parse(read_text(settings)).at("dataset").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw LearnError(settings.string() + ": malformed (" + e.what() + ")");
  }
  trained.preset = parse_learn_preset(read_text(preset_copy(run)), preset_copy(run));
  trained.model = AuvNet(trained.preset.model);
  trained.epochs_done = load_model_parameters(trained.model, checkpoint_file(run), device);
  trained.model->to(device);
  trained.model->eval();
  return trained;
}

}  // namespace auvnet::learn
