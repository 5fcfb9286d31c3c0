#include "auvnet/geometry/dataset_preset.h"

#include <algorithm>
#include <cstdlib>
#include <toml++/toml.h>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/prior.h"
#include "library_folder.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

std::vector<fs::path> preset_search_path() {
  std::vector<fs::path> folders;
  if (const char* env = std::getenv("AUVNET_CONFIG_DIR")) folders.emplace_back(env);
  if (running_from_build_tree()) {
    folders.emplace_back(AUVNET_SOURCE_CONFIG_DIR);
  } else if (const fs::path lib = library_folder(); !lib.empty()) {
    // The install beside this library first (a moved prefix included), then the configured one.
    folders.push_back((lib / AUVNET_CONFIG_DIR_FROM_LIBRARY).lexically_normal());
  }
  const fs::path installed(AUVNET_INSTALL_CONFIG_DIR);
  if (std::find(folders.begin(), folders.end(), installed) == folders.end()) folders.push_back(installed);
  return folders;
}

fs::path locate_preset(const std::string& name_or_path) {
  if (fs::path(name_or_path).extension() == ".toml") {
    if (!fs::is_regular_file(name_or_path)) throw GeometryError(name_or_path + ": no such preset file");
    return name_or_path;
  }
  std::string searched;
  for (const fs::path& folder : preset_search_path()) {
    const fs::path candidate = folder / (name_or_path + ".toml");
    if (fs::is_regular_file(candidate)) return candidate;
    searched += " " + folder.string();
  }
  throw GeometryError("preset '" + name_or_path + "' not found in:" + searched);
}

namespace {

std::string text_of(const toml::table& table, const char* key, const fs::path& file, bool required) {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    if (required) throw GeometryError(file.string() + ": [dataset] needs the key '" + key + "'");
    return {};
  }
  if (!node->is_string()) throw GeometryError(file.string() + ": [dataset] key '" + key + "' must be a string");
  return node->as_string()->get();
}

Frame frame_of(const std::string& up, const std::string& front, const fs::path& file) {
  try {
    return make_frame(up, front);
  } catch (const GeometryError& e) {
    throw GeometryError(file.string() + ": " + e.what());
  }
}

}  // namespace

DatasetPreset load_dataset_preset(const std::string& name_or_path) {
  const fs::path file = locate_preset(name_or_path);
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw GeometryError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                        std::string(e.description()));
  }
  const toml::table* dataset = root["dataset"].as_table();
  if (dataset == nullptr) throw GeometryError(file.string() + ": no [dataset] table");

  for (const auto& [key, value] : *dataset) {
    static const char* const known[] = {"up", "front", "source_up", "source_front", "prior"};
    if (std::find(std::begin(known), std::end(known), key.str()) == std::end(known)) {
      throw GeometryError(file.string() + ": unknown key '" + std::string(key.str()) +
                          "' in [dataset] (known: up, front, source_up, source_front, prior)");
    }
  }
  DatasetPreset preset;
  preset.name = file.stem().string();
  preset.file = file;
  preset.target = frame_of(text_of(*dataset, "up", file, true), text_of(*dataset, "front", file, true), file);
  const std::string source_up = text_of(*dataset, "source_up", file, false);
  const std::string source_front = text_of(*dataset, "source_front", file, false);
  if (source_up.empty() != source_front.empty()) {
    throw GeometryError(file.string() + ": give both 'source_up' and 'source_front', or neither");
  }
  if (!source_up.empty()) preset.source = frame_of(source_up, source_front, file);
  preset.prior = text_of(*dataset, "prior", file, false);
  if (!preset.prior.empty()) {
    try {
      find_prior(preset.prior);
    } catch (const GeometryError& e) {
      throw GeometryError(file.string() + ": " + e.what());
    }
  }
  return preset;
}

}  // namespace auvnet::geometry
