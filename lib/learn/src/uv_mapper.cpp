#include "auvnet/learn/uv_mapper.h"

namespace auvnet::learn {

UvMapperImpl::UvMapperImpl(const ModelOptions& options) {
  mlp = register_module("mlp", ConditionedMlp(3, options.shape_code, options.uv_mapper_width, options.uv_mapper_layers, 2));
}

torch::Tensor UvMapperImpl::forward(const torch::Tensor& points, const torch::Tensor& z) { return mlp->forward(points, z); }

}  // namespace auvnet::learn
