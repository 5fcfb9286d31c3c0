#pragma once
// Where the running libauvnet_geometry lives, so that data shipped beside it (the presets) is found
// relative to the library itself: an installed copy looks in its own prefix, wherever that was
// moved, and only the build tree's copy looks in the source tree.
#include <filesystem>

namespace auvnet::geometry {

// The folder of the loaded shared library, made canonical; empty if the loader cannot tell.
std::filesystem::path library_folder();

// Whether that folder is the one the build tree wrote the library to (AUVNET_BUILD_LIBRARY_DIR).
bool running_from_build_tree();

}  // namespace auvnet::geometry
