#pragma once
// The input check every prior makes before computing its targets (prior.cpp).
#include <string>

#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

// Throws GeometryError naming `shape` unless the cloud has one normal per point and every
// position and normal is finite (a prior never turns bad input into NaN targets).
void check_prior_input(const PointCloud& cloud, const std::string& shape);

}  // namespace auvnet::geometry
