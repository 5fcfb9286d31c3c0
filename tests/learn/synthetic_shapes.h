#pragma once
// Small synthetic training shapes with known geometry, for the learner's tests: no dataset files,
// no geometry layer (so these tests also build with AUVNET_LEARN_ONLY).
#include <array>
#include <cstdint>
#include <string>

#include "auvnet/learn/model_options.h"
#include "auvnet/learn/training_shape.h"

namespace auvnet::test {

// `points` points on an ellipsoid with semi-axes `radii` (inside the unit cube), unit normals,
// colours that vary smoothly with position, a 5-channel voxel grid of `resolution`, brute-force
// neighbour lists within 0.1 (up to 8 per point) and two-chart prior targets (front chart if
// n_y > -0.5, uv = (x, z)).
learn::TrainingShape ellipsoid(const std::string& name, int points, std::array<float, 3> radii, int resolution,
                               std::uint64_t seed);

// A model small enough for tests to train in seconds.
learn::ModelOptions tiny_model(int resolution);

}  // namespace auvnet::test
