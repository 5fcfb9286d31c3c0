#include "auvnet/geometry/atomic_file.h"

#include <fcntl.h>  // AT_FDCWD
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc 2.28)
#include <unistd.h>

#include <cerrno>

#include <atomic>
#include <fstream>

#include "auvnet/geometry/error.h"

namespace fs = std::filesystem;

namespace auvnet::geometry {

namespace {

// Hidden, and unique per process and call, so parallel writers never share a temporary file.
fs::path temporary_beside(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

// rename() replaces a file, or an empty folder only. A finished folder swaps places with the
// earlier one in one step (Linux's renameat2 RENAME_EXCHANGE), which is then removed: a process
// killed in between leaves one of the two whole under the target's name, never none. Where the
// file system cannot exchange, two renames (the earlier folder moved aside first) must do.
void move_into_place(const fs::path& temporary, const fs::path& target) {
  if (fs::is_directory(temporary) && fs::is_directory(target)) {
    std::error_code ignored;
    if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(temporary, ignored);  // now the earlier folder
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
      throw fs::filesystem_error("cannot exchange the folders", temporary, target,
                                 std::error_code(errno, std::generic_category()));
    }
    const fs::path aside = temporary_beside(target);
    fs::rename(target, aside);
    fs::rename(temporary, target);
    fs::remove_all(aside, ignored);
    return;
  }
  fs::rename(temporary, target);
}

// The writer names the path it was given, the temporary one; the user knows only the target.
std::string with_target_name(std::string message, const std::string& temporary, const std::string& target) {
  for (size_t at = message.find(temporary); at != std::string::npos; at = message.find(temporary, at + target.size())) {
    message.replace(at, temporary.size(), target);
  }
  return message;
}

}  // namespace

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  // The folders made for the target, deepest first: a failed write removes them again (those still
  // empty), so it leaves no trace, not even an empty shapes/NAME folder.
  std::vector<fs::path> made;
  for (fs::path folder = target.parent_path(); !folder.empty() && !fs::exists(folder); folder = folder.parent_path()) {
    made.push_back(folder);
  }
  std::error_code error;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), error);
  if (error) {
    throw GeometryError(target.string() + ": cannot create its folder " + target.parent_path().string() + " (" +
                        error.message() + ")");
  }
  const fs::path temporary = temporary_beside(target);
  const auto discard = [&] {
    fs::remove_all(temporary, error);
    for (const fs::path& folder : made) fs::remove(folder, error);  // fails, as it should, when not empty
  };
  try {
    write(temporary);
    move_into_place(temporary, target);
  } catch (const fs::filesystem_error& e) {
    discard();
    throw GeometryError(target.string() + ": cannot write or move the finished file into place (" +
                        e.code().message() + ")");
  } catch (const GeometryError& e) {
    discard();
    throw GeometryError(with_target_name(e.what(), temporary.string(), target.string()));
  } catch (...) {
    discard();
    throw;
  }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  write_atomically(target, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw GeometryError(target.string() + ": cannot write (disk full or no permission?)");
  });
}

bool is_temporary_name(const std::string& name, long* pid) {
  // ".TARGET.tmpPID-COUNTER", as write_atomically names them.
  const size_t tmp = name.rfind(".tmp");
  if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp == 0) return false;
  const size_t dash = name.find('-', tmp);
  if (dash == std::string::npos || dash == tmp + 4 || dash + 1 == name.size()) return false;
  auto digits = [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      if (name[i] < '0' || name[i] > '9') return false;
    }
    return end - begin < 12;
  };
  if (!digits(tmp + 4, dash) || !digits(dash + 1, name.size())) return false;
  if (pid) *pid = std::stol(name.substr(tmp + 4, dash - tmp - 4));
  return true;
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& folder) {
  std::vector<fs::path> removed;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return removed;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    long pid = 0;
    if (!is_temporary_name(entry.path().filename().string(), &pid)) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it exists, not ours).
    const bool writer_alive = pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
    if (!writer_alive && fs::remove_all(entry.path(), error) > 0) removed.push_back(entry.path());
  }
  return removed;
}

}  // namespace auvnet::geometry
