#pragma once
// Seeded randomness that gives the same numbers with every standard library (std::
// distributions are implementation-defined, so datasets would differ between toolchains).
#include <cstdint>
#include <random>
#include <string>

namespace auvnet {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0 (rejection sampling: no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t r;
    do r = engine_(); while (r >= limit);
    return r % n;
  }

 private:
  std::mt19937_64 engine_;
};

// A seed for one named item (a shape), independent of the order items are processed in.
inline std::uint64_t derive_seed(std::uint64_t seed, const std::string& name) {
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : name) hash = (hash ^ c) * 1099511628211ull;
  return seed ^ (hash + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
}

}  // namespace auvnet
