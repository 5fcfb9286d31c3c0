#include "auvnet/geometry/shape_sources.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/import.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

bool is_mesh_file(const fs::path& path) {
  return fs::is_regular_file(path) && is_mesh_extension(path.extension().string());
}

std::string dashed(const fs::path& relative) {
  std::string name;
  for (const fs::path& part : relative) name += (name.empty() ? "" : "-") + part.string();
  return name;
}

std::vector<fs::path> meshes_in(const fs::path& folder, bool recursive) {
  std::vector<fs::path> files;
  if (recursive) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (is_mesh_file(entry.path())) files.push_back(entry.path());
    }
  } else {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (is_mesh_file(entry.path())) files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ShapeSource> from_folder(const fs::path& root) {
  const std::vector<fs::path> files = meshes_in(root, true);
  std::map<fs::path, int> per_folder;
  for (const fs::path& file : files) ++per_folder[file.parent_path()];
  std::vector<ShapeSource> shapes;
  for (const fs::path& file : files) {
    const fs::path folder = fs::relative(file.parent_path(), root);
    const bool alone = per_folder[file.parent_path()] == 1 && folder != ".";
    const fs::path relative = alone ? folder : fs::relative(file, root).replace_extension();
    shapes.push_back({dashed(relative), file});
  }
  return shapes;
}

std::vector<ShapeSource> from_list(const fs::path& list) {
  std::ifstream in(list);
  if (!in) throw GeometryError(list.string() + ": cannot read the list");
  std::vector<ShapeSource> shapes;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    line.erase(line.find_last_not_of(" \t\r") + 1);
    line.erase(0, line.find_first_not_of(" \t"));
    if (line.empty() || line[0] == '#') continue;
    const fs::path entry = list.parent_path() / line;
    const std::string where = list.string() + ":" + std::to_string(number) + ": ";
    if (is_mesh_file(entry)) {
      shapes.push_back({entry.stem().string(), entry});
    } else if (fs::is_directory(entry)) {
      const std::vector<fs::path> files = meshes_in(entry, false);
      if (files.size() != 1) {
        throw GeometryError(where + "folder '" + line + "' holds " + std::to_string(files.size()) +
                            " mesh files, expected one");
      }
      shapes.push_back({fs::path(line).lexically_normal().filename().string(), files[0]});
    } else {
      throw GeometryError(where + "'" + line + "' is neither a mesh file nor a folder");
    }
  }
  return shapes;
}

}  // namespace

std::vector<ShapeSource> find_shapes(const fs::path& input) {
  std::vector<ShapeSource> shapes;
  if (fs::is_directory(input)) {
    shapes = from_folder(input);
  } else if (fs::is_regular_file(input) && input.extension() == ".txt") {
    shapes = from_list(input);
  } else if (is_mesh_file(input)) {
    shapes.push_back({input.stem().string(), input});
  } else if (!fs::exists(input)) {
    throw GeometryError(input.string() + ": no such file or folder");
  } else {
    throw GeometryError(input.string() + ": not a folder, a .txt list or a mesh file of a known format");
  }
  if (shapes.empty()) throw GeometryError(input.string() + ": no mesh files found");
  std::sort(shapes.begin(), shapes.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (size_t i = 1; i < shapes.size(); ++i) {
    if (shapes[i].name == shapes[i - 1].name) {
      throw GeometryError(input.string() + ": two shapes would both be named '" + shapes[i].name +
                          "' (" + shapes[i - 1].mesh.string() + ", " + shapes[i].mesh.string() + ")");
    }
  }
  return shapes;
}

}  // namespace auvnet::geometry
