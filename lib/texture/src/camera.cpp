#include "auvnet/texture/camera.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "auvnet/texture/error.h"

namespace auvnet::texture {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxCameraSize = 16384;  // render_preview's limit too

// Numbers as a user typed them ("180", not std::to_string's "180.000000").
std::string number_text(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

std::string point_text(const Eigen::Vector3d& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ", " + number_text(p.z()) + ")";
}

// The checks of a camera's lens, shared by view_ring (which checks them before making cameras).
void check_lens(double fov_degrees, int size) {
  if (size < 1 || size > kMaxCameraSize) {
    throw TextureError("a camera image of " + std::to_string(size) + " pixels: the side must be from 1 to " +
                       std::to_string(kMaxCameraSize));
  }
  if (!(fov_degrees > 0.0 && fov_degrees < 180.0)) {
    throw TextureError("a camera field of view of " + number_text(fov_degrees) +
                       " degrees: it must lie strictly between 0 and 180");
  }
}

}  // namespace

Eigen::Matrix<double, 3, 4> Camera::projection() const {
  check_lens(fov_degrees, size);
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite()) {
    throw TextureError("a camera with a non-finite eye " + point_text(eye) + ", target " + point_text(target) +
                       " or up " + point_text(up));
  }
  if (eye == target) throw TextureError("a camera whose eye is its target " + point_text(eye) + ": no view direction");
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d side = forward.cross(up);
  // sin(angle) below 1e-6: the image's roll would hang on rounding.
  if (!(side.norm() > 1e-6 * up.norm())) {
    throw TextureError("a camera whose up " + point_text(up) + " is zero or parallel to its view direction " +
                       point_text(forward));
  }
  const Eigen::Vector3d right = side.normalized(), down = forward.cross(right);
  Eigen::Matrix3d R;
  R << right.transpose(), down.transpose(), forward.transpose();
  const double f = 0.5 * size / std::tan(0.5 * fov_degrees * kPi / 180.0), c = 0.5 * size;
  Eigen::Matrix3d K;
  K << f, 0, c, 0, f, c, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> Rt;
  Rt << R, -R * eye;
  return K * Rt;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d h = projection() * point.homogeneous();
  return {h.x() / h.z(), h.y() / h.z(), h.z()};
}

std::vector<Camera> view_ring(int azimuths, const std::vector<double>& elevations_degrees, double distance,
                              double fov_degrees, int size) {
  if (azimuths < 1 || azimuths > 3600) {
    throw TextureError("a view ring of " + std::to_string(azimuths) + " azimuths: it must be from 1 to 3600");
  }
  if (elevations_degrees.empty()) throw TextureError("a view ring without elevations: give at least one");
  for (const double e : elevations_degrees) {
    if (!(e > -90.0 && e < 90.0)) {  // at the poles +y, the up direction, is the view direction
      throw TextureError("a view ring elevation of " + number_text(e) +
                         " degrees: it must lie strictly between -90 and 90");
    }
  }
  if (!(distance > 0.0 && std::isfinite(distance))) {
    throw TextureError("a view ring distance of " + number_text(distance) + ": it must be positive and finite");
  }
  check_lens(fov_degrees, size);
  std::vector<Camera> cameras;
  for (const double e : elevations_degrees) {
    for (int k = 0; k < azimuths; ++k) {
      const double a = 2.0 * kPi * k / azimuths, el = e * kPi / 180.0;
      Camera camera;
      camera.eye = distance * Eigen::Vector3d(std::cos(el) * std::cos(a), std::sin(el), -std::cos(el) * std::sin(a));
      camera.fov_degrees = fov_degrees;
      camera.size = size;
      cameras.push_back(camera);
    }
  }
  return cameras;
}

}  // namespace auvnet::texture
