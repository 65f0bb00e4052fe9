#include "live_schedule.h"

namespace kdtrace::ui {

int nextDivisor(int divisor, double seconds, double budget) {
  if (seconds > budget && divisor < kCoarsestDivisor) return divisor * 2;
  if (divisor > 1 && seconds * 4.0 <= budget * 0.75) return divisor / 2;
  return divisor;
}

void LiveSchedule::moved() {
  dirty_ = true;
  phase_ = LivePhase::Moving;
}

void LiveSchedule::restart() {
  // Refine again; a frame or refinement in flight finishes or is replaced as usual.
  dirty_ = false;
  phase_ = LivePhase::Refining;
  if (running_ == LiveTaskKind::Refine) dirty_ = true;  // cancel it, then start over
}

void LiveSchedule::frameDone(double seconds) {
  running_ = LiveTaskKind::None;
  divisor_ = nextDivisor(divisor_, seconds, budget_);
  // No change since the frame started: the view has stopped, refine it.
  if (!dirty_) phase_ = LivePhase::Refining;
}

void LiveSchedule::refineDone() {
  running_ = LiveTaskKind::None;
  if (!dirty_) phase_ = LivePhase::Converged;
}

void LiveSchedule::taskDropped() {
  if (running_ == LiveTaskKind::Frame) dirty_ = true;  // its view was never shown: trace it again
  running_ = LiveTaskKind::None;
}

LiveTask LiveSchedule::start() {
  if (running_ != LiveTaskKind::None) return {};
  if (dirty_ && phase_ == LivePhase::Refining) dirty_ = false;  // x during a refinement
  if (dirty_) {
    dirty_ = false;
    phase_ = LivePhase::Moving;
    running_ = LiveTaskKind::Frame;
    return {LiveTaskKind::Frame, divisor_};
  }
  if (phase_ == LivePhase::Refining) {
    running_ = LiveTaskKind::Refine;
    return {LiveTaskKind::Refine, 1};
  }
  return {};
}

std::string_view toString(LivePhase phase) {
  switch (phase) {
    case LivePhase::Moving:
      return "moving";
    case LivePhase::Refining:
      return "refining";
    case LivePhase::Converged:
      return "converged";
  }
  return "?";
}

}  // namespace kdtrace::ui
