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
#include "prior_check.h"

namespace auvnet::geometry {

// p_seat^y: the highest point in the column 0 < x < 0.1, -0.05 < z < 0.05 (strict bounds).
//   cloud  #P points of a chair facing +x, up +y, in the unit cube
//   returns the seat height
// Throws GeometryError naming `shape` when no point lies in the column.
float chair_seat_height(const PointCloud& cloud, const std::string& shape);

// The "shapenet-chairs" prior.
//   cloud  #P points with unit normals, chair facing +x, up +y, in the unit cube
//   returns masks #P by 4 (columns a, b, c, d above), uv #P by 2 the radial target t_i
// Throws GeometryError naming `shape` on bad input or an empty seat column.
PriorTargets chair_prior(const PointCloud& cloud, const std::string& shape);

}  // namespace auvnet::geometry
