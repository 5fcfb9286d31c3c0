#pragma once
// A triangle mesh with materials, in libigl style: plain Eigen matrices, one row per element.
#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace auvnet::geometry {

struct Material {
  std::string name;
  // RGBA in [0, 1]; multiplies the texture (the OBJ/MTL rule), alpha is the material's opacity.
  Eigen::Vector4f diffuse{1.0f, 1.0f, 1.0f, 1.0f};
  // CV_8UC4 in R, G, B, A channel order, row 0 is the top of the image; empty when untextured.
  cv::Mat texture;
  std::filesystem::path texture_path;  // where the texture came from (for reports)
};

struct Mesh {
  Eigen::MatrixXd V;    // #V by 3 vertex positions (coincident input vertices welded)
  Eigen::MatrixXi F;    // #F by 3 triangle indices into V, counter-clockwise seen from outside
  Eigen::MatrixXd UV;   // #UV by 2 texture coordinates, v = 0 at the bottom row of the image
  Eigen::MatrixXi FUV;  // #F by 3 indices into UV, or 0 rows when the mesh has no UVs
  Eigen::MatrixXd N;    // #N by 3 unit normals given by the file
  Eigen::MatrixXi FN;   // #F by 3 indices into N, or 0 rows when the file gives no normals
  Eigen::VectorXi FM;   // #F material index per face, into materials
  std::vector<Material> materials;  // at least one

  bool has_uvs() const { return FUV.rows() == F.rows() && F.rows() > 0; }
  bool has_normals() const { return FN.rows() == F.rows() && F.rows() > 0; }
};

// Area of each face.
//   returns #F list of triangle areas
Eigen::VectorXd face_areas(const Mesh& mesh);

// Throws GeometryError naming `what` when the mesh cannot be used: no faces, non-finite
// coordinates, indices out of range, or zero total area.
void check_mesh(const Mesh& mesh, const std::string& what);

}  // namespace auvnet::geometry
