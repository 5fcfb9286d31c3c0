#pragma once
// The wheel arches of a car, found in its side view: where the wheels sit along the car and how
// high their centres are. The cars-wheels prior (prior_cars.h) moves them to a typical car's
// places, so that cars whose overhangs differ still put their wheel zones on the same texels.
//
// Seen from the side, a wheel arch is a semicircular bite out of the lower edge of the car's outer
// skin: deeper surfaces (wheel wells, the far side) show through it, the outer skin does not. So
// for each slice along the car the lowest point of the outer skin is found; the sill between the
// wheels is low, an arch lifts it. The longest raised run in each half of the car is its arch:
// its middle is the wheel's place along the car, and the circle through the run's ends and its top
// gives the height of the wheel's centre.
#include <optional>

#include "auvnet/geometry/point_cloud.h"

namespace auvnet::geometry {

// Positions in the shape's box of points scaled to [-1, 1] per axis (x along the car, y up).
struct WheelArches {
  float rear_x = 0.0f, front_x = 0.0f;  // the rear and the front wheel's place along the car
  float centre_y = 0.0f;                // the wheel centres' mean height
};

//   cloud    #P points, car facing +x, up +y, sides +-z
//   returns  both arches, or nothing when either half shows no arch of a wheel's size or the two
//            differ in width by more than 1.43 times (open-wheel racers, karts, cars with their
//            wheels modelled: their profile does not show arches)
std::optional<WheelArches> find_wheel_arches(const PointCloud& cloud);

}  // namespace auvnet::geometry
