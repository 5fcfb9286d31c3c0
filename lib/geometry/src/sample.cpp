#include "auvnet/geometry/sample.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/common/random.h"

namespace auvnet::geometry {

PointCloud sample_surface(const Mesh& mesh, int count, std::uint64_t seed) {
  const Eigen::VectorXd areas = face_areas(mesh);
  std::vector<double> cumulative(static_cast<size_t>(areas.size()));
  double total = 0.0;
  for (Eigen::Index f = 0; f < areas.size(); ++f) cumulative[static_cast<size_t>(f)] = total += areas[f];
  if (!(total > 0.0)) throw GeometryError("cannot sample a surface with zero area");

  PointCloud cloud;
  cloud.points.resize(count, 3);
  cloud.normals.resize(count, 3);
  cloud.colors.resize(count, 4);
  cloud.face.resize(count);
  Random random(seed);
  for (int i = 0; i < count; ++i) {
    // upper_bound skips zero-area faces: they own an empty interval of the cumulative sum.
    const double target = random.uniform() * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    const Eigen::Index f = std::min<Eigen::Index>(it - cumulative.begin(), areas.size() - 1);
    // Uniform barycentric coordinates (square-root warping of the unit square).
    const double s = std::sqrt(random.uniform());
    const double t = random.uniform();
    const Eigen::Vector3d bary(1.0 - s, s * (1.0 - t), s * t);

    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0));
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1));
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d face_normal = (b - a).cross(c - a).normalized();
    cloud.points.row(i) = (bary[0] * a + bary[1] * b + bary[2] * c).cast<float>();
    cloud.normals.row(i) = surface_normal(mesh, f, bary, face_normal).cast<float>();
    cloud.colors.row(i) = surface_color(mesh, f, bary);
    cloud.face[i] = static_cast<int>(f);
  }
  return cloud;
}

}  // namespace auvnet::geometry
