#include "auvnet/learn/io/trained_model.h"

#include <nlohmann/json.hpp>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/fit.h"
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
  const fs::path checkpoint = checkpoint_file(run);
  if (!fs::is_regular_file(checkpoint)) throw LearnError(checkpoint.string() + ": no checkpoint");
  try {
    torch::serialize::InputArchive archive, model_archive;
    archive.load_from(checkpoint.string(), device);
    archive.read("model", model_archive);
    trained.model->load(model_archive);
    c10::IValue epoch;
    archive.read("epoch", epoch);
    trained.epochs_done = static_cast<int>(epoch.toInt());
  } catch (const c10::Error& e) {
    throw LearnError(checkpoint.string() + ": not a checkpoint of this preset's model (" + e.what_without_backtrace() +
                     ")");
  }
  trained.model->to(device);
  trained.model->eval();
  return trained;
}

}  // namespace auvnet::learn
