#include "auvnet/texture/fold_free.h"

#include <gtest/gtest.h>

#include "auvnet/geometry/error.h"
#include "auvnet/texture/chart_texture.h"

namespace geo = auvnet::geometry;
namespace tex = auvnet::texture;

namespace {

// A flat n x n grid cut into two charts down the middle (x < n/2: chart 0), as split_seams leaves
// it: the vertices on the cut have one UV row per chart. Each chart's UVs are its half stretched
// over [0.05, 0.95]^2 of its image, with vertices moved across their neighbours so faces flip.
struct TwoCharts {
  Eigen::MatrixXd V, UV;
  Eigen::MatrixXi F, FUV;
  Eigen::VectorXi chart;
};

TwoCharts two_tangled_charts(int n) {
  TwoCharts m;
  const int side = n + 1, half = n / 2;
  m.V.resize(side * side, 3);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) m.V.row(j * side + i) << i, j, 0.0;
  }
  std::vector<Eigen::Vector2d> uvs;
  std::map<std::pair<int, int>, int> row;  // (vertex, chart) -> UV row
  auto uv_of = [&](int v, int k) {
    auto [it, fresh] = row.try_emplace({v, k}, static_cast<int>(uvs.size()));
    if (fresh) {
      const double i = v % side - k * half, j = v / side;
      uvs.emplace_back(0.05 + 0.9 * i / half, 0.05 + 0.9 * j / n);
    }
    return it->second;
  };
  std::vector<Eigen::Vector3i> faces, corners;
  std::vector<int> charts;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int k = i < half ? 0 : 1;
      const int a = j * side + i, b = a + 1, c = a + side, d = c + 1;
      faces.emplace_back(a, b, d);
      faces.emplace_back(a, d, c);
      corners.emplace_back(uv_of(a, k), uv_of(b, k), uv_of(d, k));
      corners.emplace_back(uv_of(a, k), uv_of(d, k), uv_of(c, k));
      charts.push_back(k);
      charts.push_back(k);
    }
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  m.FUV.resize(m.F.rows(), 3);
  m.chart.resize(m.F.rows());
  for (size_t f = 0; f < faces.size(); ++f) {
    m.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
    m.FUV.row(static_cast<Eigen::Index>(f)) = corners[f].transpose();
    m.chart[static_cast<Eigen::Index>(f)] = charts[f];
  }
  m.UV.resize(static_cast<Eigen::Index>(uvs.size()), 2);
  for (size_t r = 0; r < uvs.size(); ++r) m.UV.row(static_cast<Eigen::Index>(r)) = uvs[r].transpose();
  // Tangles: one in each chart, one right at chart 1's image border.
  const double h = 0.9 / half;
  m.UV.row(row.at({3 * side + 2, 0})) += Eigen::RowVector2d(1.7 * h, 0.3 * h);
  m.UV.row(row.at({5 * side + half + 3, 1})) += Eigen::RowVector2d(-0.4 * h, -1.6 * h);
  m.UV.row(row.at({7 * side + n, 1})) += Eigen::RowVector2d(-1.5 * h, 0.0);
  return m;
}

long flipped(const Eigen::MatrixXd& UV, const Eigen::MatrixXi& FUV) {
  return (geo::signed_uv_areas(UV, FUV).array() <= 0).count();
}

}  // namespace

TEST(FoldFree, EveryChartBecomesFoldFreeInsideItsImage) {
  const TwoCharts m = two_tangled_charts(12);
  ASSERT_GE(flipped(m.UV, m.FUV), 6);
  tex::FoldFreeReport report;
  const tex::ChartUvs out = tex::fold_free_charts(m.V, m.F, m.UV, m.FUV, m.chart, 2, {}, 2, &report);
  EXPECT_EQ(out.FUV, m.FUV);  // nothing to cut on a clean grid
  const Eigen::MatrixXd& UV = out.UV;
  EXPECT_EQ(flipped(UV, m.FUV), 0);
  ASSERT_EQ(report.charts.size(), 2u);
  for (const geo::UntangleReport& chart : report.charts) {
    EXPECT_GT(chart.bad_before, 0);
    EXPECT_EQ(chart.bad_after, 0);
  }
  EXPECT_GT(UV.minCoeff(), -0.01);
  EXPECT_LT(UV.maxCoeff(), 1.01);
  EXPECT_LT((UV - m.UV).rowwise().norm().maxCoeff(), 0.3);
  // One thread gives the same coordinates.
  EXPECT_EQ(tex::fold_free_charts(m.V, m.F, m.UV, m.FUV, m.chart, 2, {}, 1).UV, UV);
}

TEST(FoldFree, RejectsUvRowsSharedByTwoCharts) {
  TwoCharts m = two_tangled_charts(12);
  m.FUV(m.FUV.rows() - 1, 0) = m.FUV(0, 0);  // a chart-1 face reaching into chart 0's rows
  try {
    tex::fold_free_charts(m.V, m.F, m.UV, m.FUV, m.chart, 2, {}, 1);
    ADD_FAILURE() << "no error";
  } catch (const geo::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("used by charts 0 and 1"), std::string::npos) << e.what();
  }
}

TEST(FoldFree, IsTheDefault) {
  EXPECT_TRUE(tex::TextureOptions().fold_free);
}
