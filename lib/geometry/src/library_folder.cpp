#include "library_folder.h"

#include <dlfcn.h>

#include <system_error>

namespace fs = std::filesystem;

namespace auvnet::geometry {

fs::path library_folder() {
  // dladdr maps an address inside this library back to the file it was loaded from.
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&library_folder), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code error;
  const fs::path file = fs::weakly_canonical(fs::path(info.dli_fname), error);
  return error ? fs::path() : file.parent_path();
}

bool running_from_build_tree() {
  std::error_code error;
  const fs::path build = fs::weakly_canonical(fs::path(AUVNET_BUILD_LIBRARY_DIR), error);
  const fs::path here = library_folder();
  return !error && !here.empty() && here == build;
}

}  // namespace auvnet::geometry
