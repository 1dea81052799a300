#include "StopSignal.h"

#include <csignal>

namespace bioloco::cli {

namespace {

std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler may only touch a lock-free atomic");

void onStopSignal(int) { g_stop_requested.store(true, std::memory_order_relaxed); }

}  // namespace

const std::atomic<bool>* installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action (terminate)
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &g_stop_requested;
}

}  // namespace bioloco::cli
