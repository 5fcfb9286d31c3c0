#pragma once
// Texture transfer (the paper's Sec. 3.3): because every shape's chart images are aligned, the
// images of one shape put on another's aligned UVs dress it in the first one's texture.
#include <filesystem>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"

namespace auvnet::texture {

// The shapes exported into `exports` (its sub-folders that hold a model.obj), sorted by name.
// Throws TextureError when `exports` is not a folder.
std::vector<std::string> exported_shapes(const std::filesystem::path& exports);

// Throws TextureError when a name in `names` has no export in `exports`: the message names `what`
// (whose list it is, e.g. "--texture"), the name and every shape that is exported there.
void check_exported(const std::filesystem::path& exports, const std::vector<std::string>& names, const std::string& what);

// Shape `geometry`'s exported mesh (EXPORTS/geometry/model.obj) with the chart images of shape
// `texture` (EXPORTS/texture/chart-K.png). Throws TextureError naming the missing or unreadable
// file.
geometry::Mesh transfer(const std::filesystem::path& exports, const std::string& geometry, const std::string& texture);

// Every geometry-texture hybrid in one mesh: the hybrid of geometries[r] and textures[c] moved to
// row r, column c of a grid in the x-y plane (x to the right, y up; spacing 1.25 times the
// largest extent), the chart images shared by column. Both lists are checked (check_exported)
// before any file is read.
geometry::Mesh transfer_grid(const std::filesystem::path& exports, const std::vector<std::string>& geometries,
                             const std::vector<std::string>& textures);

// Appends `part`'s positions (moved by `offset`), faces, UVs, normals and face materials to `whole`;
// the material indices are kept as they are (the caller owns whole.materials).
void append_mesh(geometry::Mesh& whole, const geometry::Mesh& part, const Eigen::Vector3d& offset);

}  // namespace auvnet::texture
