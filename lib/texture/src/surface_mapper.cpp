#include "auvnet/texture/surface_mapper.h"

#include <torch/torch.h>

#include "auvnet/learn/error.h"
#include "auvnet/learn/io/trained_model.h"
#include "auvnet/texture/error.h"

namespace auvnet::texture {

struct SurfaceMapper::Model {
  learn::TrainedModel trained;
};

SurfaceMapper::SurfaceMapper(const std::filesystem::path& run, int threads) : model_(std::make_unique<Model>()) {
  if (threads > 0) torch::set_num_threads(threads);
  try {
    model_->trained = learn::load_trained_model(run);
  } catch (const learn::LearnError& e) {
    throw TextureError(e.what());
  }
}

SurfaceMapper::~SurfaceMapper() = default;
SurfaceMapper::SurfaceMapper(SurfaceMapper&&) noexcept = default;

int SurfaceMapper::charts() const { return model_->trained.preset.model.charts(); }

const std::filesystem::path& SurfaceMapper::dataset() const { return model_->trained.dataset; }

int SurfaceMapper::code_size() const { return model_->trained.preset.model.shape_code; }

Eigen::VectorXf SurfaceMapper::code(const geometry::VoxelGrid& voxels) const {
  learn::AuvNet& net = model_->trained.model;
  const int64_t res = voxels.resolution;
  if (res != net->options.voxel_resolution) {
    throw TextureError("the shape's voxel grid is " + std::to_string(res) + "^3, the run's model expects " +
                       std::to_string(net->options.voxel_resolution) + "^3");
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor grid = torch::from_blob(const_cast<float*>(voxels.values.data()), {res, res, res, 5})
                                 .permute({3, 0, 1, 2}).contiguous();
  const torch::Tensor z = net->encode(grid).z.to(torch::kFloat32).contiguous().view({-1});
  return Eigen::Map<const Eigen::VectorXf>(z.data_ptr<float>(), z.numel());
}

SurfaceMaps SurfaceMapper::map(const Eigen::VectorXf& code, const Eigen::MatrixXd& points,
                               const Eigen::MatrixXd& normals, Wanted wanted) const {
  learn::AuvNet& net = model_->trained.model;
  if (code.size() != code_size()) {
    throw TextureError("a shape code of " + std::to_string(code.size()) + " values; the run's model takes " +
                       std::to_string(code_size()));
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor z = torch::from_blob(const_cast<float*>(code.data()), {code.size()}).clone();
  const Eigen::Index count = points.rows();
  const bool uv_wanted = wanted != Wanted::masks, masks_wanted = wanted != Wanted::uv;
  SurfaceMaps maps{Eigen::MatrixXd(uv_wanted ? count : 0, 2), Eigen::MatrixXf(masks_wanted ? count : 0, charts())};
  // Row-major float copies, in blocks so that memory stays bounded for large meshes.
  constexpr Eigen::Index kBlock = 65536;
  for (Eigen::Index begin = 0; begin < count; begin += kBlock) {
    const Eigen::Index n = std::min(kBlock, count - begin);
    using Rows = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
    Rows p = points.middleRows(begin, n).cast<float>(), q = normals.middleRows(begin, n).cast<float>();
    const torch::Tensor tp = torch::from_blob(p.data(), {n, 3}), tn = torch::from_blob(q.data(), {n, 3});
    if (uv_wanted) {
      const torch::Tensor uv = net->uv_mapper->forward(tp, z).to(torch::kFloat64).contiguous();
      maps.uv.middleRows(begin, n) =
          Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>>(uv.data_ptr<double>(), n, 2);
    }
    if (masks_wanted) {
      const torch::Tensor masks = net->masker->forward(tp, tn, z).to(torch::kFloat32).contiguous();
      maps.masks.middleRows(begin, n) =
          Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(masks.data_ptr<float>(),
                                                                                                  n, charts());
    }
  }
  return maps;
}

Eigen::VectorXi chart_of(const Eigen::MatrixXf& masks) {
  Eigen::VectorXi chart(masks.rows());
  for (Eigen::Index i = 0; i < masks.rows(); ++i) masks.row(i).maxCoeff(&chart[i]);
  return chart;
}

}  // namespace auvnet::texture
