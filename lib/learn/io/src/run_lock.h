#pragma once
// Private to learn_io: one process at a time in a run folder. Two auv-fit given the same --out
// would both train and overwrite each other's checkpoints and log; the second is refused instead.
#include <filesystem>

namespace auvnet::learn {

class RunLock {
 public:
  // Takes an exclusive flock on RUN/.lock (created, with the folder, if need be). Throws
  // LearnError naming the folder when another process holds it. The kernel releases the lock
  // when the process ends, however it ends, so a killed run never leaves its folder locked.
  explicit RunLock(const std::filesystem::path& run);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace auvnet::learn
