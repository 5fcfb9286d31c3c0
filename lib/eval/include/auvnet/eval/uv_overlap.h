#pragma once
// Injectivity of a map into chart images: a texel is overlapped when surface points from far-apart
// places (more than `distance` apart in 3D) both land in it, so one texture colour would have to
// serve both. Reported as the share of occupied texels that are overlapped.
#include <Eigen/Core>
#include <vector>

#include "auvnet/geometry/mesh.h"

namespace auvnet::eval {

struct OverlapResult {
  std::vector<double> per_chart;  // overlapped / occupied texels of each chart (0 when none occupied)
  double total = 0;               // over all charts' occupied texels together
  long occupied = 0, overlapped = 0;
};

//   points   #P by 3 positions (normalised frame), chart #P chart of each point,
//   tex      #P by 2 texture coordinates in [0, 1] (v = 0 at the bottom), binned into
//            resolution x resolution texels per chart
OverlapResult texel_overlap(const Eigen::MatrixXd& points, const Eigen::VectorXi& chart, const Eigen::MatrixXd& tex,
                            int charts, int resolution, double distance = 0.05);

// The same measure on an aligned mesh's charts, i.e. on what an exported file holds: each point is
// read through the UVs of its face (barycentric interpolation), in that face's chart (aligned.FM).
//   aligned  a mesh with UV, FUV and FM = chart of each face
//   points   #P by 3 positions on the mesh, face #P the face each lies on (points with no valid
//            face are left out)
OverlapResult mesh_overlap(const geometry::Mesh& aligned, const Eigen::MatrixXd& points, const Eigen::VectorXi& face,
                           int charts, int resolution, double distance = 0.05);

}  // namespace auvnet::eval
