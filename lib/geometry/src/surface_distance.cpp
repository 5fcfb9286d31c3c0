#include "auvnet/geometry/surface_distance.h"

#include <CGAL/Polygon_mesh_processing/distance.h>

#include "auvnet/geometry/sample.h"
#include "auvnet/geometry/surface_point.h"
#include "cgal_mesh.h"
#include "triangle_tree.h"

namespace auvnet::geometry {

namespace PMP = CGAL::Polygon_mesh_processing;

double hausdorff_distance(const Eigen::MatrixXd& A_V, const Eigen::MatrixXi& A_F, const Eigen::MatrixXd& B_V,
                          const Eigen::MatrixXi& B_F, int samples, std::uint64_t seed) {
  const cgal::SurfaceMesh a = cgal::to_surface_mesh(A_V, A_F);
  const cgal::SurfaceMesh b = cgal::to_surface_mesh(B_V, B_F);
  return PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      a, b,
      CGAL::parameters::number_of_points_on_faces(static_cast<std::size_t>(samples))
          .random_seed(static_cast<unsigned int>(seed)));
}

ColorError color_error(const Mesh& reference, const Mesh& other, int samples, std::uint64_t seed,
                       double max_distance) {
  const PointCloud points = sample_surface(reference, samples, seed);
  const TriangleTree tree(other.V, other.F);
  ColorError error;
  int matched = 0;
  for (Eigen::Index i = 0; i < points.size(); ++i) {
    const TriangleTree::Hit hit = tree.closest(points.points.row(i).cast<double>().transpose());
    const Eigen::Vector4f color = surface_color(other, hit.face, barycentric(other, hit.face, hit.point));
    const Eigen::Vector4d difference = (color - points.colors.row(i).transpose()).cwiseAbs().cast<double>();
    error.all += difference;
    if (hit.distance <= max_distance) error.matched += difference, ++matched;
  }
  error.all *= 255.0 / static_cast<double>(std::max<Eigen::Index>(points.size(), 1));
  error.matched *= 255.0 / std::max(matched, 1);
  error.matched_fraction = static_cast<double>(matched) / static_cast<double>(std::max<Eigen::Index>(points.size(), 1));
  return error;
}

}  // namespace auvnet::geometry
