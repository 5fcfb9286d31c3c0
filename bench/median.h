#pragma once
// The median the benchmarks report (the upper one of an even count; 0 for no values).
#include <algorithm>
#include <vector>

namespace auvnet::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace auvnet::bench
