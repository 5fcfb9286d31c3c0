// Camera and view_ring against values worked out by hand: where a point lands, the ring's layout
// and order, and the cameras that cannot be.
#include "auvnet/texture/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "auvnet/texture/error.h"

namespace auvnet::texture {
namespace {

Camera camera_at(const Eigen::Vector3d& eye) {
  Camera camera;
  camera.eye = eye;
  return camera;
}

// From (0, 0, 5) towards the origin, +y up, 90 degrees over 100 pixels: f = 50 / tan(45) = 50 and
// the centre is (50, 50). The camera's axes are right +x, down -y, forward -z, so (1, 1, 0) sits
// at (1, -1, 5) in them: pixel (50 + 50 / 5, 50 - 50 / 5) = (60, 40), above and right of the
// centre, at depth 5.
TEST(Camera, ProjectsAPointWhereThePinholeModelPutsIt) {
  Camera camera = camera_at({0, 0, 5});
  camera.fov_degrees = 90;
  camera.size = 100;
  const Eigen::Vector3d pixel = camera.project({1, 1, 0});
  EXPECT_NEAR(pixel.x(), 60.0, 1e-12);
  EXPECT_NEAR(pixel.y(), 40.0, 1e-12);
  EXPECT_NEAR(pixel.z(), 5.0, 1e-12);
  EXPECT_NEAR(camera.project({0, 0, -3}).z(), 8.0, 1e-12);
  EXPECT_LT(camera.project({0, 0, 6}).z(), 0.0);  // behind the camera

  Eigen::Matrix<double, 3, 4> expected;
  expected << 50, 0, -50, 250, 0, -50, -50, 250, 0, 0, -1, 5;  // K [R | -R eye], R rows x, -y, -z
  EXPECT_TRUE(camera.projection().isApprox(expected, 1e-12)) << camera.projection();
}

TEST(Camera, RejectsCamerasThatCannotBe) {
  auto rejected = [](const Camera& camera, const std::string& words) {
    try {
      camera.projection();
      ADD_FAILURE() << "accepted; expected an error with '" << words << "'";
    } catch (const TextureError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_THROW(camera.project({0, 0, 0}), TextureError);
  };
  Camera camera = camera_at({0, 0, 2});
  camera.size = 0;
  rejected(camera, "the side must be from 1 to 16384");
  camera.size = 16385;
  rejected(camera, "the side must be from 1 to 16384");
  camera.size = 64;
  for (const double fov : {0.0, -10.0, 180.0, 200.0, std::nan("")}) {
    camera.fov_degrees = fov;
    rejected(camera, "strictly between 0 and 180");
  }
  camera.fov_degrees = 40;
  rejected(camera_at({0, 0, 0}), "whose eye is its target");
  camera.up = {0, 0, -3};  // along the view direction
  rejected(camera, "parallel to its view direction");
  camera.up = {1e-9, 0, 1};
  rejected(camera, "parallel to its view direction");
  camera.up = {0, 0, 0};
  rejected(camera, "zero or parallel");
  rejected(camera_at({NAN, 0, 1}), "non-finite");
  camera.up = {0, 1, 1};  // not orthogonal to the view direction, but not parallel: fine
  EXPECT_NO_THROW(camera.projection());
}

// 12 azimuths at 15 and 35 degrees, 2.2 from the origin: camera 0 in front (+x), 3 (90 degrees,
// counter-clockwise seen from above) on -z, 6 behind (-x), 9 on +z; cameras 12..23 the same at 35.
TEST(ViewRing, PlacesTheCamerasOnCirclesAroundTheOriginLookingAtIt) {
  const std::vector<Camera> ring = view_ring(12, {15, 35}, 2.2, 40, 128);
  ASSERT_EQ(ring.size(), 24u);
  for (size_t i = 0; i < ring.size(); ++i) {
    const Camera& camera = ring[i];
    EXPECT_NEAR(camera.eye.norm(), 2.2, 1e-12) << i;
    EXPECT_EQ(camera.target, Eigen::Vector3d::Zero()) << i;
    EXPECT_EQ(camera.up, Eigen::Vector3d::UnitY()) << i;
    EXPECT_EQ(camera.size, 128);
    EXPECT_EQ(camera.fov_degrees, 40);
    const double elevation = i < 12 ? 15.0 : 35.0;
    EXPECT_NEAR(std::asin(camera.eye.y() / 2.2) * 180 / M_PI, elevation, 1e-9) << i;
    // The look direction (the third row of R) points from the eye to the origin, which lands at
    // the image centre.
    EXPECT_TRUE(camera.projection().row(2).head<3>().transpose().isApprox(-camera.eye.normalized(), 1e-12)) << i;
    const Eigen::Vector3d centre = camera.project(Eigen::Vector3d::Zero());
    EXPECT_NEAR(centre.x(), 64.0, 1e-9);
    EXPECT_NEAR(centre.y(), 64.0, 1e-9);
  }
  const double flat = 2.2 * std::cos(15 * M_PI / 180);
  EXPECT_TRUE(ring[0].eye.isApprox(Eigen::Vector3d(flat, ring[0].eye.y(), 0), 1e-12)) << ring[0].eye;
  EXPECT_TRUE(ring[3].eye.isApprox(Eigen::Vector3d(0, ring[3].eye.y(), -flat), 1e-12)) << ring[3].eye;
  EXPECT_TRUE(ring[6].eye.isApprox(Eigen::Vector3d(-flat, ring[6].eye.y(), 0), 1e-12)) << ring[6].eye;
  EXPECT_TRUE(ring[9].eye.isApprox(Eigen::Vector3d(0, ring[9].eye.y(), flat), 1e-12)) << ring[9].eye;
  EXPECT_NEAR(ring[12].eye.x(), 2.2 * std::cos(35 * M_PI / 180), 1e-12);
  // Seen from the front, +z (the car's right) is on the image's left and +y up.
  EXPECT_LT(ring[0].project({0, 0, 0.3}).x(), 64.0);
  EXPECT_LT(ring[0].project({0, 0.3, 0}).y(), 64.0);
}

TEST(ViewRing, RejectsRingsThatCannotBe) {
  EXPECT_THROW(view_ring(0, {15}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(3601, {15}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15, 90}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {-90}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {NAN}, 2.2, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15}, 0, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15}, INFINITY, 40, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15}, 2.2, 0, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15}, 2.2, 180, 128), TextureError);
  EXPECT_THROW(view_ring(12, {15}, 2.2, 40, 0), TextureError);
  EXPECT_EQ(view_ring(1, {-89.9}, 1, 179.9, 1).size(), 1u);
}

}  // namespace
}  // namespace auvnet::texture
