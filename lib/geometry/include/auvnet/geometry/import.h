#pragma once
// Mesh import through Assimp (OBJ+MTL, glTF/GLB, PLY, OFF, FBX, AC3D, STL, COLLADA, ...), textures
// through OpenCV.
#include <filesystem>
#include <functional>
#include <string>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

struct ImportOptions {
  // A texture for materials that name none (e.g. an OBJ without mtllib, as Keenan Crane's Spot).
  std::filesystem::path texture_override;
  // Receives recoverable problems (a missing texture file: the material colour is used instead).
  std::function<void(const std::string&)> warn;
};

// Loads every triangle of every mesh in the file's scene graph, with node transforms applied.
// Throws GeometryError naming the file when it cannot be read or holds no usable triangles.
Mesh load_mesh(const std::filesystem::path& path, const ImportOptions& options = {});

// Loads an image as CV_8UC4 RGBA (grey, RGB and 16-bit images are converted).
// Throws GeometryError naming the file when it cannot be read.
cv::Mat load_texture_rgba(const std::filesystem::path& path);

// True for file extensions load_mesh is meant for (case-insensitive, with the dot: ".obj").
bool is_mesh_extension(const std::string& extension);

}  // namespace auvnet::geometry
