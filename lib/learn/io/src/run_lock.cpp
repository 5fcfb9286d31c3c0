#include "run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "auvnet/learn/error.h"

namespace fs = std::filesystem;

namespace auvnet::learn {

RunLock::RunLock(const fs::path& run) {
  std::error_code error;
  fs::create_directories(run, error);
  const fs::path file = run / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw LearnError(file.string() + ": cannot open the run's lock file (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    ::close(fd_);
    if (why == EWOULDBLOCK) {
      throw LearnError(run.string() + ": another process is training in this run folder (it holds " + file.string() +
                       "); wait for it or choose another --out");
    }
    throw LearnError(file.string() + ": cannot lock (" + std::strerror(why) + ")");
  }
}

RunLock::~RunLock() {
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

}  // namespace auvnet::learn
