#include "auvnet/texture/atlas_grid.h"
#include "auvnet/texture/error.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace auvnet::texture {
namespace {

TEST(AtlasGrid, SideBySideQuadrantsThenAGrid) {
  const auto shape = [](int n) { const AtlasGrid g = atlas_grid(n); return std::make_pair(g.columns, g.rows); };
  EXPECT_EQ(shape(1), std::make_pair(1, 1));
  EXPECT_EQ(shape(2), std::make_pair(2, 1));
  EXPECT_EQ(shape(3), std::make_pair(2, 2));
  EXPECT_EQ(shape(4), std::make_pair(2, 2));
  EXPECT_EQ(shape(5), std::make_pair(3, 2));
  EXPECT_EQ(shape(9), std::make_pair(3, 3));
}

TEST(AtlasGrid, MovesEachChartIntoItsCell) {
  const AtlasGrid grid = atlas_grid(4);
  Eigen::MatrixXd UV(6, 2);
  UV << 0, 0, 1, 1, 0.5, 0.5,  //
      0, 0, 1, 1, 0.5, 0.5;
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 3, 4, 5;
  const Eigen::VectorXi face_chart = (Eigen::VectorXi(2) << 1, 2).finished();
  const Eigen::MatrixXd atlas = atlas_uvs(UV, FUV, face_chart, grid);
  // Chart 1: column 1, row 0 (top): u in [0.5, 1], v in [0.5, 1].
  EXPECT_TRUE(atlas.row(0).isApprox(Eigen::RowVector2d(0.5, 0.5)));
  EXPECT_TRUE(atlas.row(1).isApprox(Eigen::RowVector2d(1.0, 1.0)));
  // Chart 2: column 0, row 1 (bottom): u in [0, 0.5], v in [0, 0.5].
  EXPECT_TRUE(atlas.row(3).isApprox(Eigen::RowVector2d(0.0, 0.0)));
  EXPECT_TRUE(atlas.row(5).isApprox(Eigen::RowVector2d(0.25, 0.25)));
}

TEST(AtlasGrid, AUvRowSharedByTwoChartsIsAnError) {
  Eigen::MatrixXd UV = Eigen::MatrixXd::Zero(3, 2);
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 0, 1, 2;
  try {
    atlas_uvs(UV, FUV, (Eigen::VectorXi(2) << 0, 1).finished(), atlas_grid(2));
    ADD_FAILURE() << "no error";
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("shared by two charts"), std::string::npos) << e.what();
  }
}

TEST(AtlasGrid, ComposesTheImagesInTheirCells) {
  std::vector<cv::Mat> images;
  for (int k = 0; k < 3; ++k) images.emplace_back(8, 8, CV_8UC4, cv::Scalar(10 * (k + 1), 0, 0, 255));
  const cv::Mat atlas = compose_atlas(images, atlas_grid(3));
  ASSERT_EQ(atlas.rows, 16);
  ASSERT_EQ(atlas.cols, 16);
  EXPECT_EQ(atlas.at<cv::Vec4b>(2, 2)[0], 10);    // chart 0 top left
  EXPECT_EQ(atlas.at<cv::Vec4b>(2, 12)[0], 20);   // chart 1 top right
  EXPECT_EQ(atlas.at<cv::Vec4b>(12, 2)[0], 30);   // chart 2 bottom left
  EXPECT_EQ(atlas.at<cv::Vec4b>(12, 12)[3], 0);   // empty cell
}

}  // namespace
}  // namespace auvnet::texture
