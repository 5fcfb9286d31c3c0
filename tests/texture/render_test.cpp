// render_preview on a mesh whose picture can be worked out by hand: where the mesh lands in the
// image, which colour each part shows, which of two surfaces is in front.
#include "auvnet/texture/render.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_meshes.h"

namespace auvnet::texture {
namespace {

// checker_quad(2, 4) (the unit square at z = 0, cells (i, j) of u and v: parity 0 opaque blue
// (51, 102, 204), parity 1 yellow at alpha 128) with a red untextured square [.25, .75]^2 at
// z = .5 in front of it, listed first so that drawing order alone would hide it.
geometry::Mesh quad_behind_red_square() {
  const geometry::Mesh quad = test::checker_quad(2, 4);
  geometry::Mesh mesh = quad;
  mesh.V.resize(8, 3);
  mesh.V.topRows(4) = quad.V;
  mesh.V.bottomRows(4) << .25, .25, .5, .75, .25, .5, .75, .75, .5, .25, .75, .5;
  mesh.F.resize(4, 3);
  mesh.F << 4, 5, 6, 4, 6, 7, quad.F.row(0), quad.F.row(1);
  mesh.FUV.resize(4, 3);
  mesh.FUV << quad.FUV.row(0), quad.FUV.row(1), quad.FUV.row(0), quad.FUV.row(1);
  mesh.FM = Eigen::Vector4i(1, 1, 0, 0);
  geometry::Material red;
  red.diffuse = Eigen::Vector4f(1, 0, 0, 1);
  mesh.materials.push_back(red);
  return mesh;
}

// The bounding box of the pixels that are not the white background.
cv::Rect drawn_box(const cv::Mat& image) {
  int x0 = image.cols, y0 = image.rows, x1 = -1, y1 = -1;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (image.at<cv::Vec3b>(y, x) != cv::Vec3b(255, 255, 255)) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

// Seen from +z with +y up in a 100 x 60 image: the mesh's half extents are .5 and .5, so the scale
// is .48 * min(100 / .5, 60 / .5) = 57.6 pixels per unit around the centre (50, 30). The unit square
// covers x 50 -+ 28.8 = [21.2, 78.8] and y [1.2, 58.8]: the pixels whose centres lie inside are
// columns 21 ..78 and rows 1 .. 58. The red square covers x [35.6, 64.4], y [15.6, 44.4]. Each face
// looks straight at the viewer, so the shading is 1 and the colours are the texture's: opaque blue
// (BGR 204 102 51) and the yellow (255, 204, 0) at alpha 128 over white, 255 (c a + 1 - a) =
// BGR (127, 229, 255) (the green 0.8 * 128 + 127 = 229.4). The pixels read below lie at least half
// a texel inside their checker cell, so the bilinear reads do not blend two cells.
TEST(RenderPreview, PutsTheMeshInTheBoxItsExtentGivesWithItsColoursAndTheNearerSurfaceInFront) {
  const geometry::Mesh mesh = quad_behind_red_square();
  const cv::Vec3b blue(204, 102, 51), yellow(127, 229, 255), red(0, 0, 255);
  const cv::Mat front = render_preview(mesh, {0, 0, 1}, {0, 1, 0}, 100, 60);
  ASSERT_EQ(front.size(), cv::Size(100, 60));
  ASSERT_EQ(front.type(), CV_8UC3);
  EXPECT_EQ(drawn_box(front), cv::Rect(21, 1, 58, 58));
  // Cell (0, 1) (u < .5, v > .5) is at the top left, cell (0, 0) at the bottom left, (1, 0) at the
  // bottom right; the red square covers the middle.
  EXPECT_EQ(front.at<cv::Vec3b>(8, 25), yellow);
  EXPECT_EQ(front.at<cv::Vec3b>(52, 25), blue);
  EXPECT_EQ(front.at<cv::Vec3b>(52, 72), yellow);
  EXPECT_EQ(front.at<cv::Vec3b>(16, 36), red);
  EXPECT_EQ(front.at<cv::Vec3b>(43, 63), red);
  EXPECT_EQ(front.at<cv::Vec3b>(20, 34), yellow);  // just left of the red square: cell (0, 1)

  // Up along -y turns the picture by half a turn (right is now -x); seen from -z (+y up), left and
  // right swap and the checker square is in front: the red one is hidden behind it.
  const cv::Mat upside_down = render_preview(mesh, {0, 0, 1}, {0, -1, 0}, 100, 60);
  EXPECT_EQ(upside_down.at<cv::Vec3b>(8, 25), yellow);  // cell (1, 0) is now at the top left
  EXPECT_EQ(upside_down.at<cv::Vec3b>(8, 72), blue);    // cell (0, 0) at the top right
  const cv::Mat back = render_preview(mesh, {0, 0, -1}, {0, 1, 0}, 100, 60);
  EXPECT_EQ(drawn_box(back), cv::Rect(21, 1, 58, 58));
  EXPECT_EQ(back.at<cv::Vec3b>(52, 72), blue);  // cell (0, 0) at the bottom right
  EXPECT_EQ(back.at<cv::Vec3b>(8, 25), blue);   // cell (1, 1) at the top left
  EXPECT_EQ(back.at<cv::Vec3b>(40, 45), yellow);  // cell (1, 0), where the red square is behind
}

}  // namespace
}  // namespace auvnet::texture
