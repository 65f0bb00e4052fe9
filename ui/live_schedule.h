// What live mode traces next (GL-free, unit-tested). While the view changes, frames are traced at a
// reduced resolution, 1/8, 1/4, 1/2 or 1 of the window's pixels per side, chosen from the last
// frames' times to meet a frame-time budget; once a frame completes with no change since it
// started, the view is refined at full resolution, pass by pass up to the panel's spp.
#pragma once

#include <string_view>

namespace kdtrace::ui {

/// 50 ms a frame: 20 ray-traced frames a second while the camera moves.
inline constexpr double kDefaultFrameBudget = 0.050;
inline constexpr int kCoarsestDivisor = 8;

enum class LivePhase {
  Moving,     ///< low-resolution frames follow the view
  Refining,   ///< full resolution, passes adding samples
  Converged,  ///< every sample of the panel's spp is shown
};

enum class LiveTaskKind { None, Frame, Refine };

struct LiveTask {
  LiveTaskKind kind = LiveTaskKind::None;
  int divisor = 1;  ///< Frame: the image is (width / divisor) x (height / divisor), rounded up
  bool operator==(const LiveTask&) const = default;
};

/// The next divisor after a frame at `divisor` took `seconds`: coarser when over the budget, finer
/// when the next finer one (four times the pixels) would still fit in three quarters of it.
int nextDivisor(int divisor, double seconds, double budget);

class LiveSchedule {
 public:
  explicit LiveSchedule(double budget = kDefaultFrameBudget) : budget_(budget) {}

  /// The camera or a parameter changed: a refinement in flight must be cancelled (cancelNow()).
  void moved();
  /// Key x in live mode: refine the current view again from its first pass.
  void restart();
  /// The frame budget changed: the divisor adapts from the next frame's time.
  void setBudget(double seconds) { budget_ = seconds; }
  /// The running Frame task completed in `seconds`.
  void frameDone(double seconds);
  /// The running Refine task completed all its passes.
  void refineDone();
  /// The running task was cancelled or failed: what it was doing must be done again.
  void taskDropped();

  /// True while a Refine task runs that a move has made stale.
  bool cancelNow() const { return running_ == LiveTaskKind::Refine && dirty_; }
  /// What to start now that no task runs (None: nothing to do); marks it as running.
  LiveTask start();

  LivePhase phase() const { return phase_; }
  int divisor() const { return divisor_; }
  double budget() const { return budget_; }
  LiveTaskKind running() const { return running_; }

 private:
  double budget_;
  int divisor_ = 4;  ///< a guess for the first frame; the times correct it within a few frames
  bool dirty_ = true;
  LivePhase phase_ = LivePhase::Moving;
  LiveTaskKind running_ = LiveTaskKind::None;
};

std::string_view toString(LivePhase phase);

}  // namespace kdtrace::ui
