#pragma once
// How every auvnet tool ends: results and progress on stdout; warnings and errors on stderr (so
// a script that reads stdout never mistakes an error for output); an error's exit status is 2,
// whatever was thrown, never an abort.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <new>

namespace auvnet::apps {

// spdlog's messages ("error: ...", "warning: ...") to stderr; stdout line-buffered, so progress
// lines appear at once in logs too.
inline void messages_to_stderr() {
  auto logger = spdlog::stderr_color_mt("auvnet");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("%^%l%$: %v");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
}

// Runs the tool's body; any exception becomes an error line on stderr and exit status 2.
template <typename Body>
int run_reporting_errors(const Body& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    spdlog::error("out of memory (a size or count too large for this machine?)");
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  } catch (...) {
    spdlog::error("an unknown error");
  }
  return 2;
}

}  // namespace auvnet::apps
