#include "auvnet/synth/morphable_model.h"

#include <cmath>

#include "auvnet/common/random.h"
#include "auvnet/synth/error.h"
#include "auvnet/texture/atlas_grid.h"
#include "model_file.h"

namespace auvnet::synth {

namespace fs = std::filesystem;

namespace {

// Throws SynthError when [3, H, W] textures cannot hold `charts` charts of `chart_size` px in the
// atlas grid: their samples could not be split back into chart images.
void morphable_check_layout(at::IntArrayRef shape, int charts, int chart_size, const std::string& where) {
  if (charts < 1 || chart_size < 1) {
    throw SynthError(where + ": " + std::to_string(charts) + " charts of " + std::to_string(chart_size) + " px");
  }
  const texture::AtlasGrid grid = texture::atlas_grid(charts);
  if (shape.size() != 3 || shape[0] != 3 || shape[1] != grid.rows * chart_size || shape[2] != grid.columns * chart_size) {
    throw SynthError(where + ": textures of shape " + c10::str(shape) + " do not hold " + std::to_string(charts) +
                     " charts of " + std::to_string(chart_size) + " px");
  }
}

}  // namespace

MorphableModel MorphableModel::fit(const TextureSet& set, int components) {
  const torch::Tensor& images = set.images;
  if (!images.defined() || images.dim() != 4 || images.size(1) != 3) {
    throw SynthError("morphable model: the textures are not [N, 3, H, W]");
  }
  const int64_t n = images.size(0);
  if (n < 2) throw SynthError("morphable model: " + std::to_string(n) + " texture(s), at least 2 are needed");
  if (components < 0 || components > n - 1) {
    throw SynthError("morphable model: " + std::to_string(components) + " components asked of " + std::to_string(n) +
                     " textures (at most N - 1 = " + std::to_string(n - 1) + ", or 0 for all)");
  }
  morphable_check_layout(images.sizes().slice(1), set.charts, set.chart_size, "morphable model");
  const int64_t k = components == 0 ? n - 1 : components;

  // In double: the smallest components of a few hundred textures carry ~1e-6 of the variance,
  // which float32 products over D ~ 1e5 pixels would blur into noise.
  const torch::Tensor data = images.reshape({n, -1}).to(torch::kCPU, torch::kFloat64);
  const torch::Tensor mean = data.mean(0);
  // Thin SVD of the centred data, its singular vectors in D the covariance's eigenvectors. Taken
  // of the D x N transpose: that view is already the column-major matrix LAPACK wants (no copy),
  // and OpenBLAS's tall path (QR first) ran 2-3 times faster than its wide one on 47 x 98304.
  const auto [u, s, vh] = torch::linalg_svd((data - mean).t(), /*full_matrices=*/false);
  // A singular vector's sign is LAPACK's choice; fixing it (largest entry positive) makes the
  // model, and so each seed's samples, the same with any BLAS/LAPACK build.
  torch::Tensor basis = u.slice(1, 0, k).t();
  basis = basis * basis.gather(1, basis.abs().argmax(1, /*keepdim=*/true)).sign();
  const torch::Tensor variances = s.square() / static_cast<double>(n - 1);

  MorphableModel model;
  model.mean_ = mean.reshape(images.sizes().slice(1)).to(torch::kFloat32);
  model.components_ = basis.to(torch::kFloat32).contiguous();
  model.stddevs_ = variances.slice(0, 0, k).sqrt().to(torch::kFloat32);
  model.total_variance_ = variances.sum().item<double>();
  model.charts_ = set.charts;
  model.chart_size_ = set.chart_size;
  return model;
}

void MorphableModel::check_images(const torch::Tensor& images, const char* what) const {
  if (!images.defined() || images.dim() != 4 || images.sizes().slice(1) != mean_.sizes()) {
    throw SynthError(std::string("morphable model: ") + what + " of shape " +
                     (images.defined() ? c10::str(images.sizes()) : std::string("(none)")) + ", not [B, " +
                     c10::str(mean_.sizes()).substr(1));
  }
}

torch::Tensor MorphableModel::encode(const torch::Tensor& images) const {
  check_images(images, "textures");
  const torch::Tensor flat = images.reshape({images.size(0), -1}).to(torch::kCPU, torch::kFloat32);
  return torch::matmul(flat - mean_.reshape({1, -1}), components_.t());
}

torch::Tensor MorphableModel::decode(const torch::Tensor& coefficients) const {
  if (!coefficients.defined() || coefficients.dim() != 2 || coefficients.size(1) != components()) {
    throw SynthError("morphable model: coefficients of shape " +
                     (coefficients.defined() ? c10::str(coefficients.sizes()) : std::string("(none)")) + ", not [B, " +
                     std::to_string(components()) + "]");
  }
  const torch::Tensor flat =
      torch::addmm(mean_.reshape({1, -1}), coefficients.to(torch::kCPU, torch::kFloat32), components_);
  std::vector<int64_t> shape{coefficients.size(0)};
  shape.insert(shape.end(), mean_.sizes().begin(), mean_.sizes().end());
  return flat.reshape(shape).clamp(0, 1);
}

torch::Tensor MorphableModel::sample_coefficients(int count, std::uint64_t seed) const {
  if (count < 1) throw SynthError("morphable model: " + std::to_string(count) + " samples asked for");
  // The project's own generator and Box-Muller rather than torch::randn: the same numbers with
  // every LibTorch version, and sample i's coefficients do not depend on `count`.
  Random random(seed);
  torch::Tensor normals = torch::empty({count, components()}, torch::kFloat32);
  float* z = normals.data_ptr<float>();
  const int64_t size = normals.numel();
  for (int64_t i = 0; i < size; i += 2) {
    const double radius = std::sqrt(-2.0 * std::log(1.0 - random.uniform()));  // 1 - u is in (0, 1]
    const double angle = 2.0 * M_PI * random.uniform();
    z[i] = static_cast<float>(radius * std::cos(angle));
    if (i + 1 < size) z[i + 1] = static_cast<float>(radius * std::sin(angle));
  }
  return normals * stddevs_;
}

torch::Tensor MorphableModel::sample(int count, std::uint64_t seed) const {
  return decode(sample_coefficients(count, seed));
}

torch::Tensor MorphableModel::interpolate(const torch::Tensor& from, const torch::Tensor& to, int steps) const {
  if (steps < 2) throw SynthError("morphable model: an interpolation needs at least 2 steps, not " + std::to_string(steps));
  const torch::Tensor ends = encode(torch::stack({from, to}));
  const torch::Tensor t = torch::linspace(0, 1, steps, torch::kFloat32).unsqueeze(1);
  return decode(ends[0] * (1 - t) + ends[1] * t);
}

torch::Tensor MorphableModel::explained_variance() const {
  if (total_variance_ <= 0) return torch::zeros_like(stddevs_);  // identical training textures
  return stddevs_.square() / total_variance_;
}

void MorphableModel::save(const fs::path& file) const {
  torch::serialize::OutputArchive archive;
  archive.write("kind", c10::IValue(kind()));
  archive.write("mean", mean_);
  archive.write("components", components_);
  archive.write("stddevs", stddevs_);
  archive.write("image_shape", torch::tensor(mean_.sizes().vec(), torch::kInt64));
  archive.write("charts", c10::IValue(static_cast<int64_t>(charts_)));
  archive.write("chart_size", c10::IValue(static_cast<int64_t>(chart_size_)));
  archive.write("total_variance", c10::IValue(total_variance_));
  write_model_archive(archive, file, "linear model");
}

std::unique_ptr<MorphableModel> MorphableModel::load(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw SynthError(file.string() + ": no such model file");
  std::unique_ptr<MorphableModel> model(new MorphableModel);
  torch::serialize::InputArchive archive;
  c10::IValue kind, charts, chart_size, total_variance;
  torch::Tensor image_shape;
  try {
    archive.load_from(file.string(), torch::kCPU);
    archive.read("kind", kind);
  } catch (const c10::Error& e) {
    throw SynthError(file.string() + ": not a readable model file (" + e.what_without_backtrace() + ")");
  }
  if (!kind.isString() || kind.toStringRef() != "linear") {
    throw SynthError(file.string() + ": a " + (kind.isString() ? "\"" + kind.toStringRef() + "\"" : "unmarked") +
                     " model, not a linear morphable one");
  }
  try {
    archive.read("mean", model->mean_);
    archive.read("components", model->components_);
    archive.read("stddevs", model->stddevs_);
    archive.read("image_shape", image_shape);
    archive.read("charts", charts);
    archive.read("chart_size", chart_size);
    archive.read("total_variance", total_variance);
    model->charts_ = static_cast<int>(charts.toInt());
    model->chart_size_ = static_cast<int>(chart_size.toInt());
    model->total_variance_ = total_variance.toDouble();
  } catch (const c10::Error& e) {
    throw SynthError(file.string() + ": a damaged linear model (" + e.what_without_backtrace() + ")");
  }
  // LibTorch checks none of this: a file whose parts disagree would fail later, far from its name.
  const torch::Tensor& mean = model->mean_;
  const torch::Tensor& components = model->components_;
  const torch::Tensor& stddevs = model->stddevs_;
  const bool consistent =
      mean.dim() == 3 && mean.scalar_type() == torch::kFloat32 && image_shape.dim() == 1 &&
      image_shape.scalar_type() == torch::kInt64 && image_shape.numel() == 3 &&
      std::vector<int64_t>(image_shape.data_ptr<int64_t>(), image_shape.data_ptr<int64_t>() + 3) == mean.sizes().vec() &&
      components.dim() == 2 && components.scalar_type() == torch::kFloat32 && components.size(0) >= 1 &&
      components.size(1) == mean.numel() && stddevs.dim() == 1 && stddevs.scalar_type() == torch::kFloat32 &&
      stddevs.size(0) == components.size(0) && model->total_variance_ >= 0;
  if (!consistent) throw SynthError(file.string() + ": a damaged linear model (its tensors' shapes disagree)");
  if (!torch::isfinite(mean).all().item<bool>() || !torch::isfinite(components).all().item<bool>() ||
      !torch::isfinite(stddevs).all().item<bool>() || !std::isfinite(model->total_variance_)) {
    throw SynthError(file.string() + ": a damaged linear model (values that are not finite)");
  }
  morphable_check_layout(mean.sizes(), model->charts_, model->chart_size_, file.string());
  model->components_ = components.contiguous();
  return model;
}

}  // namespace auvnet::synth
