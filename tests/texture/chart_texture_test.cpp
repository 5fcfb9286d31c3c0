#include "auvnet/texture/chart_texture.h"

#include <gtest/gtest.h>

#include "auvnet/texture/round_trip.h"
#include "test_meshes.h"

namespace auvnet::texture {
namespace {

// The checker quad's texture, resampled through its own UVs at the texture's own size, must come
// back texel for texel: every texel centre lies inside a face and reads its exact surface colour.
TEST(ChartTexture, ResamplingAtTheSourceSizeIsExact) {
  const geometry::Mesh quad = test::checker_quad(4, 8);  // 32 x 32 texels
  const Eigen::VectorXi one_chart = Eigen::VectorXi::Zero(quad.F.rows());
  const ChartTexture chart = chart_texture(quad, quad.UV, quad.FUV, one_chart, 0, TextureOptions{32, 4, 2.0});
  ASSERT_EQ(chart.rgba.rows, 32);
  cv::Mat difference;
  cv::absdiff(chart.rgba, quad.materials[0].texture, difference);
  EXPECT_EQ(cv::countNonZero(difference.reshape(1)), 0);
  EXPECT_EQ(cv::countNonZero(chart.face < 0), 0);  // the quad covers the whole image
}

// The quad in the middle of a 64-texel image: the middle holds the checker texture, the rest is
// filled (gutter and inpainting) from it, and colours read back through the UVs at any point of
// the surface are the original's exactly.
//
// Why exactly, and why the texture gets a border ring: a bilinear read within half a texel of the
// quad's border also takes the texel across it. The original's texture repeats there
// (lookup_bilinear wraps: at u = 1 it reads column 0), the chart reads its gutter, which continues
// the border texels. With the plain checker those differ (a cell of the other colour across the
// wrap), by up to half the checker's contrast in the band of half a texel along the border, 6 %
// of the area: the mean error of some 3/255 that this test used to allow. With a border ring of
// one colour both reads give that colour, so every read is the same four texel values with the
// same weights (the chart's coordinates are the original's halved plus 1/4: rounding of 1e-16).
TEST(ChartTexture, FillsWhatNoFaceCoversAndRoundTripsExactly) {
  geometry::Mesh quad = test::checker_quad(4, 8);  // 32 x 32 texels
  cv::Mat& texture = quad.materials[0].texture;
  const cv::Vec4b ring = texture.at<cv::Vec4b>(0, 8);  // a cell of parity 1
  texture.row(0).setTo(ring);
  texture.row(31).setTo(ring);
  texture.col(0).setTo(ring);
  texture.col(31).setTo(ring);
  const Eigen::MatrixXd UV = (quad.UV * 0.5).array() + 0.25;
  const ChartTexture chart = chart_texture(quad, UV, quad.FUV, Eigen::VectorXi::Zero(quad.F.rows()), 0,
                                           TextureOptions{64, 4, 2.0});
  cv::Mat difference;
  cv::absdiff(chart.rgba(cv::Rect(16, 16, 32, 32)), texture, difference);
  EXPECT_EQ(cv::countNonZero(difference.reshape(1)), 0);
  // Nothing is left transparent black: every texel got a colour of the texture.
  std::vector<cv::Mat> channels;
  cv::split(chart.rgba, channels);
  EXPECT_EQ(cv::countNonZero(channels[3] == 0), 0);

  AlignedShape shape;
  shape.mesh = quad;
  shape.mesh.UV = UV;
  shape.mesh.FM = Eigen::VectorXi::Zero(quad.F.rows());
  shape.charts = {chart};
  const RoundTripError error = round_trip_error(quad, shape, 4000, 7);
  EXPECT_EQ(error.points, 4000);
  EXPECT_GT(error.covered_share, 0.99);
  // In 0..255: float rounding of the bilinear weights only.
  EXPECT_LT(error.all.maxCoeff(), 1e-3) << error.all.transpose();
}

// Two faces on top of each other in UV space: the one farther from the origin owns the texels.
TEST(ChartTexture, TheOuterFaceWinsWhereFacesOverlap) {
  geometry::Mesh mesh;
  mesh.V.resize(6, 3);
  mesh.V << 0, 0, 0.1, 1, 0, 0.1, 0, 1, 0.1,  // inner face
      0, 0, 2, 1, 0, 2, 0, 1, 2;              // outer face
  mesh.F.resize(2, 3);
  mesh.F << 0, 1, 2, 3, 4, 5;
  mesh.FM = Eigen::VectorXi::Zero(2);
  geometry::Material material;
  mesh.materials = {material};
  Eigen::MatrixXd UV(3, 2);
  UV << 0, 0, 1, 0, 0, 1;
  Eigen::MatrixXi FUV(2, 3);
  FUV << 0, 1, 2, 0, 1, 2;
  const ChartTexture chart = chart_texture(mesh, UV, FUV, Eigen::VectorXi::Zero(2), 0, TextureOptions{16, 2, 2.0});
  EXPECT_EQ(chart.face.at<int>(12, 3), 1);
  EXPECT_EQ(chart.face.at<int>(15, 0), 1);
}

}  // namespace
}  // namespace auvnet::texture
