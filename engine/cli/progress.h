// Render progress on stderr: a redrawn bar on a terminal, plain lines (every 10%) otherwise.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>

namespace kdtrace::cli {

class Progress {
 public:
  Progress();
  /// Thread-safe; called from render workers as tiles finish.
  void update(int tilesDone, int tilesTotal, std::uint64_t raysSoFar);
  /// Ends the bar's line (terminal) so that the summary starts on a fresh line.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(double fraction, double elapsed, double mrays);

  std::mutex mutex_;
  Clock::time_point start_;
  Clock::time_point lastDraw_;
  bool terminal_;
  int lastDecile_ = -1;
  bool drawn_ = false;
};

}  // namespace kdtrace::cli
