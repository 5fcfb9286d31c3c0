#include "auvnet/geometry/sample.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "auvnet/geometry/error.h"
#include "test_meshes.h"

namespace geo = auvnet::geometry;
using auvnet::test::checker_color;
using auvnet::test::checker_quad;

namespace {

// Which of the four midpoint sub-triangles of a triangle holds barycentric coordinates b.
int sub_triangle(const Eigen::Vector3d& b) {
  for (int k = 0; k < 3; ++k) {
    if (b[k] > 0.5) return k;
  }
  return 3;  // the middle one
}

Eigen::Vector3d barycentric(const geo::Mesh& mesh, int f, const Eigen::Vector3d& p) {
  const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
  const double area = (b - a).cross(c - a).norm();
  return Eigen::Vector3d((c - b).cross(p - b).norm(), (a - c).cross(p - c).norm(), (b - a).cross(p - a).norm()) / area;
}

}  // namespace

TEST(Sample, DensityFollowsArea) {
  // Faces of area 1 and 3: a quarter of the points on the first. Binomial sd = sqrt(n p (1-p)).
  const geo::Mesh mesh = auvnet::test::two_triangles();
  const int n = 40000;
  const geo::PointCloud cloud = geo::sample_surface(mesh, n, 7);
  int small = 0;
  for (Eigen::Index i = 0; i < n; ++i) small += cloud.face[i] == 0;
  const double sd = std::sqrt(n * 0.25 * 0.75);
  EXPECT_LT(std::abs(small - n * 0.25), 5 * sd) << small;
}

TEST(Sample, UniformInsideEachTriangle) {
  // The four midpoint sub-triangles have equal area, so each gets a quarter (chi-square, 3 dof).
  const geo::Mesh mesh = auvnet::test::two_triangles();
  const int n = 40000;
  const geo::PointCloud cloud = geo::sample_surface(mesh, n, 11);
  for (int f = 0; f < 2; ++f) {
    int counts[4] = {0, 0, 0, 0};
    int total = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (cloud.face[i] != f) continue;
      ++counts[sub_triangle(barycentric(mesh, f, cloud.points.row(i).cast<double>()))];
      ++total;
    }
    double chi2 = 0;
    for (int c : counts) chi2 += (c - total / 4.0) * (c - total / 4.0) / (total / 4.0);
    EXPECT_LT(chi2, 16.27) << "face " << f;  // p = 0.001 for 3 degrees of freedom
  }
}

TEST(Sample, PointsLieOnTheirFaces) {
  const geo::Mesh mesh = auvnet::test::box({-1, -2, -3}, {1, 2, 3});
  const geo::PointCloud cloud = geo::sample_surface(mesh, 5000, 3);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d b = barycentric(mesh, cloud.face[i], cloud.points.row(i).cast<double>());
    EXPECT_NEAR(b.sum(), 1.0, 1e-5) << "point " << i << " is off its face";
  }
}

TEST(Sample, NormalsAreUnitAndFaceTheWayOfTheFaces) {
  const geo::Mesh mesh = auvnet::test::box({-1, -1, -1}, {1, 1, 1});
  const geo::PointCloud cloud = geo::sample_surface(mesh, 5000, 5);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f n = cloud.normals.row(i);
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
    // Outward on a box centred at the origin: along the point's largest coordinate.
    Eigen::Index axis = 0;
    cloud.points.row(i).cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(n[axis], cloud.points(i, axis) > 0 ? 1.0f : -1.0f, 1e-5f);
  }
}

TEST(Sample, GivenNormalsAreInterpolated) {
  geo::Mesh mesh = auvnet::test::checker_quad(1, 1);
  mesh.N.resize(4, 3);
  mesh.N << 0.6, 0, 0.8, -0.6, 0, 0.8, -0.6, 0, 0.8, 0.6, 0, 0.8;  // by vertex x: 0, 1, 1, 0
  mesh.FN = mesh.F;
  const geo::PointCloud cloud = geo::sample_surface(mesh, 2000, 9);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    // The blend (0.6 at x = 0 falling to -0.6 at x = 1), renormalised.
    const Eigen::Vector3f expected = Eigen::Vector3f(0.6f * (1 - 2 * cloud.points(i, 0)), 0.0f, 0.8f).normalized();
    EXPECT_TRUE(Eigen::Vector3f(cloud.normals.row(i)).isApprox(expected, 1e-4f)) << cloud.normals.row(i);
  }
}

TEST(Sample, ColoursAreExactOnACheckerboard) {
  const int cells = 4, texels = 8;
  const geo::Mesh mesh = checker_quad(cells, texels);
  const geo::PointCloud cloud = geo::sample_surface(mesh, 20000, 13);
  int checked = 0;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const double u = cloud.points(i, 0) * cells, v = cloud.points(i, 1) * cells;
    // Away from cell borders by more than one texel, bilinear filtering sees only one colour.
    const double margin = 1.0 / texels;
    if (std::abs(u - std::round(u)) < margin || std::abs(v - std::round(v)) < margin) continue;
    const Eigen::Vector4f expected = checker_color(static_cast<int>(u) + static_cast<int>(v));
    ASSERT_EQ(Eigen::Vector4f(cloud.colors.row(i)), expected) << "at u=" << u / cells << " v=" << v / cells;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(Sample, MaterialColourWithoutTexture) {
  geo::Mesh mesh = auvnet::test::two_triangles();
  mesh.materials.push_back({"red", {1.0f, 0.0f, 0.0f, 0.5f}, {}, {}});
  mesh.FM[1] = 1;
  const geo::PointCloud cloud = geo::sample_surface(mesh, 1000, 1);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector4f expected = cloud.face[i] == 1 ? Eigen::Vector4f(1, 0, 0, 0.5f) : Eigen::Vector4f(1, 1, 1, 1);
    EXPECT_EQ(Eigen::Vector4f(cloud.colors.row(i)), expected);
  }
}

TEST(Sample, SameSeedSamePointsOtherSeedOtherPoints) {
  const geo::Mesh mesh = checker_quad(2, 4);
  const geo::PointCloud a = geo::sample_surface(mesh, 1000, 42);
  const geo::PointCloud b = geo::sample_surface(mesh, 1000, 42);
  const geo::PointCloud c = geo::sample_surface(mesh, 1000, 43);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_NE(a.points, c.points);
}

TEST(Sample, ZeroAreaIsAnError) {
  geo::Mesh mesh = auvnet::test::two_triangles();
  mesh.V.col(1).setZero();  // every triangle collapses onto the x axis
  EXPECT_THROW(geo::sample_surface(mesh, 10, 0), geo::GeometryError);
}
