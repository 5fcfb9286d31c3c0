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

ColorError color_error(const Mesh& reference, const Mesh& other, int samples, std::uint64_t seed) {
  const PointCloud points = sample_surface(reference, samples, seed);
  const TriangleTree tree(other.V, other.F);
  ColorError error;
  for (Eigen::Index i = 0; i < points.points.rows(); ++i) {
    const TriangleTree::Hit hit = tree.closest(points.points.row(i).cast<double>().transpose());
    const Eigen::Vector4f color = surface_color(other, hit.face, barycentric(other, hit.face, hit.point));
    error.mean_abs += (color - points.colors.row(i).transpose()).cwiseAbs().cast<double>();
  }
  error.mean_abs *= 255.0 / static_cast<double>(std::max<Eigen::Index>(points.points.rows(), 1));
  return error;
}

}  // namespace auvnet::geometry
