#include "auvnet/geometry/frame.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "auvnet/geometry/error.h"

namespace auvnet::geometry {

Eigen::Vector3d parse_axis(const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  double sign = 1.0;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    sign = s[0] == '-' ? -1.0 : 1.0;
    s.erase(0, 1);
  }
  if (s.size() != 1 || s[0] < 'x' || s[0] > 'z') {
    throw GeometryError("axis '" + text + "': expected x, y or z with an optional sign (e.g. -z)");
  }
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[s[0] - 'x'] = sign;
  return axis;
}

std::string axis_name(const Eigen::Vector3d& axis) {
  Eigen::Index i = 0;
  axis.cwiseAbs().maxCoeff(&i);
  return std::string(axis[i] < 0 ? "-" : "+") + static_cast<char>('x' + i);
}

Frame make_frame(const std::string& up, const std::string& front) {
  Frame frame{parse_axis(up), parse_axis(front)};
  if (std::abs(frame.up.dot(frame.front)) > 1e-9) {
    throw GeometryError("axes up '" + up + "' and front '" + front + "' must be perpendicular");
  }
  return frame;
}

namespace {

// Columns: up, front, and their cross product, so the basis is right-handed.
Eigen::Matrix3d basis_of(const Frame& frame) {
  Eigen::Matrix3d basis;
  basis << frame.up, frame.front, frame.up.cross(frame.front);
  return basis;
}

}  // namespace

Eigen::Matrix3d rotation_between(const Frame& source, const Frame& target) {
  // Both bases are orthonormal, so the inverse of the source basis is its transpose.
  return basis_of(target) * basis_of(source).transpose();
}

Eigen::Matrix4d unit_cube_transform(const Mesh& mesh, const Frame& source, const Frame& target) {
  const Eigen::Matrix3d rotation = rotation_between(source, target);
  const Eigen::MatrixXd rotated = mesh.V * rotation.transpose();
  const Eigen::Vector3d lo = rotated.colwise().minCoeff();
  const Eigen::Vector3d hi = rotated.colwise().maxCoeff();
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0)) throw GeometryError("cannot normalise a shape whose bounding box is a point");
  const double scale = 1.0 / extent;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
  transform.topLeftCorner<3, 3>() = scale * rotation;
  transform.topRightCorner<3, 1>() = -scale * 0.5 * (lo + hi);
  return transform;
}

void transform_mesh(Mesh& mesh, const Eigen::Matrix4d& transform) {
  const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
  const Eigen::RowVector3d offset = transform.topRightCorner<3, 1>().transpose();
  mesh.V = (mesh.V * linear.transpose()).rowwise() + offset;
  if (mesh.N.rows() > 0) {
    const Eigen::Matrix3d normal_map = linear.inverse().transpose();
    mesh.N = mesh.N * normal_map.transpose();
    for (Eigen::Index i = 0; i < mesh.N.rows(); ++i) {
      const double length = mesh.N.row(i).norm();
      if (length > 0.0) mesh.N.row(i) /= length;  // a zero normal stays zero: sampling ignores it
    }
  }
}

}  // namespace auvnet::geometry
