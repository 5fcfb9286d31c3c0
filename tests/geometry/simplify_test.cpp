// The simplification-with-baking pipeline (issue 9) on shapes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "auvnet/geometry/error.h"
#include "auvnet/geometry/simplify_and_bake.h"
#include "auvnet/geometry/surface_distance.h"
#include "auvnet/geometry/surface_point.h"
#include "auvnet/geometry/topology.h"
#include "auvnet/geometry/wrap.h"
#include "test_meshes.h"

namespace auvnet::geometry {
namespace {

// Small and coarse enough to run in about a second.
SimplifyOptions fast_options() {
  SimplifyOptions options;
  options.target_faces = 2000;
  options.relative_alpha = 20.0;
  options.relative_offset = 1000.0;
  options.texture_size = 512;
  return options;
}

// The colour of `mesh` at its surface point nearest p, in 8-bit steps.
Eigen::Vector4i color_near(const Mesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector4i color = Eigen::Vector4i::Constant(-1);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d bary = barycentric(mesh, f, p);
    if (bary.minCoeff() < 0.0) continue;
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) q += bary[k] * mesh.V.row(mesh.F(f, k)).transpose();
    if ((q - p).norm() < best) {
      best = (q - p).norm();
      color = (surface_color(mesh, f, bary) * 255.0f).array().round().cast<int>();
    }
  }
  return color;
}

TEST(SimplifyAndBake, TexturedCubeFaceKeepsExactColours) {
  const Mesh cube = test::cube_with_textured_top(32);
  const SimplifyResult result = simplify_and_bake(cube, fast_options());
  const Mesh& baked = result.mesh;
  const Topology topology = mesh_topology(baked.F, baked.V.rows());
  EXPECT_TRUE(topology.closed());
  EXPECT_TRUE(topology.manifold());
  EXPECT_LE(baked.F.rows(), 2000);
  ASSERT_EQ(baked.materials.size(), 1u);
  EXPECT_EQ(baked.materials[0].texture.type(), CV_8UC4);
  EXPECT_EQ(baked.materials[0].texture.rows, 512);

  // Inside each checker cell of the top face (away from cell borders and the rounded cube
  // edges), and on the grey sides, the baked colour is the original's to the 8-bit step.
  for (const double x : {0.2, 0.3, 0.7, 0.8}) {
    for (const double y : {0.2, 0.3, 0.7, 0.8}) {
      const int parity = (x > 0.5) + (y > 0.5);
      const Eigen::Vector4i expected = (test::checker_color(parity) * 255.0f).array().round().cast<int>();
      EXPECT_EQ(color_near(baked, {x, y, 1.0}), expected) << "top face at " << x << ", " << y;
    }
  }
  EXPECT_EQ(color_near(baked, {0.5, 0.5, 0.0}), Eigen::Vector4i(128, 128, 128, 255));
  EXPECT_EQ(color_near(baked, {0.0, 0.4, 0.6}), Eigen::Vector4i(128, 128, 128, 255));
}

TEST(SimplifyAndBake, OverlappingShellsBecomeOneClosedSurface) {
  Mesh shells = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const Mesh second = test::box(Eigen::Vector3d(0.5, 0.2, 0.2), Eigen::Vector3d(1.5, 0.8, 0.8));
  shells.V.conservativeResize(16, 3);
  shells.V.bottomRows(8) = second.V;
  shells.F.conservativeResize(24, 3);
  shells.F.bottomRows(12) = second.F.array() + 8;
  shells.FM = Eigen::VectorXi::Zero(24);
  ASSERT_EQ(mesh_topology(shells.F, shells.V.rows()).components, 2);

  // A smaller alpha than fast_options(): the wrap bridges the concave edges where the boxes
  // meet by up to about alpha.
  SimplifyOptions options = fast_options();
  options.relative_alpha = 100.0;
  const Mesh baked = simplify_and_bake(shells, options).mesh;
  const Topology topology = mesh_topology(baked.F, baked.V.rows());
  EXPECT_TRUE(topology.closed());
  EXPECT_TRUE(topology.manifold());
  EXPECT_EQ(topology.components, 1);
  // The one surface is the union's: every point of it lies on one of the shells (up to the
  // offset and the simplification), and the inner walls are gone.
  const double diagonal = bounding_box_diagonal(shells.V);
  EXPECT_LT(hausdorff_distance(baked.V, baked.F, shells.V, shells.F, 20000, 1), 0.01 * diagonal);
  EXPECT_GT(hausdorff_distance(shells.V, shells.F, baked.V, baked.F, 20000, 1), 0.1);  // the buried walls
}

// The message of the GeometryError that simplify_and_bake throws, or "" when it throws none.
std::string error_of(const Mesh& mesh, const std::string& what) {
  try {
    simplify_and_bake(mesh, fast_options(), what);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

TEST(SimplifyAndBake, BadInputGetsAClearError) {
  Mesh empty = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  empty.F.resize(0, 3);
  empty.FM.resize(0);
  const std::string no_faces = error_of(empty, "empty.obj");
  EXPECT_NE(no_faces.find("empty.obj"), std::string::npos) << no_faces;
  EXPECT_NE(no_faces.find("no faces"), std::string::npos) << no_faces;

  Mesh nan = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  nan.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  const std::string not_finite = error_of(nan, "nan.obj");
  EXPECT_NE(not_finite.find("nan.obj"), std::string::npos) << not_finite;
  EXPECT_NE(not_finite.find("NaN"), std::string::npos) << not_finite;

  SimplifyOptions no_budget = fast_options();
  no_budget.target_faces = 0;
  EXPECT_THROW(simplify_and_bake(test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), no_budget),
               GeometryError);
}

TEST(Topology, TellsClosedFromOpenAndCountsComponents) {
  const Topology cube = mesh_topology(test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()).F, 8);
  EXPECT_TRUE(cube.closed());
  EXPECT_TRUE(cube.manifold());
  EXPECT_EQ(cube.components, 1);
  const Topology quad = mesh_topology(test::checker_quad(1, 1).F, 4);
  EXPECT_FALSE(quad.closed());
  EXPECT_TRUE(quad.manifold());
  EXPECT_EQ(quad.boundary_edges, 4);
  // Two triangles touching at one vertex: manifold edges, a non-manifold vertex.
  Eigen::MatrixXi bowtie(2, 3);
  bowtie << 0, 1, 2, 0, 3, 4;
  const Topology touching = mesh_topology(bowtie, 5);
  EXPECT_EQ(touching.non_manifold_vertices, 1);
  EXPECT_FALSE(touching.manifold());
}

}  // namespace
}  // namespace auvnet::geometry
