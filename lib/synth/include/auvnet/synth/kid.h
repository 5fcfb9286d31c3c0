#pragma once
// Offline metrics of generated textures, on features of features.h ([N, D] rows, any float type;
// computed in double): KID (how far samples are from the training textures as a distribution),
// memorisation (whether samples are copies of training textures) and diversity (whether samples
// differ from each other). Distances are Euclidean in feature space. All throw SynthError for
// empty sets, rows of different sizes, or fewer than 2 rows where a pair is needed.
#include <cstdint>
#include <vector>

#include <torch/torch.h>

namespace auvnet::synth {

struct KidOptions {
  int subsets = 100;         // random subset pairs averaged over
  int subset_size = 1000;    // m, lowered to the smaller set's size when that has fewer rows
  std::uint64_t seed = 0;    // picks the subsets
};

struct KidResult {
  double mean = 0;    // mean over subsets of the unbiased MMD^2; can be (slightly) negative
  // Spread of the subset estimates (population form; 0 for one subset, and 0 when m covers both
  // whole sets: every subset is then the same). Not the metric's uncertainty on small sets: on
  // the 47 exported cars split 24 / 23, KID moved 8 times more between random splits than this.
  double stddev = 0;
  int subset_size = 0;  // m actually used
};

// Kernel Inception Distance (Binkowski et al. 2018, "Demystifying MMD GANs") with features of
// our own: the unbiased estimate of MMD^2 between the two sets under the cubic polynomial kernel
// k(x, y) = (x . y / D + 1)^3, on `subsets` pairs of m rows drawn without replacement from each
// set, m = min(rows of a, rows of b, subset_size). Needs m >= 2.
KidResult kid(const torch::Tensor& a, const torch::Tensor& b, const KidOptions& options = {});

struct Memorisation {
  std::vector<double> sample_distance;          // per sample: distance to its nearest training texture
  std::vector<std::int64_t> nearest_training;   // per sample: that texture's row
  std::vector<double> training_distance;        // per training texture: distance to its nearest other one
  double sample_median = 0, training_median = 0;
};

// Samples that sit much closer to training textures (sample_median) than training textures sit
// to each other (training_median) are copies rather than new textures. An exact copy has
// distance 0; a training set holding the same texture twice has training distance 0 for both.
// Needs at least 1 sample and 2 training rows.
Memorisation memorisation(const torch::Tensor& samples, const torch::Tensor& training);

// Mean distance over all unordered pairs of rows (at least 2): 0 when every row is the same.
double diversity(const torch::Tensor& features);

}  // namespace auvnet::synth
