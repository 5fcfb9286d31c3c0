#include "auvnet/texture/seams.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "test_meshes.h"

namespace auvnet::texture {
namespace {

ChartFrames unit_frames(int charts) {
  ChartFrames frames;
  for (int k = 0; k < charts; ++k) {
    frames.lo.push_back(Eigen::Vector2d(-1.0, -1.0));
    frames.hi.push_back(Eigen::Vector2d(1.0, 1.0));
  }
  return frames;
}

TEST(SplitSeams, EveryUvRowBelongsToOneChartAndOneVertex) {
  const geometry::Mesh cube = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  Eigen::VectorXi face_chart(cube.F.rows());
  for (Eigen::Index f = 0; f < face_chart.size(); ++f) face_chart[f] = static_cast<int>(f % 3);
  const Eigen::MatrixXd vertex_uv = Eigen::MatrixXd::Random(cube.V.rows(), 2) * 0.9;
  const ChartFrames frames = unit_frames(3);

  const ChartUvs uvs = split_seams(cube.F, face_chart, vertex_uv, frames);

  ASSERT_EQ(uvs.FUV.rows(), cube.F.rows());  // no face dropped
  std::map<int, std::pair<int, int>> owner;  // UV row -> (vertex, chart)
  std::set<std::pair<int, int>> pairs;
  for (Eigen::Index f = 0; f < cube.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int row = uvs.FUV(f, c), vertex = cube.F(f, c), chart = face_chart[f];
      const auto [it, fresh] = owner.emplace(row, std::make_pair(vertex, chart));
      EXPECT_EQ(it->second, std::make_pair(vertex, chart)) << "UV row " << row << " is shared across a seam";
      pairs.insert({vertex, chart});
      const Eigen::Vector2d expected = frames.to_texture(chart, vertex_uv.row(vertex).transpose());
      EXPECT_TRUE(uvs.UV.row(row).transpose().isApprox(expected)) << "row " << row;
    }
  }
  EXPECT_EQ(static_cast<size_t>(uvs.UV.rows()), pairs.size());  // one row per used (vertex, chart)
  EXPECT_GT(uvs.UV.rows(), cube.V.rows());                        // the seams did split vertices
}

TEST(SplitSeams, OneChartKeepsOneRowPerVertex) {
  const geometry::Mesh cube = test::box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const ChartUvs uvs = split_seams(cube.F, Eigen::VectorXi::Zero(cube.F.rows()),
                                   Eigen::MatrixXd::Zero(cube.V.rows(), 2), unit_frames(1));
  EXPECT_EQ(uvs.UV.rows(), cube.V.rows());
  EXPECT_TRUE(uvs.UV.isApprox(Eigen::MatrixXd::Constant(cube.V.rows(), 2, 0.5)));
}

TEST(ChartFrames, MapsTheBoxOntoTheUnitSquareAndClamps) {
  ChartFrames frames;
  frames.lo = {Eigen::Vector2d(-0.5, 0.0)};
  frames.hi = {Eigen::Vector2d(0.5, 2.0)};
  EXPECT_TRUE(frames.to_texture(0, Eigen::Vector2d(0.0, 1.0)).isApprox(Eigen::Vector2d(0.5, 0.5)));
  EXPECT_TRUE(frames.to_texture(0, Eigen::Vector2d(-0.5, 2.0)).isApprox(Eigen::Vector2d(0.0, 1.0)));
  EXPECT_TRUE(frames.to_texture(0, Eigen::Vector2d(3.0, -1.0)).isApprox(Eigen::Vector2d(1.0, 0.0)));
}

TEST(ChartFrames, SurviveAWriteAndRead) {
  test::ScratchDir dir;
  ChartFrames frames;
  frames.lo = {Eigen::Vector2d(-0.25, 0.125), Eigen::Vector2d(0.1, 0.2)};
  frames.hi = {Eigen::Vector2d(0.75, 1.5), Eigen::Vector2d(0.3, 0.9)};
  write_chart_frames(dir / "frames.json", frames);
  const ChartFrames back = read_chart_frames(dir / "frames.json");
  ASSERT_EQ(back.charts(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(back.lo[k].isApprox(frames.lo[k]));
    EXPECT_TRUE(back.hi[k].isApprox(frames.hi[k]));
  }
}

TEST(ChartFrames, ABrokenFileIsAnErrorNamingIt) {
  test::ScratchDir dir;
  test::write_file(dir / "frames.json", "{\"charts\": [1, 2");
  try {
    read_chart_frames(dir / "frames.json");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("frames.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvnet::texture
