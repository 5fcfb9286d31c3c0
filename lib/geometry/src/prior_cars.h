#pragma once
// The four-chart car prior ("cars-band-sides"), beyond the paper: the two-chart car priors of the
// supplementary project the whole car onto (x, z), which squeezes its sides (side windows, wheel
// arches, doors) into slivers at the rim of the top chart. Here each side gets a chart of its
// own, seen from that side, and the rest is unrolled as one band over the car's profile.
//
// Charts, in mask column order (cars facing +x, up +y, sides +-z, in the unit cube):
//   0 band    front, bonnet, windscreen, roof, rear window, boot, tail: s = arc length along the
//             profile (the side view's box), v = -z
//   1 left    the +z side, |n_z| > 0.5 and p_z above the box centre: (x, y)
//   2 right   the -z side, likewise: (-x, y)
//   3 bottom  the underside, n_y < -0.5 below the box centre: (x, z)
// Every chart is seen from outside the car: its UV triangles keep the surface's orientation
// (counter-clockwise about the outward normal stays counter-clockwise), so no image is mirrored.
// A side or bottom chart is chosen by where the point is, not only by its normal, so the inner
// skin of a side window lands on its own side's chart, under the outer skin.
// Every coordinate is first scaled per axis to the shape's bounding box of points, then to a
// typical car's half extents (kCarHalfExtents in prior_cars.cpp): long and short, tall and flat
// cars all start from one layout, which is what makes the starting maps aligned.
#include <string>

#include "auvnet/geometry/prior.h"

namespace auvnet::geometry {

//   cloud    #P points with unit normals, car facing +x, up +y, in the unit cube
//   returns  masks #P by 4 one-hot (columns above), uv #P by 2
// Throws GeometryError naming `shape` on bad input (see check_prior_input).
PriorTargets car_band_prior(const PointCloud& cloud, const std::string& shape);

}  // namespace auvnet::geometry
