#pragma once
// Axis frames and the normalisation of a shape into a dataset's frame and the unit cube.
#include <Eigen/Core>
#include <string>

#include "auvnet/geometry/mesh.h"

namespace auvnet::geometry {

// Which way a shape's top and front point, as unit axis vectors.
struct Frame {
  Eigen::Vector3d up{0.0, 1.0, 0.0};
  Eigen::Vector3d front{1.0, 0.0, 0.0};
};

// "x", "+x", "-y", "Z" ... to a unit axis vector. Throws GeometryError for anything else.
Eigen::Vector3d parse_axis(const std::string& text);

// "+x", "-z", ... for an axis vector returned by parse_axis.
std::string axis_name(const Eigen::Vector3d& axis);

// Frame from axis names; throws GeometryError when up and front are not perpendicular.
Frame make_frame(const std::string& up, const std::string& front);

// The rotation R with R * source.up = target.up and R * source.front = target.front
// (a proper rotation: right-handedness is kept).
Eigen::Matrix3d rotation_between(const Frame& source, const Frame& target);

// The similarity that rotates `source` into `target`, then centres the bounding box at the origin
// and scales its longest side to 1, so the shape lies in [-0.5, 0.5]^3 (as the paper does).
//   returns 4 by 4 matrix acting on homogeneous column vectors (source -> normalised)
Eigen::Matrix4d unit_cube_transform(const Mesh& mesh, const Frame& source, const Frame& target);

// Applies a similarity transform to positions and normals (normals stay unit).
void transform_mesh(Mesh& mesh, const Eigen::Matrix4d& transform);

}  // namespace auvnet::geometry
