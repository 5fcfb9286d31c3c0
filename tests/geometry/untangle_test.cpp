#include "auvnet/geometry/untangle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/geometry/error.h"

namespace geo = auvnet::geometry;

namespace {

// A flat n x n grid of cells (vertex (i, j) at (i, j, 0) + offset), two counter-clockwise faces per
// cell, UV = xy / n. Cells listed in `holes` are left out. Faces index V and UV alike.
struct Grid {
  Eigen::MatrixXd V, UV;
  Eigen::MatrixXi F;
};

Grid grid(int n, const std::vector<std::pair<int, int>>& holes = {}) {
  Grid g;
  const int side = n + 1;
  g.V.resize(side * side, 3);
  g.UV.resize(side * side, 2);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      g.V.row(j * side + i) << i, j, 0.0;
      g.UV.row(j * side + i) << double(i) / n, double(j) / n;
    }
  }
  std::vector<Eigen::Vector3i> faces;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (std::find(holes.begin(), holes.end(), std::make_pair(i, j)) != holes.end()) continue;
      const int a = j * side + i, b = a + 1, c = a + side, d = c + 1;
      faces.emplace_back(a, b, d);
      faces.emplace_back(a, d, c);
    }
  }
  g.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) g.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return g;
}

// Two grids side by side as one mesh (the second one's indices shifted).
Grid join(const Grid& a, const Grid& b, const Eigen::Vector2d& uv_shift) {
  Grid g;
  g.V.resize(a.V.rows() + b.V.rows(), 3);
  g.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(100, 0, 0));
  g.UV.resize(a.UV.rows() + b.UV.rows(), 2);
  g.UV << a.UV, (b.UV.rowwise() + uv_shift.transpose());
  g.F.resize(a.F.rows() + b.F.rows(), 3);
  g.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return g;
}

long count_nonpositive(const Eigen::VectorXd& areas) { return (areas.array() <= 0).count(); }

int vertex(int n, int i, int j) { return j * (n + 1) + i; }

// Moves grid vertices across their neighbours so that the faces around them flip.
void tangle(Grid& g, int n) {
  const double h = 1.0 / n;
  g.UV.row(vertex(n, 3, 3)) += Eigen::RowVector2d(1.6 * h, 0.4 * h);   // past (4, 3)
  g.UV.row(vertex(n, 6, 6)) += Eigen::RowVector2d(-0.3 * h, -1.7 * h);  // past (6, 5)
  g.UV.row(vertex(n, 7, 2)) += Eigen::RowVector2d(-1.2 * h, 1.3 * h);   // across the diagonal
}

// Untangles a grid that has more than `tangled` flipped faces and expects none afterwards.
Eigen::MatrixXd untangle_expecting_success(const Grid& g, long tangled, geo::UntangleReport& report) {
  EXPECT_GT(count_nonpositive(geo::signed_uv_areas(g.UV, g.F)), tangled);
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, {}, &report);
  EXPECT_EQ(count_nonpositive(geo::signed_uv_areas(UV, g.F)), 0);
  EXPECT_GT(report.bad_before, tangled);
  EXPECT_EQ(report.bad_after, 0);
  return UV;
}

}  // namespace

TEST(Untangle, TangledGridBecomesFoldFreeAndStaysClose) {
  const int n = 10;
  Grid g = grid(n);
  const Eigen::MatrixXd straight = g.UV;
  tangle(g, n);
  geo::UntangleReport report;
  const Eigen::MatrixXd UV = untangle_expecting_success(g, 4, report);
  const double h = 1.0 / n;
  // Close to the (tangled) targets: no vertex goes farther than two cells, most hardly move ...
  const Eigen::VectorXd moved = (UV - g.UV).rowwise().norm();
  EXPECT_LT(moved.maxCoeff(), 2.0 * h);
  EXPECT_LT(moved.mean(), 0.25 * h);
  EXPECT_NEAR(report.max_displacement, moved.maxCoeff(), 1e-12);
  // ... the moved vertices come back towards the untangled grid ...
  for (int v : {vertex(n, 3, 3), vertex(n, 6, 6), vertex(n, 7, 2)}) {
    EXPECT_LT((UV.row(v) - straight.row(v)).norm(), (g.UV.row(v) - straight.row(v)).norm()) << "vertex " << v;
  }
  // ... and the corners, far from every fold, keep their UVs exactly.
  for (int v : {vertex(n, 0, 0), vertex(n, n, 0), vertex(n, 0, n), vertex(n, n, n)}) {
    EXPECT_EQ(UV.row(v), g.UV.row(v)) << "vertex " << v;
  }
}

TEST(Untangle, CollapsedTriangleOpensUp) {
  const int n = 4;
  Grid g = grid(n);
  // Vertex (2, 2) onto the midpoint of (1, 1)-(3, 3): faces on that diagonal collapse, others flip.
  g.UV.row(vertex(n, 2, 2)) = 0.5 * (g.UV.row(vertex(n, 1, 1)) + g.UV.row(vertex(n, 3, 3)));
  g.UV.row(vertex(n, 1, 2)) = g.UV.row(vertex(n, 2, 2));
  ASSERT_GT(count_nonpositive(geo::signed_uv_areas(g.UV, g.F)), 0);
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F);
  const Eigen::VectorXd areas = geo::signed_uv_areas(UV, g.F);
  EXPECT_GT(areas.minCoeff(), 1e-4 * areas.mean());
}

TEST(Untangle, InjectiveMapIsLeftAsItIs) {
  const int n = 10;
  Grid g = grid(n);
  // A smooth, strongly non-conformal but injective warp.
  for (Eigen::Index v = 0; v < g.UV.rows(); ++v) {
    const double x = g.UV(v, 0), y = g.UV(v, 1);
    g.UV.row(v) << 0.3 * x + 0.1 * std::sin(3 * y), 2.0 * y + 0.2 * x * x;
  }
  ASSERT_EQ(count_nonpositive(geo::signed_uv_areas(g.UV, g.F)), 0);
  geo::UntangleReport report;
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, {}, &report);
  EXPECT_EQ(report.bad_before, 0);
  EXPECT_LT((UV - g.UV).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(report.max_displacement, 0.0);
}

TEST(Untangle, TwoComponentsAndAHole) {
  const int n = 10;
  // The first grid has a 2 x 2 cell hole in the middle, the second is whole; both are tangled.
  Grid a = grid(n, {{4, 4}, {5, 4}, {4, 5}, {5, 5}});
  tangle(a, n);
  Grid b = grid(n);
  tangle(b, n);
  const Grid g = join(a, b, Eigen::Vector2d(1.5, 0));
  geo::UntangleReport report;
  const Eigen::MatrixXd UV = untangle_expecting_success(g, 8, report);
  EXPECT_LT(report.max_displacement, 0.2);
  // The vertices around the hole, not tangled, stay where they were.
  EXPECT_LT((UV.row(vertex(n, 5, 5)) - g.UV.row(vertex(n, 5, 5))).norm(), 0.02);
}

TEST(Untangle, OrientationPerMapOrPerComponent) {
  const int n = 6;
  Grid a = grid(2 * n);  // the larger component sets the map's prevailing orientation
  Grid b = grid(n);
  b.UV.col(0) = (1.0 - b.UV.col(0).array()).matrix();  // mirrored: every face clockwise
  b.UV *= 0.5;
  const Grid g = join(a, b, Eigen::Vector2d(1.5, 0));
  // Per component: the mirrored island is fine as it is.
  geo::UntangleOptions options;
  options.orientation = geo::UntangleOrientation::component;
  geo::UntangleReport report;
  Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, options, &report);
  EXPECT_EQ(report.bad_before, 0);
  EXPECT_EQ(report.reflected, 0);
  EXPECT_EQ(UV, g.UV);
  // Per map: the island is turned over so that it agrees with the rest.
  options.orientation = geo::UntangleOrientation::map;
  UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, options, &report);
  EXPECT_EQ(report.reflected, b.UV.rows());
  EXPECT_EQ(report.bad_after, 0);
  const Eigen::VectorXd areas = geo::signed_uv_areas(UV, g.F);
  EXPECT_GT(areas.minCoeff(), 0.0);
  EXPECT_EQ(UV.topRows(a.UV.rows()), a.UV);  // the big component is not touched
}

TEST(Untangle, BoxKeepsUvsInside) {
  const int n = 10;
  Grid g = grid(n);
  tangle(g, n);
  // A tangle at the border: vertex (0, 5) pushed inwards past (1, 5).
  g.UV.row(vertex(n, 0, 5)) << 0.15, 0.5;
  geo::UntangleOptions options;
  options.box_lo = Eigen::Vector2d(0, 0);
  options.box_hi = Eigen::Vector2d(1, 1);
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, options);
  EXPECT_EQ(count_nonpositive(geo::signed_uv_areas(UV, g.F)), 0);
  EXPECT_GT(UV.minCoeff(), -0.01);
  EXPECT_LT(UV.maxCoeff(), 1.01);
}

TEST(Untangle, RejectsBadInput) {
  Grid g = grid(3);
  auto expect_error = [](const std::function<void()>& call, const std::string& words) {
    try {
      call();
      ADD_FAILURE() << "no error, expected one about " << words;
    } catch (const geo::GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find("untangle_uv"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error([&] { geo::untangle_uv(g.V.leftCols(2), g.F, g.UV, g.F); }, "V has 2 columns");
  expect_error([&] { geo::untangle_uv(g.V, g.F, g.UV.leftCols(1), g.F); }, "UV has 1 columns");
  expect_error([&] { geo::untangle_uv(g.V, g.F, g.UV, g.F.topRows(2)); }, "FUV is 2 by 3");
  Eigen::MatrixXi out = g.F;
  out(1, 2) = 999;
  expect_error([&] { geo::untangle_uv(g.V, g.F, g.UV, out); }, "texture coordinate 999");
  Eigen::MatrixXd nan = g.UV;
  nan(g.F(2, 0), 1) = NAN;
  expect_error([&] { geo::untangle_uv(g.V, g.F, nan, g.F); }, "not finite");
  Eigen::MatrixXd inf = g.V;
  inf(g.F(0, 1), 0) = INFINITY;
  expect_error([&] { geo::untangle_uv(inf, g.F, g.UV, g.F); }, "not finite");
}

TEST(Untangle, RepeatedCornersAreLeftOutAndCounted) {
  Grid g = grid(3);
  Eigen::MatrixXi FUV = g.F;
  FUV.conservativeResize(FUV.rows() + 1, 3);
  FUV.bottomRows(1) << 0, 0, 1;
  Eigen::MatrixXi F = FUV;
  geo::UntangleReport report;
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, F, g.UV, FUV, {}, &report);
  EXPECT_EQ(report.degenerate, 1);
  EXPECT_EQ(report.bad_before, 0);
  EXPECT_EQ(UV, g.UV);
}

TEST(Untangle, SameResultWithAnyThreadCount) {
  const int n = 70;  // 9800 faces, all of them free: the evaluation is split over threads
  Grid g = grid(n);
  tangle(g, n);
  geo::UntangleOptions options;
  options.rings = 2 * n;
  options.threads = 1;
  geo::UntangleReport one;
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, options, &one);
  EXPECT_EQ(one.bad_after, 0);
  EXPECT_EQ(one.moved_vertices, g.UV.rows());
  options.threads = 3;
  EXPECT_EQ(geo::untangle_uv(g.V, g.F, g.UV, g.F, options), UV);
}

TEST(Untangle, WorkLimitBoundsTheEffort) {
  const int n = 10;
  Grid g = grid(n);
  tangle(g, n);
  geo::UntangleOptions options;
  options.work_limit = 0;  // no work at all: the folds stay, and are reported
  geo::UntangleReport report;
  const Eigen::MatrixXd UV = geo::untangle_uv(g.V, g.F, g.UV, g.F, options, &report);
  EXPECT_EQ(UV, g.UV);
  EXPECT_GT(report.bad_after, 0);
  EXPECT_EQ(report.bad_after, report.bad_before);
  options.work_limit = 2e4;  // a little: stops early
  geo::untangle_uv(g.V, g.F, g.UV, g.F, options, &report);
  EXPECT_LT(report.evaluations, 400);
}
