#pragma once
// The car prior with a chart per side ("cars-sides"), beyond the paper. The paper's car priors
// project the whole car onto (x, z) from above, which squeezes its sides (doors, side windows,
// wheel arches) into slivers at the rim of the top chart. Here the car is cut along its vertical
// middle plane and each half is seen from its side, with the surfaces that turn away from the
// viewer (roof, bonnet, nose, tail, underside) unrolled outwards around the side view by their
// depth, so no part is squeezed.
//
// Charts (cars facing +x, up +y, sides +-z, in the unit cube): 0 the left half (p_z above the
// box centre), 1 the right half. The UV target is one continuous function of position, the same
// for both charts, so the learner's one UV mapper can follow it: the two halves meet where the
// charts meet, along the middle of the roof, bonnet and underside (the fold between the two
// chart images, as the top and bottom charts of the paper's priors meet at the car's rim).
//
// With x^, y^, z^ the point scaled to the shape's box of points ([-1, 1] per axis):
//   (X, Y) = (a x^, b y^)                  the side view on a typical car's half extents a, b
//   d      = c (1 - |z^|)                  the depth below the near side, c the typical half width
//   uv     = (X, Y) + d nu                 nu the outward normal of the rounded box
//                                          |x^|^4 + |y^|^4 (pointing up on the roof, forward on
//                                          the nose), 0 at the centre of the side view
// The right half is seen mirrored (seen from the left through the car), the price of one
// continuous target.
#include <string>

#include "auvnet/geometry/prior.h"

namespace auvnet::geometry {

//   shape_points  the shape's points, whose box scales every point
//   cloud         #P points with unit normals, car facing +x, up +y, in the unit cube
//   returns       masks #P by 2 one-hot (left, right), uv #P by 2
// On input checked by Prior::targets_at.
PriorTargets car_sides_prior(const PointCloud& shape_points, const PointCloud& cloud, const std::string& shape);

}  // namespace auvnet::geometry
