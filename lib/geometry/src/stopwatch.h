#pragma once
// Private: wall-clock laps for the per-stage timings of the pipelines.
#include <chrono>

namespace auvnet::geometry {

class Stopwatch {
 public:
  // Seconds since construction or the previous call.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace auvnet::geometry
