#include "auvnet/svr/svr_model.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/archive_file.h"
#include "auvnet/learn/zip_checksums.h"
#include "auvnet/svr/error.h"
#include "lower_errors.h"

namespace fs = std::filesystem;
namespace F = torch::nn::functional;

namespace auvnet::svr {

struct SvrModel::Networks {
  explicit Networks(const SvrLayout& l) : layout(l), encoder(l), decoder(l), implicit(l) {}
  // Training mode (batch norm on the batch's statistics) or not, for all three.
  void train(bool on) {
    encoder->train(on);
    decoder->train(on);
    implicit->train(on);
  }
  void to(const torch::Device& device) {
    encoder->to(device);
    decoder->to(device);
    implicit->to(device);
  }
  SvrLayout layout;
  std::vector<std::string> shapes;
  ImageEncoder encoder;
  TextureDecoder decoder;
  ImplicitDecoder implicit;
};

namespace {

constexpr int kFormat = 1;
constexpr int64_t kPointBlock = 65536;  // occupancy queries per forward pass: bounds the memory

void check_train_options(const SvrTrainOptions& o) {
  if (o.epochs < 1 || o.batch < 1 || o.points < 2 || o.implicit_steps < 1) {
    throw SvrError("SVR training: epochs, batch, points and implicit steps must be positive (points at least 2)");
  }
  if (!(o.learning_rate > 0) || !(o.implicit_learning_rate > 0)) throw SvrError("SVR training: the learning rates must be positive");
}

// `count` occupancy samples for each of `shapes`: half anywhere in the grid, half in or beside the
// voxels the surface passes through (where the decision is), each at a random place in its voxel,
// labelled with its voxel's solid occupancy.
std::pair<torch::Tensor, torch::Tensor> occupancy_samples(const SvrTrainingSet& set, const torch::Tensor& shapes,
                                                          const std::vector<torch::Tensor>& surface_voxels, int count,
                                                          at::Generator& generator) {
  const int64_t r = set.solids.size(1);
  std::vector<torch::Tensor> points, labels;
  for (int64_t s : std::vector<int64_t>(shapes.data_ptr<int64_t>(), shapes.data_ptr<int64_t>() + shapes.numel())) {
    const int64_t uniform = count / 2, near = count - uniform;
    const torch::Tensor anywhere = torch::randint(r, {uniform, 3}, generator, torch::kLong);
    const torch::Tensor& on = surface_voxels[s];
    const torch::Tensor pick = torch::randint(on.size(0), {near}, generator, torch::kLong);
    const torch::Tensor beside =
        (on.index_select(0, pick) + torch::randint(-1, 2, {near, 3}, generator, torch::kLong)).clamp(0, r - 1);
    const torch::Tensor voxel = torch::cat({anywhere, beside});
    const torch::Tensor flat = (voxel.select(1, 0) * r + voxel.select(1, 1)) * r + voxel.select(1, 2);
    labels.push_back(set.solids[s].reshape({-1}).index_select(0, flat).to(torch::kFloat32));
    points.push_back((voxel.to(torch::kFloat32) + torch::rand({count, 3}, generator)) / static_cast<double>(r) - 0.5);
  }
  return {torch::stack(points), torch::stack(labels)};
}

c10::IValue int_list(const std::vector<int>& values) { return c10::IValue(std::vector<int64_t>(values.begin(), values.end())); }
std::vector<int> ints(const c10::IValue& value) {
  const std::vector<int64_t> v = value.toIntVector();
  return {v.begin(), v.end()};
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : "\n") + name;
  return text;
}

}  // namespace

SvrModel::SvrModel(std::unique_ptr<Networks> networks) : networks_(std::move(networks)) {}
SvrModel::SvrModel(SvrModel&&) noexcept = default;
SvrModel& SvrModel::operator=(SvrModel&&) noexcept = default;
SvrModel::~SvrModel() = default;

const SvrLayout& SvrModel::layout() const { return networks_->layout; }
const std::vector<std::string>& SvrModel::shapes() const { return networks_->shapes; }

SvrModel SvrModel::train(const SvrTrainingSet& set, SvrLayout layout, const SvrTrainOptions& options,
                         const std::function<void(const SvrEpochReport&)>& on_epoch) {
  check_train_options(options);
  const int64_t n = static_cast<int64_t>(set.names.size()), views = set.views;
  if (n < 1 || !set.images.defined() || set.images.dim() != 5 || set.images.size(1) != views) {
    throw SvrError("SVR training: an empty or malformed training set");
  }
  if (set.images.size(3) != layout.image_size || set.textures.size(3) != layout.chart_size) {
    throw SvrError("SVR training: the set's views are " + std::to_string(set.images.size(3)) + " px and its charts " +
                   std::to_string(set.textures.size(3)) + " px; the layout wants " + std::to_string(layout.image_size) +
                   " and " + std::to_string(layout.chart_size));
  }
  layout.charts = set.charts;
  layout.shape_code = static_cast<int>(set.codes.size(1));
  torch::manual_seed(options.seed);  // the networks' initial weights
  auto networks = std::make_unique<Networks>(layout);
  networks->shapes = set.names;
  Networks& net = *networks;
  const torch::Device device = options.device;
  net.to(device);
  std::vector<torch::Tensor> image_parameters = net.encoder->parameters();
  for (const torch::Tensor& p : net.decoder->parameters()) image_parameters.push_back(p);
  torch::optim::Adam image_optimiser(image_parameters, torch::optim::AdamOptions(options.learning_rate));
  torch::optim::Adam implicit_optimiser(net.implicit->parameters(), torch::optim::AdamOptions(options.implicit_learning_rate));
  at::Generator generator = at::detail::createCPUGenerator(options.seed);

  const torch::Tensor all_images = set.images.reshape({n * views, 3, layout.image_size, layout.image_size});
  std::vector<torch::Tensor> surface_voxels;
  for (int64_t s = 0; s < n; ++s) {
    torch::Tensor on = set.surface[s].nonzero();
    if (on.size(0) == 0) throw SvrError("SVR training: shape " + set.names[s] + " has an empty voxel grid");
    surface_voxels.push_back(on);
  }
  const int64_t pairs = n * views, steps = (pairs + options.batch - 1) / options.batch;
  const int64_t shapes_per_step = std::min<int64_t>(options.batch, n);
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    Stopwatch clock;
    net.train(true);
    double code_sum = 0, texture_sum = 0, occupancy_sum = 0;
    const torch::Tensor order = torch::randperm(pairs, generator, torch::kLong);
    for (int64_t step = 0; step < steps; ++step) {
      const torch::Tensor pick = order.slice(0, step * options.batch, std::min(pairs, (step + 1) * options.batch));
      const torch::Tensor shape = pick.div(views, "floor");
      const torch::Tensor images = all_images.index_select(0, pick).to(device, torch::kFloat32) / 255.0;
      auto [code, texture_code] = net.encoder->forward(images);
      const torch::Tensor code_loss = F::mse_loss(code, set.codes.index_select(0, shape).to(device));
      const torch::Tensor texture_loss =
          F::mse_loss(net.decoder->forward(texture_code), set.textures.index_select(0, shape).to(device));
      image_optimiser.zero_grad();
      (code_loss + texture_loss).backward();
      image_optimiser.step();
      code_sum += code_loss.item<double>();
      texture_sum += texture_loss.item<double>();

      for (int k = 0; k < options.implicit_steps; ++k) {
        const torch::Tensor shapes = torch::randperm(n, generator, torch::kLong).slice(0, 0, shapes_per_step);
        auto [points, labels] = occupancy_samples(set, shapes, surface_voxels, options.points, generator);
        const torch::Tensor occupancy =
            net.implicit->forward(set.codes.index_select(0, shapes).to(device), points.to(device));
        const torch::Tensor occupancy_loss = F::mse_loss(occupancy, labels.to(device));
        implicit_optimiser.zero_grad();
        occupancy_loss.backward();
        implicit_optimiser.step();
        occupancy_sum += occupancy_loss.item<double>() / options.implicit_steps;
      }
    }
    SvrEpochReport report{epoch, options.epochs, code_sum / steps, texture_sum / steps, occupancy_sum / steps,
                          clock.elapsed()};
    if (!std::isfinite(report.code_loss + report.texture_loss + report.occupancy_loss)) {
      throw SvrError("SVR training: the losses stopped being finite at epoch " + std::to_string(epoch) +
                     " (try a lower learning rate)");
    }
    if (on_epoch) on_epoch(report);
  }
  net.to(torch::kCPU);
  net.train(false);
  return SvrModel(std::move(networks));
}

void SvrModel::save(const fs::path& file) const {
  const Networks& net = *networks_;
  const SvrLayout& l = net.layout;
  torch::serialize::OutputArchive archive, encoder, decoder, implicit;
  net.encoder->save(encoder);
  net.decoder->save(decoder);
  net.implicit->save(implicit);
  archive.write("kind", c10::IValue(std::string("svr")));
  archive.write("format", c10::IValue(static_cast<int64_t>(kFormat)));
  archive.write("image_size", c10::IValue(static_cast<int64_t>(l.image_size)));
  archive.write("encoder_widths", int_list(l.encoder_widths));
  archive.write("shape_code", c10::IValue(static_cast<int64_t>(l.shape_code)));
  archive.write("texture_code", c10::IValue(static_cast<int64_t>(l.texture_code)));
  archive.write("charts", c10::IValue(static_cast<int64_t>(l.charts)));
  archive.write("chart_size", c10::IValue(static_cast<int64_t>(l.chart_size)));
  archive.write("decoder_channels", c10::IValue(static_cast<int64_t>(l.decoder_channels)));
  archive.write("implicit_widths", int_list(l.implicit_widths));
  archive.write("shapes", c10::IValue(joined(net.shapes)));
  archive.write("encoder", encoder);
  archive.write("decoder", decoder);
  archive.write("implicit", implicit);
  rethrown_as_svr_error([&] { learn::write_archive(archive, file, "SVR model"); });
}

SvrModel SvrModel::load(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw SvrError(file.string() + ": no such SVR model file");
  rethrown_as_svr_error([&] { learn::verify_zip_checksums(file); });
  try {
    torch::serialize::InputArchive archive, encoder, decoder, implicit;
    archive.load_from(file.string(), torch::kCPU);
    c10::IValue kind;
    if (!archive.try_read("kind", kind) || !kind.isString() || kind.toStringRef() != "svr") {
      throw SvrError(file.string() + ": not an SVR model (auv-svr train writes them)");
    }
    const auto read = [&](const char* key) {
      c10::IValue value;
      archive.read(key, value);
      return value;
    };
    if (read("format").toInt() != kFormat) throw SvrError(file.string() + ": an SVR model of another format version");
    SvrLayout l;
    l.image_size = static_cast<int>(read("image_size").toInt());
    l.encoder_widths = ints(read("encoder_widths"));
    l.shape_code = static_cast<int>(read("shape_code").toInt());
    l.texture_code = static_cast<int>(read("texture_code").toInt());
    l.charts = static_cast<int>(read("charts").toInt());
    l.chart_size = static_cast<int>(read("chart_size").toInt());
    l.decoder_channels = static_cast<int>(read("decoder_channels").toInt());
    l.implicit_widths = ints(read("implicit_widths"));
    auto networks = std::make_unique<Networks>(l);
    std::string names = read("shapes").toStringRef();
    for (size_t begin = 0; begin < names.size();) {
      const size_t end = std::min(names.find('\n', begin), names.size());
      networks->shapes.push_back(names.substr(begin, end - begin));
      begin = end + 1;
    }
    archive.read("encoder", encoder);
    archive.read("decoder", decoder);
    archive.read("implicit", implicit);
    networks->encoder->load(encoder);
    networks->decoder->load(decoder);
    networks->implicit->load(implicit);
    networks->train(false);
    return SvrModel(std::move(networks));
  } catch (const c10::Error& e) {
    throw SvrError(file.string() + ": not a readable SVR model (" + e.what_without_backtrace() + ")");
  }
}

SvrPrediction SvrModel::predict(const torch::Tensor& image) const {
  const SvrLayout& l = networks_->layout;
  if (image.dim() != 3 || image.size(0) != 3 || image.size(1) != l.image_size || image.size(2) != l.image_size) {
    throw SvrError("an SVR input must be [3, " + std::to_string(l.image_size) + ", " + std::to_string(l.image_size) +
                   "] (input_image.h makes one)");
  }
  torch::NoGradGuard no_grad;
  auto [code, texture_code] = networks_->encoder->forward(image.unsqueeze(0).to(torch::kFloat32));
  const torch::Tensor charts = networks_->decoder->forward(texture_code)[0];
  SvrPrediction prediction;
  const torch::Tensor z = code[0].contiguous();
  prediction.code = Eigen::Map<const Eigen::VectorXf>(z.data_ptr<float>(), z.numel());
  for (int k = 0; k < l.charts; ++k) {
    const torch::Tensor rgba =
        (charts.slice(0, 4 * k, 4 * k + 4) * 255.0).round().clamp(0, 255).to(torch::kUInt8).permute({1, 2, 0}).contiguous();
    prediction.charts.push_back(cv::Mat(l.chart_size, l.chart_size, CV_8UC4, rgba.data_ptr()).clone());
  }
  return prediction;
}

std::vector<float> SvrModel::occupancy(const Eigen::VectorXf& code, int resolution) const {
  const SvrLayout& l = networks_->layout;
  if (code.size() != l.shape_code) {
    throw SvrError("a shape code of " + std::to_string(code.size()) + " values; the model takes " + std::to_string(l.shape_code));
  }
  if (resolution < 2) throw SvrError("the occupancy grid needs a resolution of at least 2");
  torch::NoGradGuard no_grad;
  const torch::Tensor z = torch::from_blob(const_cast<float*>(code.data()), {1, code.size()}).clone();
  const torch::Tensor axis = (torch::arange(resolution, torch::kFloat32) + 0.5) / static_cast<double>(resolution) - 0.5;
  const std::vector<torch::Tensor> mesh = torch::meshgrid({axis, axis, axis}, "ij");
  const torch::Tensor points = torch::stack({mesh[0], mesh[1], mesh[2]}, 3).reshape({-1, 3});
  std::vector<float> values(static_cast<size_t>(points.size(0)));
  for (int64_t begin = 0; begin < points.size(0); begin += kPointBlock) {
    const torch::Tensor block = points.slice(0, begin, std::min(points.size(0), begin + kPointBlock)).unsqueeze(0);
    const torch::Tensor occupancy = networks_->implicit->forward(z, block)[0].contiguous();
    std::copy_n(occupancy.data_ptr<float>(), occupancy.numel(), values.begin() + begin);
  }
  return values;
}

}  // namespace auvnet::svr
