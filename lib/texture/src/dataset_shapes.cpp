#include "dataset_shapes.h"

#include <algorithm>

#include "auvnet/common/names.h"
#include "auvnet/geometry/error.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {

std::vector<geometry::ManifestEntry> dataset_entries(const std::filesystem::path& dataset,
                                                     const std::vector<std::string>& shapes) {
  std::vector<geometry::ManifestEntry> entries;
  try {
    entries = geometry::read_manifest(dataset);
  } catch (const geometry::GeometryError& e) {
    throw TextureError(e.what());
  }
  if (shapes.empty()) return entries;
  std::vector<std::string> names;
  for (const geometry::ManifestEntry& entry : entries) names.push_back(entry.name);
  const std::string problem = unknown_name_message(shapes, names, "shape", "the shapes of " + dataset.string());
  if (!problem.empty()) throw TextureError(problem);
  std::vector<geometry::ManifestEntry> chosen;
  for (const std::string& name : shapes) {
    chosen.push_back(*std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.name == name; }));
  }
  return chosen;
}

}  // namespace auvnet::texture
