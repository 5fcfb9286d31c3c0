#pragma once
// The dataset part of a preset (data/configs/NAME.toml, table [dataset]): the frame the learner
// expects shapes in, the axes of the dataset's own files when known, and the prior to store.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "auvnet/geometry/frame.h"

namespace auvnet::geometry {

struct DatasetPreset {
  std::string name;
  std::filesystem::path file;
  Frame target;                // keys `up`, `front`
  std::optional<Frame> source; // keys `source_up`, `source_front` (both or neither)
  std::string prior;           // key `prior`, a name of prior_table(); empty for none
};

// Folders searched for NAME.toml, in order: $AUVNET_CONFIG_DIR; then, for the library in the build
// tree, the source tree's data/configs, and for an installed library the share/auvnet/configs of
// its own prefix (never the source tree); last the configured install's share/auvnet/configs.
std::vector<std::filesystem::path> preset_search_path();

// The file of a preset given by name (searched as above) or by path (anything ending in .toml).
// Throws GeometryError naming the file, or listing the folders searched.
std::filesystem::path locate_preset(const std::string& name_or_path);

// Loads a preset by name (searched as above) or by path (anything ending in .toml). Throws
// GeometryError naming the file and the bad key (unknown keys in [dataset] included), or listing
// the folders searched. Other tables ([model], [training], [[stages]]) are the learner's.
DatasetPreset load_dataset_preset(const std::string& name_or_path);

}  // namespace auvnet::geometry
