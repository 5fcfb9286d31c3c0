#pragma once
// Which mesh files make up a collection, and what each shape is called.
#include <filesystem>
#include <string>
#include <vector>

namespace auvnet::geometry {

struct ShapeSource {
  std::string name;             // unique in the collection; a folder name in the dataset
  std::filesystem::path mesh;
};

// The shapes of `input`, sorted by name:
// - a folder: every mesh file below it. A file alone in its folder is named after the folder
//   (cars/350Z/model.obj -> "350Z"), others after their path without extension ("a-b-chair").
// - a list file (.txt): one mesh file or folder holding one mesh per line, relative to the list's
//   folder; empty lines and lines starting with # are skipped.
// - a mesh file: that one shape, named after the file.
// Throws GeometryError naming the input when it does not exist, holds no mesh, or two shapes
// would get the same name.
std::vector<ShapeSource> find_shapes(const std::filesystem::path& input);

}  // namespace auvnet::geometry
