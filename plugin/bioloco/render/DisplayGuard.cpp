#include "bioloco/render/DisplayGuard.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace bioloco {

void requireDisplay() {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d)
    throw std::runtime_error(
        "no X display: DISPLAY is unset, and VTK here renders through X. On a headless machine run under a "
        "virtual X server: xvfb-run -a bioloco render ... (package xvfb)");
  const std::string s(d);
  if (s[0] == ':') {  // local display ":N" or ":N.S": its socket must exist
    const std::string n = s.substr(1, s.find('.') == std::string::npos ? std::string::npos : s.find('.') - 1);
    const std::string socket = "/tmp/.X11-unix/X" + n;
    if (!std::filesystem::exists(socket))
      throw std::runtime_error("no X server for DISPLAY=" + s + " (" + socket +
                               " does not exist); start one or run under xvfb-run -a");
  }
}

RenderWatchdog::RenderWatchdog(double timeout_s, std::string what) : timeout_s_(timeout_s), what_(std::move(what)) {
  thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      const long g = generation_;
      const bool woke = cv_.wait_for(lock, std::chrono::duration<double>(timeout_s_), [&] { return done_ || generation_ != g; });
      if (!woke) {
        const char* d = std::getenv("DISPLAY");
        std::fprintf(stderr,
                     "bioloco: %s did not finish within %.0f s (DISPLAY=%s): the X server does not answer. "
                     "Run under xvfb-run -a, or check the display.\n",
                     what_.c_str(), timeout_s_, d ? d : "(unset)");
        std::fflush(stderr);
        std::_Exit(1);
      }
    }
  });
}

RenderWatchdog::~RenderWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderWatchdog::pet() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
  }
  cv_.notify_all();
}

}  // namespace bioloco
