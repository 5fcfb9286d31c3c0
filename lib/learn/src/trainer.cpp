#include "auvnet/learn/trainer.h"

#include <cmath>
#include <numeric>

#include "auvnet/common/random.h"
#include "auvnet/common/stopwatch.h"
#include "auvnet/learn/error.h"
#include "autocast_guard.h"
#include "auvnet/learn/archive_file.h"
#include "auvnet/learn/zip_checksums.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

namespace {

std::string joined_names(const std::vector<TrainingShape>& shapes) {
  std::string names;
  for (const TrainingShape& s : shapes) names += s.name + "\n";
  return names;
}

std::uint64_t step_seed(std::uint64_t seed, int epoch, int step) {
  return derive_seed(seed, "step " + std::to_string(epoch) + "/" + std::to_string(step));
}

// An untextured shape's colours are not its own: it learns from the other terms only.
LossWeights weights_for(const TrainingShape& shape, LossWeights weights) {
  if (!shape.textured) weights.color = 0.0;
  return weights;
}

// The losses are sums over thousands of points: computed in fp32 whatever the products ran in.
AuvNetOutput in_fp32(const AuvNetOutput& out) {
  AuvNetOutput f{out.uv.to(torch::kFloat), out.masks.to(torch::kFloat), {}};
  for (const torch::Tensor& c : out.channels) f.channels.push_back(c.to(torch::kFloat));
  return f;
}

std::string describe_terms(const LossTerms& t, const torch::Tensor& total) {
  const std::pair<const char*, torch::Tensor> terms[] = {{"color", t.color}, {"normal", t.normal}, {"xyz", t.xyz},
                                                         {"smooth", t.smooth}, {"prior", t.prior}, {"fold", t.fold},
                                                         {"total", total}};
  std::string text;
  for (const auto& [name, value] : terms) {
    if (!value.defined()) continue;
    text += (text.empty() ? "" : " ") + std::string(name) + " " + std::to_string(value.item<double>());
  }
  return text;
}

}  // namespace

Trainer::Trainer(const ModelOptions& model, const TrainingOptions& options, Schedule schedule,
                 std::vector<TrainingShape> shapes, torch::Device device, std::shared_ptr<DataParallel> parallel)
    : options_(options), schedule_(std::move(schedule)), device_(device), parallel_(std::move(parallel)) {
  schedule_.validate();
  if (shapes.empty()) throw LearnError("no shapes to train on");
  if (options.shapes_per_step < 1) throw LearnError("shapes per step must be at least 1");
  AutocastGuard::check(options.precision, device);
  for (const TrainingShape& s : shapes) shapes_.push_back(s.to(device));
  torch::manual_seed(options.seed);
  model_ = AuvNet(model);
  model_->to(device);
  if (options.freeze_generators) {
    for (BasisGenerator& generator : model_->generators) {
      for (torch::Tensor& p : generator->parameters()) p.requires_grad_(false);
    }
  }
  std::vector<torch::Tensor> trained;
  for (const torch::Tensor& p : model_->parameters()) {
    if (p.requires_grad()) trained.push_back(p);
  }
  optimizer_ = std::make_unique<torch::optim::Adam>(trained, torch::optim::AdamOptions(options.learning_rate));
  if (parallel_) parallel_->broadcast_from_first(model_->parameters());
}

int Trainer::shapes_per_update() const { return learn::shapes_per_update(options_.shapes_per_step, parallel_.get()); }

int Trainer::steps_per_epoch() const {
  return learn::steps_per_epoch(static_cast<int>(shapes_.size()), shapes_per_update());
}

std::vector<torch::Tensor> Trainer::trained_parameters() const {
  std::vector<torch::Tensor> trained;
  for (const auto& group : optimizer_->param_groups()) trained.insert(trained.end(), group.params().begin(), group.params().end());
  return trained;
}

std::pair<LossTerms, torch::Tensor> Trainer::accumulate(const TrainingShape& shape, const LossWeights& weights,
                                                        std::uint64_t seed, double scale) {
  const Batch batch = sample_batch(shape, options_.batch, seed);
  const BatchTargets truth = BatchTargets::gather(shape, batch);
  AuvNetOutput out;
  {
    const AutocastGuard reduced(options_.precision, device_);
    const ShapeCode code = model_->encode(shape.voxels);
    out = model_->forward(code, truth.points, truth.normals);
  }
  if (options_.precision != Precision::fp32) out = in_fp32(out);
  LossTerms terms = compute_losses(out, truth, batch, weights.prior > 0);
  const torch::Tensor total = terms.total(weights);
  // A NaN gradient would spoil every later step and the next checkpoint: left out, and the
  // caller stops before the weights change (the model and the last checkpoint stay as they were).
  if (std::isfinite(total.item<double>())) (scale == 1 ? total : total * scale).backward();
  return {terms, total};
}

std::string Trainer::not_finite(const TrainingShape& shape, const LossTerms& terms, const torch::Tensor& total) const {
  return "epoch " + std::to_string(epoch_ + 1) + ", step " + std::to_string(step_ + 1) + ", shape '" + shape.name +
         "': the loss is not a finite number (" + describe_terms(terms, total) +
         "); training stopped before this step changed the weights";
}

LossTerms Trainer::step(const TrainingShape& shape, const LossWeights& schedule_weights, std::uint64_t seed) {
  optimizer_->zero_grad();
  const auto [terms, total] = accumulate(shape, weights_for(shape, schedule_weights), seed, 1.0);
  if (!std::isfinite(total.item<double>())) throw LearnError(not_finite(shape, terms, total));
  optimizer_->step();
  return terms;
}

void Trainer::group_step(const std::vector<size_t>& order, int begin, int end, const LossWeights& weights) {
  optimizer_->zero_grad();
  const double scale = 1.0 / (end - begin);  // the mean gradient over the step's shapes
  // This step's terms summed over this rank's shapes, then the count of shapes whose loss was not finite.
  torch::Tensor step_sums = torch::zeros({8}, torch::kFloat64);
  std::string failure;
  const int mine = begin + (parallel_ ? parallel_->rank() : 0) * options_.shapes_per_step;
  for (int p = mine; p < std::min(mine + options_.shapes_per_step, end); ++p) {
    const TrainingShape& shape = shapes_[order[static_cast<size_t>(p)]];
    const LossWeights shape_weights = weights_for(shape, weights);
    const auto [t, total] = accumulate(shape, shape_weights, step_seed(options_.seed, epoch_, p), scale);
    if (!std::isfinite(total.item<double>())) {
      failure = not_finite(shape, t, total);
      step_sums[7] += 1;
      continue;
    }
    step_sums.slice(0, 0, 7) += torch::stack({t.color, t.normal, t.xyz, t.smooth, t.prior, t.fold, total})
                                    .detach()
                                    .to(torch::kCPU, torch::kFloat64);
  }
  if (parallel_) {
    // Every rank sends every trained parameter's gradient, zeros where its shapes gave none.
    std::vector<torch::Tensor> summed;
    for (torch::Tensor& p : trained_parameters()) {
      if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
      summed.push_back(p.grad());
    }
    summed.push_back(step_sums);
    const Stopwatch sync;
    parallel_->sum(summed);
    sync_seconds_ += sync.elapsed();
  }
  if (step_sums[7].item<double>() > 0) {
    throw LearnError(!failure.empty() ? failure
                                      : "rank " + std::to_string(parallel_->rank()) + ": another rank's loss at epoch " +
                                            std::to_string(epoch_ + 1) + ", step " + std::to_string(step_ + 1) +
                                            " is not a finite number; training stopped before this step changed the weights");
  }
  optimizer_->step();
  sums_.slice(0, 0, 7) += step_sums.slice(0, 0, 7);
}

std::vector<size_t> Trainer::shape_order(int epoch) const {
  std::vector<size_t> order(shapes_.size());
  std::iota(order.begin(), order.end(), size_t{0});
  Random random(derive_seed(options_.seed, "order " + std::to_string(epoch)));
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[random.below(i)]);
  return order;
}

EpochReport Trainer::finish_epoch() {
  const auto steps = static_cast<double>(shapes_.size());  // the sums are over every shape of the epoch
  const auto s = sums_.accessor<double, 1>();
  EpochReport report;
  report.epoch = epoch_;
  report.stage = schedule_.stage_of(epoch_);
  report.weights = schedule_.weights_at(epoch_);
  report.color = s[0] / steps, report.normal = s[1] / steps, report.xyz = s[2] / steps;
  report.smooth = s[3] / steps, report.prior = s[4] / steps, report.fold = s[5] / steps, report.total = s[6] / steps;
  report.seconds = s[7];
  report.sync_seconds = sync_seconds_;
  sums_.zero_();
  sync_seconds_ = 0;
  ++epoch_;
  step_ = 0;
  return report;
}

bool Trainer::train(const TrainCallbacks& callbacks) {
  const int steps = steps_per_epoch(), group = shapes_per_update(), shapes = static_cast<int>(shapes_.size());
  while (!finished()) {
    const LossWeights weights = schedule_.weights_at(epoch_);
    model_->set_band_progress(model_->options.generator_octaves * schedule_.bands_at(epoch_));
    const std::vector<size_t> order = shape_order(epoch_);
    while (step_ < steps) {
      bool stop = callbacks.should_stop && callbacks.should_stop();
      if (parallel_) stop = parallel_->any(stop);  // all ranks stop at the same step
      if (stop) return false;
      const Stopwatch clock;
      group_step(order, step_ * group, std::min((step_ + 1) * group, shapes), weights);
      sums_[7] += clock.elapsed();
      ++step_;
      if (callbacks.on_step) callbacks.on_step(step_, steps);
    }
    const EpochReport report = finish_epoch();
    if (callbacks.on_epoch) callbacks.on_epoch(report);
  }
  return true;
}

void Trainer::save(const fs::path& file, const std::map<std::string, std::string>& metadata) const {
  torch::serialize::OutputArchive archive, model_archive, optimizer_archive, metadata_archive;
  model_->save(model_archive);
  optimizer_->save(optimizer_archive);
  for (const auto& [key, value] : metadata) metadata_archive.write(key, c10::IValue(value));
  archive.write("model", model_archive);
  archive.write("optimizer", optimizer_archive);
  archive.write("metadata", metadata_archive);
  archive.write("epoch", c10::IValue(static_cast<int64_t>(epoch_)));
  archive.write("step", c10::IValue(static_cast<int64_t>(step_)));
  archive.write("sums", sums_);
  archive.write("shapes", c10::IValue(joined_names(shapes_)));
  archive.write("seed", c10::IValue(static_cast<int64_t>(options_.seed)));
  archive.write("shapes_per_update", c10::IValue(static_cast<int64_t>(shapes_per_update())));
  write_archive(archive, file, "checkpoint");
}

std::map<std::string, std::string> Trainer::load(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw LearnError(file.string() + ": no checkpoint");
  verify_zip_checksums(file);
  torch::serialize::InputArchive archive, model_archive, optimizer_archive, metadata_archive;
  c10::IValue epoch, step, shapes, seed;
  try {
    archive.load_from(file.string(), device_);
    archive.read("shapes", shapes);
    archive.read("seed", seed);
    archive.read("epoch", epoch);
    archive.read("step", step);
    archive.read("model", model_archive);
    archive.read("optimizer", optimizer_archive);
    archive.read("metadata", metadata_archive);
  } catch (const c10::Error& e) {
    throw LearnError(file.string() + ": not a readable checkpoint (" + e.what_without_backtrace() + ")");
  }
  if (shapes.toStringRef() != joined_names(shapes_)) {
    throw LearnError(file.string() + ": the checkpoint was made on other shapes than this dataset's");
  }
  if (seed.toInt() != static_cast<int64_t>(options_.seed)) {
    throw LearnError(file.string() + ": the checkpoint was made with seed " + std::to_string(seed.toInt()) +
                     ", not " + std::to_string(options_.seed));
  }
  c10::IValue saved_group(static_cast<int64_t>(1));  // checkpoints from before data parallelism: one shape a step
  archive.try_read("shapes_per_update", saved_group);
  if (step.toInt() != 0 && saved_group.toInt() != shapes_per_update()) {
    throw LearnError(file.string() + ": the checkpoint stopped inside an epoch with " +
                     std::to_string(saved_group.toInt()) + " shapes per step (ranks times --shapes-per-step), and " +
                     "this fit has " + std::to_string(shapes_per_update()) + ": resume it with the same, or resume " +
                     "from a checkpoint written at the end of an epoch");
  }
  model_->load(model_archive);
  optimizer_->load(optimizer_archive);
  if (parallel_) parallel_->broadcast_from_first(model_->parameters());
  torch::Tensor sums;
  archive.read("sums", sums);
  sums_ = sums.to(torch::kCPU, torch::kFloat64);
  // A checkpoint from before the fold term has no sum for it: insert one (the epoch's fold so far is 0).
  if (sums_.size(0) == 7) sums_ = torch::cat({sums_.slice(0, 0, 5), torch::zeros({1}, sums_.options()), sums_.slice(0, 5, 7)});
  epoch_ = static_cast<int>(epoch.toInt());
  step_ = static_cast<int>(step.toInt());
  std::map<std::string, std::string> metadata;
  for (const std::string& key : metadata_archive.keys()) {
    c10::IValue value;
    metadata_archive.read(key, value);
    metadata[key] = value.toStringRef();
  }
  return metadata;
}

void Trainer::load_model(const fs::path& file) { load_model_parameters(model_, file, device_); }

int load_model_parameters(AuvNet& model, const fs::path& file, torch::Device device) {
  if (!fs::is_regular_file(file)) throw LearnError(file.string() + ": no checkpoint");
  verify_zip_checksums(file);
  try {
    torch::serialize::InputArchive archive, model_archive;
    archive.load_from(file.string(), device);
    archive.read("model", model_archive);
    model->load(model_archive);
    c10::IValue epoch;
    archive.read("epoch", epoch);
    return static_cast<int>(epoch.toInt());
  } catch (const c10::Error& e) {
    throw LearnError(file.string() + ": not a checkpoint of this model (" + e.what_without_backtrace() + ")");
  }
}

}  // namespace auvnet::learn
