#pragma once
// A preset small enough that a whole run on two boxes takes a second or two (two stages of one
// epoch), for the run-folder tests.
namespace auvnet::test {

inline constexpr const char* kTinyPreset = R"(
[dataset]
up = "+y"
front = "+x"
prior = "shapenet-cars"
[model]
voxel_resolution = 16
encoder_channels = [4, 8]
encoder_features = 16
shape_code = 8
uv_mapper_width = 32
masker_width = 16
generators = [{ width = 32, bases = 8 }, { width = 16, bases = 4 }]
[training]
learning_rate = 1e-3
points_per_step = 512
smoothness_anchors = 64
checkpoint_every = 1
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 10, smooth = 10, prior = 1 }
[[stages]]
epochs = 1
weights = { color = 1, normal = 0.1, xyz = 1, smooth = 10, prior = 0 }
)";

}  // namespace auvnet::test
