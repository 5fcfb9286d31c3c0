#pragma once
// Synthetic shapes with known answers, and a scratch folder, for the geometry tests.
#include <filesystem>
#include <string>
#include <vector>

#include "auvnet/geometry/mesh.h"
#include "auvnet/geometry/point_cloud.h"

namespace auvnet::test {

// Two disjoint triangles in the z = 0 plane with areas 1 and 3 (faces 0 and 1).
geometry::Mesh two_triangles();

// The unit square [0,1]^2 at z = 0 (two faces, normal +z) with UV = (x, y) and a
// cells x cells checkerboard texture of texels_per_cell^2 texels per cell: cell (i, j)
// (i along u, j along v) is checker_color(i + j).
geometry::Mesh checker_quad(int cells, int texels_per_cell);
Eigen::Vector4f checker_color(int parity);  // RGBA in [0, 1], exactly representable in 8 bits

// An axis-aligned box [lo, hi] with outward-facing triangles (12 faces), no UVs or normals.
geometry::Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// The unit cube box(0, 1) whose top face (z = 1) carries checker_quad(2, texels_per_cell)'s
// texture with UV = (x, y) (material 1); the other faces are untextured grey (material 0).
geometry::Mesh cube_with_textured_top(int texels_per_cell);

// A point or normal written inline, for hand-made point sets.
inline Eigen::RowVector3f v3(float x, float y, float z) { return Eigen::RowVector3f(x, y, z); }

// A point with its normal, for hand-made point sets.
struct Sample {
  Eigen::RowVector3f p;
  Eigen::RowVector3f n;
};

// The points and normals of `samples` as a cloud (no colours).
geometry::PointCloud cloud_of(const std::vector<Sample>& samples);

// A fresh folder under the system temp folder, removed with everything in it at destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Writes text to a file (creating folders).
void write_file(const std::filesystem::path& path, const std::string& text);

// The bytes of a file ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// Writes a mesh's positions and faces as a minimal OBJ (no materials).
void write_plain_obj(const std::filesystem::path& path, const geometry::Mesh& mesh);

// The shared real data (../shared/data), or "" when it is not there.
std::filesystem::path shared_data();

}  // namespace auvnet::test
