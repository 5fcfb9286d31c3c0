#pragma once
// Work split over threads without losing its errors: an exception that escapes a std::thread
// ends the whole process (std::terminate), so each task's exception is caught on its thread and
// the first one rethrown on the caller's once every thread has joined.
#include <exception>
#include <thread>
#include <vector>

namespace auvnet {

// Calls task(i) for i in [0, count), each on a thread of its own (task(0) on the calling one).
template <typename Task>
void run_on_threads(int count, const Task& task) {
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count > 0 ? count : 0));
  auto guarded = [&](int i) {
    try {
      task(i);
    } catch (...) {
      errors[static_cast<size_t>(i)] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int i = 1; i < count; ++i) workers.emplace_back(guarded, i);
  if (count > 0) guarded(0);
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace auvnet
