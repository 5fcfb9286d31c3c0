#include "auvnet/synth/generator_model.h"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>

#include "auvnet/common/stopwatch.h"
#include "auvnet/synth/error.h"
#include "diff_augment.h"
#include "generator_network.h"
#include "model_file.h"

namespace fs = std::filesystem;
namespace F = torch::nn::functional;

namespace auvnet::synth {

// The averaged generator that samples come from, and the noise images interpolate() keeps fixed.
struct GeneratorModel::Networks {
  Networks(const NetworkLayout& layout, std::uint64_t seed, torch::Device device) : ema(layout) {
    ema->to(device);
    for (torch::Tensor& p : ema->parameters()) p.set_requires_grad(false);
    at::Generator generator = at::detail::createCPUGenerator(seed);
    fixed_noise = ema->draw_noise(1, generator, device);
  }
  GeneratorNetwork ema;
  std::vector<torch::Tensor> fixed_noise;
};

namespace {

constexpr int kGenmodelFormat = 1;
constexpr int kGenmodelSampleChunk = 16;  // images per forward pass in sample(): bounds the memory

void genmodel_check_options(const GeneratorOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw SynthError("generator options: " + what);
  };
  require(o.steps >= 1 && o.batch >= 1, "steps and batch must be positive");
  require(o.learning_rate > 0 && o.r1_gamma >= 0 && o.r1_every >= 1, "learning rate > 0, R1 gamma >= 0, R1 interval >= 1");
  require(o.ema_half_life >= 0 && o.projection_steps >= 0, "EMA half-life and projection steps must not be negative");
}

NetworkLayout genmodel_layout(const TextureSet& set, const GeneratorOptions& o) {
  const torch::Tensor& images = set.images;
  if (!images.defined() || images.dim() != 4 || images.size(0) < 1 || images.size(1) != 3) {
    throw SynthError("generator training: the texture set must hold images [N, 3, H, W], N >= 1");
  }
  if (set.chart_size <= 0 || images.size(2) % set.chart_size != 0 || images.size(3) % set.chart_size != 0) {
    throw SynthError("generator training: images of " + std::to_string(images.size(2)) + " x " +
                     std::to_string(images.size(3)) + " px are not a grid of " + std::to_string(set.chart_size) +
                     " px charts");
  }
  NetworkLayout layout;
  layout.latent = o.latent;
  layout.channels = o.channels;
  layout.mapping_layers = o.mapping_layers;
  layout.rows = static_cast<int>(images.size(2) / set.chart_size);
  layout.cols = static_cast<int>(images.size(3) / set.chart_size);
  layout.chart_size = set.chart_size;
  check_layout(layout);
  return layout;
}

torch::Tensor genmodel_to_unit(const torch::Tensor& x) { return ((x + 1.0) * 0.5).clamp(0.0, 1.0); }

void genmodel_set_requires_grad(torch::nn::Module& module, bool on) {
  for (torch::Tensor& p : module.parameters()) p.set_requires_grad(on);
}

// FNV-1a over the bytes of every weight: LibTorch's reader never checks the archive's CRCs, so a
// damaged file would otherwise load as silently wrong weights.
std::uint64_t genmodel_checksum(const GeneratorNetwork& network) {
  std::uint64_t hash = 1469598103934665603ull;
  std::vector<torch::Tensor> tensors = network->parameters();
  for (const torch::Tensor& b : network->buffers()) tensors.push_back(b);
  for (const torch::Tensor& t : tensors) {
    const torch::Tensor bytes = t.detach().to(torch::kCPU).contiguous();
    const auto* data = static_cast<const unsigned char*>(bytes.data_ptr());
    for (size_t i = 0; i < bytes.nbytes(); ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  }
  return hash;
}

// The training run: both networks, their optimisers, and one seeded source of randomness.
class GenmodelTrainer {
 public:
  // Starts `ema` as a copy of the new generator.
  GenmodelTrainer(const TextureSet& set, const GeneratorOptions& o, const NetworkLayout& layout, GeneratorNetwork& ema)
      : o_(o), rng_(at::detail::createCPUGenerator(o.seed)) {
    torch::manual_seed(o.seed);  // the networks' initial weights (drawn by their constructors)
    generator_ = GeneratorNetwork(layout);
    discriminator_ = DiscriminatorNetwork(layout);
    generator_->to(o.device);
    discriminator_->to(o.device);
    copy_generator(generator_, ema);
    reals_ = set.images.to(o.device, torch::kFloat32) * 2.0 - 1.0;
    g_adam_ = std::make_unique<torch::optim::Adam>(
        generator_->parameters(), torch::optim::AdamOptions(o.learning_rate).betas({0.0, 0.99}).eps(1e-8));
    // Lazy R1 makes each discriminator step count 1 + 1 / r1_every times: rescale its rate and
    // momentum to match (StyleGAN2's lazy regularisation).
    const double c = o.r1_every / (o.r1_every + 1.0);
    d_adam_ = std::make_unique<torch::optim::Adam>(
        discriminator_->parameters(),
        torch::optim::AdamOptions(o.learning_rate * c).betas({0.0, std::pow(0.99, c)}).eps(1e-8));
  }

  GeneratorProgress step(int step, GeneratorNetwork& ema) {
    const Stopwatch clock;
    GeneratorProgress p;
    p.step = step;
    p.steps = o_.steps;
    p.discriminator_loss = discriminator_step();
    if (step % o_.r1_every == 0) p.r1 = r1_step();
    p.generator_loss = generator_step();
    update_ema(ema, static_cast<double>(step) * o_.batch);
    if (!std::isfinite(p.discriminator_loss) || !std::isfinite(p.generator_loss) || !std::isfinite(p.r1)) {
      throw SynthError("generator training diverged at step " + std::to_string(step) +
                       " (losses not finite): lower the learning rate or raise R1 gamma");
    }
    p.seconds = clock.elapsed();
    return p;
  }

 private:
  torch::Tensor augment(const torch::Tensor& x) { return o_.augment ? diff_augment(x, rng_) : x; }

  torch::Tensor real_batch() {
    const torch::Tensor index = torch::randint(0, reals_.size(0), {o_.batch}, rng_, torch::kLong).to(o_.device);
    return reals_.index_select(0, index);
  }

  torch::Tensor fake_batch(torch::Tensor* w_out) {
    const torch::Tensor z = torch::randn({o_.batch, o_.latent}, rng_, torch::kFloat32).to(o_.device);
    const torch::Tensor w = generator_->map(z, 1.0);
    if (w_out) *w_out = w;
    return generator_->synthesize(w, generator_->draw_noise(o_.batch, rng_, o_.device));
  }

  double discriminator_step() {
    torch::Tensor fake;
    {
      const torch::NoGradGuard no_grad;
      fake = fake_batch(nullptr);
    }
    const torch::Tensor loss = F::softplus(discriminator_->forward(augment(fake))).mean() +
                               F::softplus(-discriminator_->forward(augment(real_batch()))).mean();
    d_adam_->zero_grad();
    loss.backward();
    d_adam_->step();
    return loss.item<double>();
  }

  // R1 on the augmented reals (the gradient the discriminator actually has there); taken with
  // respect to the augmented image so that no second derivative of the augmentation is needed.
  double r1_step() {
    const torch::Tensor reals = augment(real_batch()).detach().requires_grad_(true);
    const torch::Tensor logits = discriminator_->forward(reals);
    const torch::Tensor gradient = torch::autograd::grad({logits.sum()}, {reals}, {}, true, true)[0];
    const torch::Tensor penalty = gradient.square().sum({1, 2, 3}).mean();
    d_adam_->zero_grad();
    (penalty * (o_.r1_gamma * 0.5 * o_.r1_every)).backward();
    d_adam_->step();
    return penalty.item<double>();
  }

  double generator_step() {
    genmodel_set_requires_grad(*discriminator_, false);  // no weight gradients for D: half the backward
    torch::Tensor w;
    const torch::Tensor loss = F::softplus(-discriminator_->forward(augment(fake_batch(&w)))).mean();
    g_adam_->zero_grad();
    loss.backward();
    g_adam_->step();
    genmodel_set_requires_grad(*discriminator_, true);
    generator_->track_mean_w(w, 0.995);
    return loss.item<double>();
  }

  // The average's half-life grows with training (5 % of the images seen, up to ema_half_life):
  // early weights, far from any good generator, are forgotten quickly.
  void update_ema(GeneratorNetwork& ema, double images_seen) {
    const double half_life = std::min(o_.ema_half_life, 0.05 * images_seen);
    const double beta = half_life > 0 ? std::pow(0.5, o_.batch / half_life) : 0.0;
    const torch::NoGradGuard no_grad;
    const std::vector<torch::Tensor> source = generator_->parameters(), target = ema->parameters();
    for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i].lerp(target[i], beta));
    const std::vector<torch::Tensor> source_buffers = generator_->buffers(), target_buffers = ema->buffers();
    for (size_t i = 0; i < source_buffers.size(); ++i) target_buffers[i].copy_(source_buffers[i]);
  }

  GeneratorOptions o_;
  GeneratorNetwork generator_{nullptr};
  DiscriminatorNetwork discriminator_{nullptr};
  at::Generator rng_;
  torch::Tensor reals_;
  std::unique_ptr<torch::optim::Adam> g_adam_, d_adam_;
};

}  // namespace

GeneratorModel::GeneratorModel(const GeneratorOptions& options, int charts, std::unique_ptr<Networks> networks)
    : options_(options), charts_(charts), networks_(std::move(networks)) {}

GeneratorModel::~GeneratorModel() = default;

int GeneratorModel::chart_size() const { return networks_->ema->layout().chart_size; }

std::unique_ptr<GeneratorModel> GeneratorModel::train(const TextureSet& set, const GeneratorOptions& options,
                                                      const std::function<void(const GeneratorProgress&)>& on_step) {
  genmodel_check_options(options);
  const NetworkLayout layout = genmodel_layout(set, options);
  auto networks = std::make_unique<Networks>(layout, options.seed, options.device);
  GenmodelTrainer trainer(set, options, layout, networks->ema);
  for (int step = 1; step <= options.steps; ++step) {
    const GeneratorProgress progress = trainer.step(step, networks->ema);
    if (on_step) on_step(progress);
  }
  return std::unique_ptr<GeneratorModel>(new GeneratorModel(options, set.charts, std::move(networks)));
}

torch::Tensor GeneratorModel::sample(int count, std::uint64_t seed) const {
  if (count < 0) throw SynthError("generator: cannot sample " + std::to_string(count) + " textures");
  const NetworkLayout& layout = networks_->ema->layout();
  const torch::NoGradGuard no_grad;
  at::Generator rng = at::detail::createCPUGenerator(seed);
  std::vector<torch::Tensor> chunks{torch::zeros({0, 3, layout.height(), layout.width()})};
  for (int done = 0; done < count; done += kGenmodelSampleChunk) {
    const int n = std::min(kGenmodelSampleChunk, count - done);
    const torch::Tensor z = torch::randn({n, layout.latent}, rng, torch::kFloat32).to(options_.device);
    const std::vector<torch::Tensor> noise = networks_->ema->draw_noise(n, rng, options_.device);
    const torch::Tensor w = networks_->ema->map(z, options_.truncation_psi);
    chunks.push_back(genmodel_to_unit(networks_->ema->synthesize(w, noise)).to(torch::kCPU));
  }
  return torch::cat(chunks);
}

torch::Tensor GeneratorModel::project(const torch::Tensor& texture) const {
  const NetworkLayout& layout = networks_->ema->layout();
  if (!texture.defined() || texture.dim() != 3 || texture.size(0) != 3 || texture.size(1) != layout.height() ||
      texture.size(2) != layout.width()) {
    throw SynthError("generator: a texture to project must be [3, " + std::to_string(layout.height()) + ", " +
                     std::to_string(layout.width()) + "]");
  }
  const torch::Tensor target = texture.to(options_.device, torch::kFloat32).unsqueeze(0) * 2.0 - 1.0;
  torch::Tensor w = networks_->ema->mean_w().detach().clone().unsqueeze(0).requires_grad_(true);
  constexpr double kRate = 0.05;
  torch::optim::Adam adam({w}, torch::optim::AdamOptions(kRate));
  for (int i = 0; i < options_.projection_steps; ++i) {
    // Cosine ramp-down: large steps to find the region, small ones to settle in it.
    static_cast<torch::optim::AdamOptions&>(adam.param_groups()[0].options())
        .lr(kRate * 0.5 * (1.0 + std::cos(std::acos(-1.0) * i / options_.projection_steps)));
    const torch::Tensor loss = F::mse_loss(networks_->ema->synthesize(w, networks_->fixed_noise), target);
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  return w.detach();
}

torch::Tensor GeneratorModel::render(const torch::Tensor& w) const {
  const torch::NoGradGuard no_grad;
  return genmodel_to_unit(networks_->ema->synthesize(w.to(options_.device), networks_->fixed_noise)).to(torch::kCPU);
}

torch::Tensor GeneratorModel::interpolate(const torch::Tensor& from, const torch::Tensor& to, int steps) const {
  if (steps < 2) throw SynthError("generator: interpolation needs at least 2 steps, not " + std::to_string(steps));
  const torch::Tensor a = project(from), b = project(to);
  const torch::Tensor t = torch::linspace(0.0, 1.0, steps, a.options()).unsqueeze(1);
  return render(a + t * (b - a));
}

void GeneratorModel::save(const fs::path& file) const {
  const NetworkLayout& layout = networks_->ema->layout();
  const GeneratorOptions& o = options_;
  torch::serialize::OutputArchive archive, weights;
  networks_->ema->save(weights);
  const auto put = [&](const char* key, c10::IValue value) { archive.write(key, value); };
  put("kind", c10::IValue(std::string("generator")));
  put("format", c10::IValue(static_cast<int64_t>(kGenmodelFormat)));
  put("charts", c10::IValue(static_cast<int64_t>(charts_)));
  put("rows", c10::IValue(static_cast<int64_t>(layout.rows)));
  put("cols", c10::IValue(static_cast<int64_t>(layout.cols)));
  put("chart_size", c10::IValue(static_cast<int64_t>(layout.chart_size)));
  put("latent", c10::IValue(static_cast<int64_t>(o.latent)));
  put("channels", c10::IValue(static_cast<int64_t>(o.channels)));
  put("mapping_layers", c10::IValue(static_cast<int64_t>(o.mapping_layers)));
  // How it was trained: not needed to sample, kept so a model file says what made it.
  put("steps", c10::IValue(static_cast<int64_t>(o.steps)));
  put("batch", c10::IValue(static_cast<int64_t>(o.batch)));
  put("learning_rate", c10::IValue(o.learning_rate));
  put("r1_gamma", c10::IValue(o.r1_gamma));
  put("r1_every", c10::IValue(static_cast<int64_t>(o.r1_every)));
  put("augment", c10::IValue(o.augment));
  put("ema_half_life", c10::IValue(o.ema_half_life));
  put("truncation_psi", c10::IValue(o.truncation_psi));
  put("projection_steps", c10::IValue(static_cast<int64_t>(o.projection_steps)));
  put("seed", c10::IValue(static_cast<int64_t>(o.seed)));
  put("checksum", c10::IValue(static_cast<int64_t>(genmodel_checksum(networks_->ema))));
  archive.write("weights", weights);
  write_model_archive(archive, file, "generator model");
}

std::unique_ptr<GeneratorModel> GeneratorModel::load(const fs::path& file, torch::Device device) {
  if (!fs::is_regular_file(file)) throw SynthError(file.string() + ": no such model file");
  const auto damaged = [&](const std::string& why) {
    return SynthError(file.string() + ": damaged or not a generator model file (" + why + ")");
  };
  try {
    torch::serialize::InputArchive archive, weights;
    archive.load_from(file.string(), device);
    const auto get = [&](const char* key) {
      c10::IValue value;
      archive.read(key, value);
      return value;
    };
    const std::string kind = get("kind").toStringRef();
    if (kind != "generator") throw SynthError(file.string() + ": a model of kind '" + kind + "', not a generator");
    if (get("format").toInt() != kGenmodelFormat) throw damaged("unknown format version");
    const auto get_int = [&](const char* key) { return static_cast<int>(get(key).toInt()); };
    GeneratorOptions o;
    o.latent = get_int("latent");
    o.channels = get_int("channels");
    o.mapping_layers = get_int("mapping_layers");
    o.steps = get_int("steps");
    o.batch = get_int("batch");
    o.learning_rate = get("learning_rate").toDouble();
    o.r1_gamma = get("r1_gamma").toDouble();
    o.r1_every = get_int("r1_every");
    o.augment = get("augment").toBool();
    o.ema_half_life = get("ema_half_life").toDouble();
    o.truncation_psi = get("truncation_psi").toDouble();
    o.projection_steps = get_int("projection_steps");
    o.seed = static_cast<std::uint64_t>(get("seed").toInt());
    o.device = device;
    NetworkLayout layout;
    layout.latent = o.latent;
    layout.channels = o.channels;
    layout.mapping_layers = o.mapping_layers;
    layout.rows = get_int("rows");
    layout.cols = get_int("cols");
    layout.chart_size = get_int("chart_size");
    check_layout(layout);
    auto networks = std::make_unique<Networks>(layout, o.seed, device);
    archive.read("weights", weights);
    networks->ema->load(weights);
    networks->ema->to(device);
    if (static_cast<std::uint64_t>(get("checksum").toInt()) != genmodel_checksum(networks->ema)) {
      throw damaged("its weights do not match their checksum");
    }
    return std::unique_ptr<GeneratorModel>(new GeneratorModel(o, get_int("charts"), std::move(networks)));
  } catch (const SynthError&) {
    throw;
  } catch (const c10::Error& e) {
    throw damaged(e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw damaged(e.what());
  }
}

}  // namespace auvnet::synth
