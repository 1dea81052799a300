#pragma once
/** @file
 * VTK on Debian 12 renders through X (vtkXOpenGLRenderWindow, also for offscreen rendering): without an X server
 * VTK either aborts or waits. These guards turn that into a clear error: requireDisplay() before any render window
 * is made, and a RenderWatchdog around rendering that ends the process with a message if a render hangs.
 * Headless machines: run under a virtual X server, `xvfb-run -a bioloco render ...` (docs/rendering.md).
 */
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace bioloco {

/** Throws std::runtime_error explaining what to do when DISPLAY is unset, or names a local display (":N") whose
 *  X socket /tmp/.X11-unix/XN does not exist. */
void requireDisplay();

/** While alive, ends the process (status 1, message on stderr naming `what` and DISPLAY) if pet() is not called
 *  for `timeout_s` seconds. */
class RenderWatchdog {
 public:
  RenderWatchdog(double timeout_s, std::string what);
  ~RenderWatchdog();
  RenderWatchdog(const RenderWatchdog&) = delete;
  RenderWatchdog& operator=(const RenderWatchdog&) = delete;
  void pet();

 private:
  double timeout_s_;
  std::string what_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  long generation_ = 0;
  std::thread thread_;
};

}  // namespace bioloco
