#pragma once
// Internals shared by prior.cpp (the registry) and prior_chairs.cpp (the ShapeNet chairs prior).
//
// Chair charts (supplementary Sec. 2.6), mask columns in the order a, b, c, d:
//   a = m' m''          upper part facing the view point above the chair (seat top, front of back)
//   b = (1 - m') m''    upper part facing away from it (rear of back, seat underside)
//   c = m' (1 - m'')    lower part facing it (inner sides of the legs)
//   d = (1 - m')(1 - m'') lower part facing away (outer sides of the legs)
// i.e. [a c; b d] = [m'; 1 - m'] * [m'', 1 - m'']; column k is basis generator k.
#include <string>

#include "auvnet/geometry/prior.h"

namespace auvnet::geometry {

struct SeatHeight {
  float y = 0;        // p_seat^y
  float widen = 1;    // how many times the column was grown to hold a point: 1 = the paper's
};

// p_seat^y: the highest point in the column 0 < x < 0.1, -0.05 < z < 0.05 (strict bounds); where
// no point lies there (a hole in the seat), in the column grown 2, 4, ... 32 times about its
// centre line x = 0.05, z = 0, the first that holds a point.
//   cloud  #P points of a chair facing +x, up +y, in the unit cube
//   returns the seat height and the growth used
// Throws GeometryError naming `shape` when the cloud is empty.
SeatHeight chair_seat_height(const PointCloud& cloud, const std::string& shape);

// The "shapenet-chairs" prior.
//   shape_points  the chair's points, which give its seat height and top (p_max^y)
//   cloud         #P points with unit normals, chair facing +x, up +y, in the unit cube
//   returns masks #P by 4 (columns a, b, c, d above), uv #P by 2 the radial target t_i, and a
//           note when the seat column had to be grown
// On input checked by Prior::targets_at; throws GeometryError naming `shape` when it has no points.
PriorTargets chair_prior(const PointCloud& shape_points, const PointCloud& cloud, const std::string& shape);

}  // namespace auvnet::geometry
