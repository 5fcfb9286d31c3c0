#include "synthetic_shapes.h"

#include <torch/torch.h>

namespace auvnet::test {

learn::TrainingShape ellipsoid(const std::string& name, int points, std::array<float, 3> radii, int resolution,
                               std::uint64_t seed) {
  torch::manual_seed(seed);
  const torch::Tensor r = torch::tensor({radii[0], radii[1], radii[2]});
  const torch::Tensor dir = torch::nn::functional::normalize(torch::randn({points, 3}),
                                                             torch::nn::functional::NormalizeFuncOptions().dim(1));
  learn::TrainingShape shape;
  shape.name = name;
  shape.points = dir * r;
  // The gradient of x^2/a^2 + y^2/b^2 + z^2/c^2 is the outward normal.
  shape.normals = torch::nn::functional::normalize(shape.points / (r * r), torch::nn::functional::NormalizeFuncOptions().dim(1));
  shape.colors = torch::stack({0.5 + shape.points.select(1, 0), 0.5 + 0.5 * shape.normals.select(1, 1),
                               torch::full({points}, 0.25)}, 1).clamp(0, 1);

  const torch::Tensor cell = ((shape.points + 0.5) * resolution).floor().clamp(0, resolution - 1).to(torch::kInt64);
  const torch::Tensor flat = (cell.select(1, 0) * resolution + cell.select(1, 1)) * resolution + cell.select(1, 2);
  const int64_t cells = static_cast<int64_t>(resolution) * resolution * resolution;
  const torch::Tensor count = torch::zeros({cells}).index_add_(0, flat, torch::ones({points}));
  const torch::Tensor rgba = torch::cat({shape.colors, torch::ones({points, 1})}, 1);
  const torch::Tensor sums = torch::zeros({cells, 4}).index_add_(0, flat, rgba);
  const torch::Tensor mean = sums / count.clamp_min(1).unsqueeze(1);
  shape.voxels = torch::cat({(count > 0).to(torch::kFloat).unsqueeze(1), mean}, 1)
                     .reshape({resolution, resolution, resolution, 5}).permute({3, 0, 1, 2}).contiguous();

  const torch::Tensor distance = torch::cdist(shape.points, shape.points);
  const torch::Tensor within = (distance < 0.1) & ~torch::eye(points, torch::kBool);
  shape.neighbour_counts = within.sum(1).to(torch::kFloat);
  shape.neighbours = torch::full({points, 8}, -1, torch::kInt64);
  for (int64_t i = 0; i < points; ++i) {
    const torch::Tensor found = within[i].nonzero().flatten().slice(0, 0, 8);
    shape.neighbours[i].slice(0, 0, found.size(0)) = found;
  }
  const torch::Tensor front = (shape.normals.select(1, 1) > -0.5).to(torch::kFloat);
  shape.prior_masks = torch::stack({front, 1 - front}, 1);
  shape.prior_uv = torch::stack({shape.points.select(1, 0), shape.points.select(1, 2)}, 1);
  return shape;
}

learn::ModelOptions tiny_model(int resolution) {
  learn::ModelOptions options;
  options.voxel_resolution = resolution;
  options.encoder_channels = {4, 8};
  options.encoder_features = 16;
  options.shape_code = 8;
  options.uv_mapper_width = 32;
  options.uv_mapper_layers = 2;
  options.masker_width = 16;
  options.masker_layers = 2;
  options.generators = {{32, 8}, {16, 4}};
  return options;
}

}  // namespace auvnet::test
