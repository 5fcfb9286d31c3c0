#include "auvnet/geometry/frame.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "auvnet/geometry/error.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;

TEST(Frame, ParsesAxes) {
  EXPECT_EQ(geo::parse_axis("z"), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(geo::parse_axis("+Y"), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(geo::parse_axis("-x"), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(geo::axis_name(geo::parse_axis("-z")), "-z");
  for (const char* bad : {"", "w", "xy", "+", "--x"}) EXPECT_THROW(geo::parse_axis(bad), geo::GeometryError) << bad;
  EXPECT_THROW(geo::make_frame("z", "-z"), geo::GeometryError);
}

TEST(Frame, RotatesSourceAxesOntoTargetAxes) {
  // cars-vdrift: z up, y forward -> the ShapeNet car frame: y up, x forward.
  const geo::Frame source = geo::make_frame("z", "y");
  const geo::Frame target = geo::make_frame("y", "x");
  const Eigen::Matrix3d r = geo::rotation_between(source, target);
  EXPECT_TRUE((r * source.up).isApprox(target.up));
  EXPECT_TRUE((r * source.front).isApprox(target.front));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);  // a rotation, never a mirror
  // The game's right (+x) becomes the target's right: front x up = (1,0,0) x (0,1,0) = +z.
  EXPECT_TRUE((r * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0, 0, 1)));
}

TEST(Frame, NormalisesIntoTheUnitCube) {
  geo::Mesh mesh = auvnet::test::box({10, -2, 3}, {14, 0, 4});  // extents 4, 2, 1
  const Eigen::Matrix4d t = geo::unit_cube_transform(mesh, geo::make_frame("z", "y"), geo::make_frame("y", "x"));
  geo::transform_mesh(mesh, t);
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  EXPECT_TRUE((lo + hi).isZero(1e-12));                    // centred
  EXPECT_NEAR((hi - lo).maxCoeff(), 1.0, 1e-12);           // longest side 1
  // Source x (4 long) is the target z, source y (2) the target x, source z (1) the target y.
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3d(0.5, 0.25, 1.0)));
}

TEST(Frame, TransformMapsNormalsAndKeepsThemUnit) {
  geo::Mesh mesh = auvnet::test::two_triangles();
  mesh.N = Eigen::MatrixXd(1, 3);
  mesh.N << 0, 0, 1;
  mesh.FN = Eigen::MatrixXi::Zero(2, 3);
  const Eigen::Matrix4d t = geo::unit_cube_transform(mesh, geo::make_frame("z", "y"), geo::make_frame("y", "x"));
  geo::transform_mesh(mesh, t);
  EXPECT_TRUE(Eigen::Vector3d(mesh.N.row(0)).isApprox(Eigen::Vector3d(0, 1, 0)));
}
