#pragma once
// A one-line progress bar with ETA on stderr for the command-line tools. On a terminal it redraws
// in place; otherwise (logs, CI) it prints nothing and lets the tool's own lines show progress.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "auvnet/common/stopwatch.h"

namespace auvnet::apps {

class ProgressBar {
 public:
  // `done` of `total` items are finished already (a resumed job); the ETA counts only new ones.
  explicit ProgressBar(size_t total, size_t done = 0)
      : total_(total), done_(done), first_(done), interactive_(::isatty(STDERR_FILENO) != 0) {}

  // Prints a line above the bar (the bar is redrawn below it); warnings and errors go to stderr.
  void print(const std::string& line, FILE* stream = stdout) {
    clear();
    std::fprintf(stream, "%s\n", line.c_str());
    std::fflush(stream);
    draw();
  }
  void print_problem(const std::string& line) { print(line, stderr); }

  void advance(const std::string& label) {
    ++done_;
    label_ = label;
    draw();
  }

  void finish() { clear(); }

 private:
  void clear() {
    if (interactive_) std::fprintf(stderr, "\r\033[2K");
  }

  void draw() {
    if (!interactive_) return;
    constexpr int kWidth = 30;
    const double elapsed = clock_.elapsed();
    const double fraction = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<size_t>(filled), '=');
    bar.resize(kWidth, ' ');
    const size_t new_done = done_ - first_;
    const double eta = new_done == 0 ? 0.0 : elapsed / static_cast<double>(new_done) * static_cast<double>(total_ - done_);
    std::fprintf(stderr, "\r\033[2K[%s] %zu/%zu  %.0fs elapsed, ETA %.0fs  %s", bar.c_str(), done_, total_,
                 elapsed, eta, label_.c_str());
    std::fflush(stderr);
  }

  size_t total_;
  size_t done_;
  size_t first_;
  bool interactive_;
  std::string label_;
  Stopwatch clock_;
};

}  // namespace auvnet::apps
