#include "auvnet/synth/kid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "auvnet/common/random.h"
#include "auvnet/synth/error.h"

namespace auvnet::synth {

namespace {

// Rows of distances computed at once: bounds the [rows, other set] block in memory.
constexpr std::int64_t kKidDistanceRows = 256;

// `features` as a CPU double [N, D] matrix, after the checks every metric needs.
torch::Tensor kid_checked(const torch::Tensor& features, const std::string& what, std::int64_t min_rows) {
  if (!features.defined() || features.dim() != 2)
    throw SynthError(what + ": features must be an [N, D] matrix, got " +
                     (features.defined() ? std::to_string(features.dim()) + " dimensions" : "no tensor"));
  if (features.size(0) < min_rows)
    throw SynthError(what + ": needs at least " + std::to_string(min_rows) + " rows, got " +
                     std::to_string(features.size(0)));
  if (features.size(1) == 0) throw SynthError(what + ": features have no columns");
  torch::Tensor result = features.to(torch::kCPU, torch::kFloat64).contiguous();
  if (!torch::isfinite(result).all().item<bool>()) throw SynthError(what + ": features hold NaN or infinite values");
  return result;
}

void kid_same_columns(const torch::Tensor& a, const torch::Tensor& b, const std::string& what) {
  if (a.size(1) != b.size(1))
    throw SynthError(what + ": feature sizes differ (" + std::to_string(a.size(1)) + " and " +
                     std::to_string(b.size(1)) + " columns): were both sets extracted the same way?");
}

// Unbiased MMD^2 of two sets of m rows each under k(x, y) = (x . y / D + 1)^3: within-set sums
// leave out k(x_i, x_i), which would bias the estimate upwards by the kernel's own scale.
double kid_unbiased_mmd2(const torch::Tensor& x, const torch::Tensor& y) {
  const double m = static_cast<double>(x.size(0)), d = static_cast<double>(x.size(1));
  const auto kernel = [d](const torch::Tensor& p, const torch::Tensor& q) {
    return (torch::mm(p, q.t()) / d + 1.0).pow(3);
  };
  const torch::Tensor kxx = kernel(x, x), kyy = kernel(y, y);
  const double within = (kxx.sum().item<double>() - kxx.diagonal().sum().item<double>() +
                         kyy.sum().item<double>() - kyy.diagonal().sum().item<double>()) / (m * (m - 1));
  return within - 2.0 * kernel(x, y).sum().item<double>() / (m * m);
}

// `m` distinct rows of `order` chosen uniformly (partial Fisher-Yates on the current order).
torch::Tensor kid_subset(std::vector<std::int64_t>& order, std::int64_t m, Random& random) {
  const std::int64_t n = static_cast<std::int64_t>(order.size());
  for (std::int64_t i = 0; i < m; ++i)
    std::swap(order[i], order[i + static_cast<std::int64_t>(random.below(n - i))]);
  return torch::tensor(std::vector<std::int64_t>(order.begin(), order.begin() + m), torch::kInt64);
}

double kid_median(std::vector<double> values) {
  const std::size_t half = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + half, values.end());
  const double upper = values[half];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + half));
}

// Exact Euclidean distances (by differences: the |x|^2 + |y|^2 - 2 x.y shortcut loses an exact
// copy's 0 to cancellation) between rows [start, start + count) of `from` and every row of `to`.
torch::Tensor kid_distances(const torch::Tensor& from, std::int64_t start, std::int64_t count, const torch::Tensor& to) {
  constexpr std::int64_t kDifferences = 2;  // cdist's compute_mode "donot_use_mm_for_euclid_dist"
  return torch::cdist(from.narrow(0, start, count), to, 2.0, kDifferences);
}

}  // namespace

KidResult kid(const torch::Tensor& a, const torch::Tensor& b, const KidOptions& options) {
  const torch::Tensor x = kid_checked(a, "KID (first set)", 2), y = kid_checked(b, "KID (second set)", 2);
  kid_same_columns(x, y, "KID");
  if (options.subsets < 1) throw SynthError("KID: needs at least 1 subset, got " + std::to_string(options.subsets));
  if (options.subset_size < 2)
    throw SynthError("KID: subset size must be at least 2 (pairs within a subset), got " +
                     std::to_string(options.subset_size));

  KidResult result;
  const std::int64_t m = std::min({x.size(0), y.size(0), static_cast<std::int64_t>(options.subset_size)});
  result.subset_size = static_cast<int>(m);
  std::vector<std::int64_t> order_x(x.size(0)), order_y(y.size(0));
  std::iota(order_x.begin(), order_x.end(), 0);
  std::iota(order_y.begin(), order_y.end(), 0);
  Random random(options.seed);
  std::vector<double> estimates;
  for (int s = 0; s < options.subsets; ++s) {
    const torch::Tensor rows_x = kid_subset(order_x, m, random), rows_y = kid_subset(order_y, m, random);
    estimates.push_back(kid_unbiased_mmd2(x.index_select(0, rows_x), y.index_select(0, rows_y)));
  }
  const double count = static_cast<double>(estimates.size());
  result.mean = std::accumulate(estimates.begin(), estimates.end(), 0.0) / count;
  double squares = 0;
  for (double e : estimates) squares += (e - result.mean) * (e - result.mean);
  result.stddev = std::sqrt(squares / count);
  return result;
}

Memorisation memorisation(const torch::Tensor& samples, const torch::Tensor& training) {
  const torch::Tensor s = kid_checked(samples, "memorisation (samples)", 1);
  const torch::Tensor t = kid_checked(training, "memorisation (training textures)", 2);
  kid_same_columns(s, t, "memorisation");

  Memorisation result;
  for (std::int64_t start = 0; start < s.size(0); start += kKidDistanceRows) {
    const std::int64_t count = std::min(kKidDistanceRows, s.size(0) - start);
    const auto [distance, index] = kid_distances(s, start, count, t).min(1);
    const auto* d = distance.data_ptr<double>();
    const auto* i = index.data_ptr<std::int64_t>();
    result.sample_distance.insert(result.sample_distance.end(), d, d + count);
    result.nearest_training.insert(result.nearest_training.end(), i, i + count);
  }
  for (std::int64_t start = 0; start < t.size(0); start += kKidDistanceRows) {
    const std::int64_t count = std::min(kKidDistanceRows, t.size(0) - start);
    torch::Tensor block = kid_distances(t, start, count, t);
    block.narrow(1, start, count).diagonal().fill_(std::numeric_limits<double>::infinity());  // not itself
    const torch::Tensor distance = std::get<0>(block.min(1)).contiguous();
    const auto* d = distance.data_ptr<double>();
    result.training_distance.insert(result.training_distance.end(), d, d + count);
  }
  result.sample_median = kid_median(result.sample_distance);
  result.training_median = kid_median(result.training_distance);
  return result;
}

double diversity(const torch::Tensor& features) {
  const torch::Tensor f = kid_checked(features, "diversity", 2);
  // Over ordered pairs the mean is the same; the diagonal (i = j) is exactly 0 and left out.
  double sum = 0;
  for (std::int64_t start = 0; start < f.size(0); start += kKidDistanceRows)
    sum += kid_distances(f, start, std::min(kKidDistanceRows, f.size(0) - start), f).sum().item<double>();
  const double n = static_cast<double>(f.size(0));
  return sum / (n * (n - 1));
}

}  // namespace auvnet::synth
