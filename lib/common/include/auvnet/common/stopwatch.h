#pragma once
// Wall-clock timing for the per-stage timings, progress ETAs and benchmarks of every layer.
#include <chrono>

namespace auvnet {

class Stopwatch {
 public:
  // Seconds since construction or the previous lap().
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

  // Seconds since construction, laps or not.
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

}  // namespace auvnet
