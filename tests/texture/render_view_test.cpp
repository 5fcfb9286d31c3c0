// render_view against its camera: the pixels it covers are those whose centres Camera::project
// puts inside a face, alpha marks exactly those, colours come from the texture at the right
// (perspective-correct) place, and the same call gives the same bytes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "auvnet/texture/camera.h"
#include "auvnet/texture/error.h"
#include "auvnet/texture/render.h"
#include "test_meshes.h"

namespace auvnet::texture {
namespace {

// One white untextured triangle of circumradius `radius` around `centre`, facing `towards`.
geometry::Mesh triangle_around(const Eigen::Vector3d& centre, const Eigen::Vector3d& towards, double radius) {
  const Eigen::Vector3d a = towards.unitOrthogonal(), b = towards.normalized().cross(a);
  geometry::Mesh mesh;
  mesh.V.resize(3, 3);
  for (int k = 0; k < 3; ++k) {
    const double angle = 2.0 * M_PI * k / 3.0;
    mesh.V.row(k) = (centre + radius * (std::cos(angle) * a + std::sin(angle) * b)).transpose();
  }
  mesh.F = Eigen::RowVector3i(0, 1, 2);
  mesh.FM = Eigen::VectorXi::Zero(1);
  mesh.materials.resize(1);
  return mesh;
}

// Whether point p lies inside the 2D triangle (a, b, c), and how far from its nearest edge line.
std::pair<bool, double> inside(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& c) {
  auto side = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    const Eigen::Vector2d e = v - u;
    return (e.x() * (p.y() - u.y()) - e.y() * (p.x() - u.x())) / e.norm();
  };
  const double s[3] = {side(a, b), side(b, c), side(c, a)};
  const bool all_positive = s[0] > 0 && s[1] > 0 && s[2] > 0, all_negative = s[0] < 0 && s[1] < 0 && s[2] < 0;
  return {all_positive || all_negative, std::min({std::abs(s[0]), std::abs(s[1]), std::abs(s[2])})};
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && std::equal(a.datastart, a.dataend, b.datastart);
}

// A small triangle and a large one around a point off the image centre, seen by a ring camera
// from the side and above: the covered pixels are exactly those whose centres fall inside the
// triangle that Camera::project makes of the corners (a pixel within 1e-6 of an edge may go
// either way), the point itself lands in the pixel project() gives, and so does P (X, 1).
TEST(RenderView, CoversThePixelsWhoseCentresTheCameraProjectsIntoAFace) {
  const Camera camera = view_ring(12, {15, 35}, 2.2, 40, 128)[17];  // azimuth 150, elevation 35
  const Eigen::Vector3d point(-0.3, 0.45, 0.3);
  const Eigen::Vector3d pixel = camera.project(point);
  const Eigen::Vector3d h = camera.projection() * point.homogeneous();
  EXPECT_NEAR(h.x() / h.z(), pixel.x(), 1e-9);
  EXPECT_NEAR(h.y() / h.z(), pixel.y(), 1e-9);
  // Off centre on both axes, so that a flipped or shifted image would not pass.
  ASSERT_GT(std::abs(pixel.x() - 64), 15) << pixel.transpose();
  ASSERT_GT(std::abs(pixel.y() - 64), 15) << pixel.transpose();
  for (const double radius : {0.05, 0.4}) {
    const geometry::Mesh mesh = triangle_around(point, camera.eye - point, radius);
    const cv::Mat view = render_view(mesh, camera);
    ASSERT_EQ(view.type(), CV_8UC4);
    ASSERT_EQ(view.size(), cv::Size(128, 128));
    Eigen::Vector2d corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = camera.project(mesh.V.row(k).transpose()).head<2>();
    int covered = 0, checked = 0;
    for (int y = 0; y < view.rows; ++y) {
      for (int x = 0; x < view.cols; ++x) {
        const auto [in, margin] = inside({x + 0.5, y + 0.5}, corner[0], corner[1], corner[2]);
        const uchar alpha = view.at<cv::Vec4b>(y, x)[3];
        covered += alpha == 255;
        if (margin < 1e-6) continue;
        ++checked;
        EXPECT_EQ(alpha, in ? 255 : 0) << "pixel " << x << ", " << y << " of radius " << radius;
      }
    }
    EXPECT_GT(covered, radius < 0.1 ? 10 : 1000);
    EXPECT_EQ(view.at<cv::Vec4b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()))[3], 255);
    EXPECT_GT(checked, 128 * 128 - 10);
  }
}

// The textured cube from a corner: alpha is 255 on it and 0 around it, where the colour is 0 too;
// rendering again gives the same bytes.
TEST(RenderView, MarksTheShapeInAlphaAndGivesTheSameBytesEveryTime) {
  const geometry::Mesh cube = test::cube_with_textured_top(4);
  Camera camera;
  camera.eye = {2.5, 2.0, 3.0};
  camera.target = {0.5, 0.5, 0.5};
  camera.up = {0, 0, 1};
  camera.size = 96;
  const cv::Mat view = render_view(cube, camera);
  int covered = 0;
  for (int y = 0; y < view.rows; ++y) {
    for (int x = 0; x < view.cols; ++x) {
      const cv::Vec4b p = view.at<cv::Vec4b>(y, x);
      ASSERT_TRUE(p[3] == 0 || p[3] == 255) << x << ", " << y;
      if (p[3] == 0) {
        EXPECT_EQ(p, cv::Vec4b(0, 0, 0, 0)) << x << ", " << y;
      }
      covered += p[3] == 255;
    }
  }
  const Eigen::Vector3d top = camera.project({0.5, 0.5, 1.0});  // the textured top's centre
  EXPECT_EQ(view.at<cv::Vec4b>(static_cast<int>(top.y()), static_cast<int>(top.x()))[3], 255);
  EXPECT_EQ(view.at<cv::Vec4b>(0, 0)[3], 0);
  EXPECT_EQ(view.at<cv::Vec4b>(95, 95)[3], 0);
  EXPECT_GT(covered, 500);
  EXPECT_TRUE(same_bytes(view, render_view(cube, camera)));
}

// checker_quad(2, 4) (the unit square at z = 0, UV = (x, y); cells of u and v: parity 0 opaque blue
// (51, 102, 204), parity 1 yellow (255, 204, 0) at alpha 128) seen from far along +z, so that
// the headlight's shade is 1 to within 1e-5: blue shows as BGR (204, 102, 51), the yellow blended
// over black as 255 (c a) = (0, 102.4, 128) and alpha 255.
TEST(RenderView, BlendsTranslucentTexelsOverBlackAndKeepsAlphaOpaque) {
  const geometry::Mesh quad = test::checker_quad(2, 4);
  Camera camera;
  camera.eye = {0.5, 0.5, 100};
  camera.target = {0.5, 0.5, 0};
  camera.fov_degrees = 2 * std::atan(0.6 / 100) * 180 / M_PI;
  camera.size = 64;
  const cv::Mat view = render_view(quad, camera);
  auto at = [&](double u, double v) {
    const Eigen::Vector3d p = camera.project({u, v, 0});
    return view.at<cv::Vec4b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  };
  EXPECT_EQ(at(0.25, 0.25), cv::Vec4b(204, 102, 51, 255));  // cell (0, 0)
  EXPECT_EQ(at(0.25, 0.75), cv::Vec4b(0, 102, 128, 255));   // cell (0, 1)
  EXPECT_EQ(at(0.75, 0.25), cv::Vec4b(0, 102, 128, 255));   // cell (1, 0)
  EXPECT_EQ(at(0.75, 0.75), cv::Vec4b(204, 102, 51, 255));  // cell (1, 1)
}

// The same quad at a grazing angle: its far half (v > .5) shrinks on screen. Screen-space (affine)
// interpolation would put the cell border v = .5 at the midpoint between the near and far edges'
// pixels, far from where it projects; the points at v = .4 and .6 (beyond the bilinear reads'
// blend around the border, 1/16) must show their own cells.
TEST(RenderView, LooksUpTexturesWithPerspectiveCorrectCoordinates) {
  const geometry::Mesh quad = test::checker_quad(2, 4);
  Camera camera;
  camera.eye = {0.5, -0.2, 0.2};
  camera.target = {0.5, 0.5, 0};
  camera.fov_degrees = 90;
  camera.size = 128;
  const cv::Mat view = render_view(quad, camera);
  auto at = [&](double u, double v) {
    const Eigen::Vector3d p = camera.project({u, v, 0});
    return view.at<cv::Vec4b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  };
  // Shaded blue keeps B = 4 R; the yellow over black has no B at all.
  auto blue = [](const cv::Vec4b& p) { return p[3] == 255 && p[0] > 3 * p[2] && p[2] > 0; };
  auto yellow = [](const cv::Vec4b& p) { return p[3] == 255 && p[0] == 0 && p[2] > 50; };
  for (const double u : {0.1, 0.25, 0.4}) {
    EXPECT_TRUE(blue(at(u, 0.25)) && blue(at(u, 0.4))) << "u " << u << ": " << at(u, 0.4);
    EXPECT_TRUE(yellow(at(u, 0.6)) && yellow(at(u, 0.9))) << "u " << u << ": " << at(u, 0.6);
  }
  // The border's screen row, and the midpoint an affine interpolation would draw it at, differ.
  const double near_row = camera.project({0.25, 0, 0}).y(), far_row = camera.project({0.25, 1, 0}).y();
  EXPECT_GT(std::abs(camera.project({0.25, 0.5, 0}).y() - 0.5 * (near_row + far_row)), 10.0);
}

// A face behind the camera and one that crosses the plane of the eye are skipped: the view is that
// of the quad in front alone. From further back both are in front and hide the quad's middle.
TEST(RenderView, SkipsFacesBehindTheCameraOrCrossingItsNearPlane) {
  const geometry::Mesh quad = test::checker_quad(2, 4);
  geometry::Mesh mesh = quad;
  mesh.V.conservativeResize(8, 3);
  mesh.V.bottomRows(4) << -5, -5, 2, 5, -5, 2, 0, 5, 0.2, 0, 5, 2;
  mesh.F.conservativeResize(4, 3);
  mesh.F.row(2) << 4, 5, 6;  // two corners behind the eye, one in front
  mesh.F.row(3) << 4, 5, 7;  // all behind
  mesh.FUV.conservativeResize(4, 3);
  mesh.FUV.bottomRows(2) = quad.FUV.topRows(2);
  mesh.FM = Eigen::VectorXi::Zero(4);
  Camera camera;
  camera.eye = {0.5, 0.5, 1.0};
  camera.target = {0.5, 0.5, 0};
  camera.fov_degrees = 90;
  camera.size = 48;
  EXPECT_TRUE(same_bytes(render_view(mesh, camera), render_view(quad, camera)));
  camera.eye.z() = 3.0;
  EXPECT_FALSE(same_bytes(render_view(mesh, camera), render_view(quad, camera)));
}

TEST(RenderView, RejectsABadCameraOrAnEmptyMesh) {
  const geometry::Mesh quad = test::checker_quad(2, 4);
  Camera camera;
  camera.eye = {0.5, 0.5, 2};
  camera.target = {0.5, 0.5, 0};
  EXPECT_NO_THROW(render_view(quad, camera));
  EXPECT_THROW(render_view(geometry::Mesh(), camera), TextureError);
  for (const int size : {0, -3, 20000}) {
    Camera bad = camera;
    bad.size = size;
    EXPECT_THROW(render_view(quad, bad), TextureError) << size;
  }
  for (const double fov : {0.0, 180.0}) {
    Camera bad = camera;
    bad.fov_degrees = fov;
    EXPECT_THROW(render_view(quad, bad), TextureError) << fov;
  }
  Camera at_target = camera;
  at_target.eye = at_target.target;
  EXPECT_THROW(render_view(quad, at_target), TextureError);
  Camera parallel = camera;
  parallel.up = {0, 0, 1};
  EXPECT_THROW(render_view(quad, parallel), TextureError);
}

}  // namespace
}  // namespace auvnet::texture
