#pragma once
// A pinhole camera whose projection is known exactly, for the views a network is trained on
// (render_view in render.h): whoever reads the images (the SVR network, a test) gets the matrix
// that made them. Image coordinates: x to the right, y down, origin at the image's top-left
// corner; pixel (i, j) covers [i, i + 1) x [j, j + 1), its centre at (i + .5, j + .5).
#include <Eigen/Core>
#include <vector>

namespace auvnet::texture {

// Looks from `eye` at `target` with `up` pointing up in the image (not parallel to the view
// direction; it need not be orthogonal to it). Square images of size x size pixels whose vertical
// (and horizontal) field of view is fov_degrees. projection() and project() throw TextureError
// for a camera that cannot be: size outside 1..16384, fov outside (0, 180), eye == target,
// non-finite coordinates, up zero or parallel to the view direction.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();  // to be set: a camera at its target is rejected
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double fov_degrees = 40.0;
  int size = 128;

  // P = K [R | t], 3 by 4: for a point X, P (X, 1) = depth (x, y, 1) with (x, y) its pixel
  // coordinates and depth its distance along the view axis (negative behind the camera). R's rows
  // are the camera's right, down and forward axes, t = -R eye, K = [f 0 c; 0 f c; 0 0 1] with
  // f = size / (2 tan(fov / 2)) and c = size / 2 (the image centre).
  Eigen::Matrix<double, 3, 4> projection() const;

  // (pixel x, pixel y, depth) of a point, from projection() (infinite x, y at depth 0).
  Eigen::Vector3d project(const Eigen::Vector3d& point) const;
};

// Cameras on circles around the origin, looking at it, up +y: for each elevation (degrees above
// the x-z plane, in (-90, 90)) in turn, `azimuths` cameras at azimuth 360 k / azimuths degrees,
// k = 0, 1, ..., all at `distance` from the origin. Azimuth 0 is on +x (in the datasets' frame,
// +x front and +y up, the shape seen from the front) and azimuths grow counter-clockwise seen
// from above (about +y: azimuth 90 is on -z), so the eye is
// distance (cos e cos a, sin e, -cos e sin a).
//   returns  azimuths * elevations_degrees.size() cameras, elevation-major: camera
//            e * azimuths + k has elevation e and azimuth k
// Throws TextureError for azimuths outside 1..3600, no elevations, one outside (-90, 90), a
// distance that is not positive and finite, or a fov or size that Camera rejects.
std::vector<Camera> view_ring(int azimuths, const std::vector<double>& elevations_degrees, double distance,
                              double fov_degrees, int size);

}  // namespace auvnet::texture
