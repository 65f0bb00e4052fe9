#include "live_schedule.h"

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kdtrace::ui {
namespace {

TEST(LiveSchedule, DivisorGetsCoarserOverBudgetAndFinerWellUnderIt) {
  EXPECT_EQ(nextDivisor(2, 0.080, 0.050), 4);
  EXPECT_EQ(nextDivisor(8, 0.500, 0.050), 8);  // the coarsest stays
  EXPECT_EQ(nextDivisor(4, 0.005, 0.050), 2);
  EXPECT_EQ(nextDivisor(1, 0.001, 0.050), 1);  // full resolution is the finest
  EXPECT_EQ(nextDivisor(4, 0.020, 0.050), 4);  // 4 x 20 ms would not fit
}

TEST(LiveSchedule, FramesWhileMovingThenRefinementOnceAFrameSawNoMove) {
  LiveSchedule s;
  EXPECT_EQ(s.start(), (LiveTask{LiveTaskKind::Frame, 4}));
  s.moved();                    // during the frame
  EXPECT_FALSE(s.cancelNow());  // a frame in flight finishes
  s.frameDone(0.005);
  EXPECT_EQ(s.phase(), LivePhase::Moving);
  EXPECT_EQ(s.start(), (LiveTask{LiveTaskKind::Frame, 2}));
  s.frameDone(0.030);
  EXPECT_EQ(s.phase(), LivePhase::Refining);
  EXPECT_EQ(s.start(), (LiveTask{LiveTaskKind::Refine, 1}));
  s.moved();
  EXPECT_TRUE(s.cancelNow());  // a refinement in flight is stale at once
  s.taskDropped();
  EXPECT_EQ(s.start(), (LiveTask{LiveTaskKind::Frame, 2}));
  s.frameDone(0.030);
  EXPECT_EQ(s.start().kind, LiveTaskKind::Refine);
  s.refineDone();
  EXPECT_EQ(s.phase(), LivePhase::Converged);
  EXPECT_EQ(s.start(), LiveTask{});
}

TEST(LiveSchedule, RestartRefinesAgainAndCancelsARunningRefinement) {
  LiveSchedule s;
  s.start();
  s.frameDone(0.010);
  s.start();
  s.restart();
  EXPECT_TRUE(s.cancelNow());
  s.taskDropped();
  EXPECT_EQ(s.start().kind, LiveTaskKind::Refine);
  s.refineDone();
  s.restart();
  EXPECT_EQ(s.start().kind, LiveTaskKind::Refine);
}

TEST(LiveSchedule, BudgetChangeMovesTheDivisorFromTheNextFrame) {
  LiveSchedule s(0.050);
  s.start();
  s.moved();
  s.frameDone(0.040);  // fits 50 ms
  EXPECT_EQ(s.divisor(), 4);
  s.setBudget(0.020);
  s.start();
  s.moved();
  s.frameDone(0.040);
  EXPECT_EQ(s.divisor(), 8);
}

std::string describe(const std::vector<std::string>& events) {
  std::ostringstream out;
  for (const std::string& e : events) out << e << ' ';
  return out.str();
}

// Drives the schedule as the viewer does, with random moves, restarts, budget changes, frame and
// pass completions and cancels, and checks after each step: one task at a time, a stale refinement
// is always flagged, the divisor stays one of 1, 2, 4, 8, and a view that stops moving always
// reaches a refinement and then convergence.
TEST(LiveSchedule, RandomEventSequencesKeepOneTaskAndAlwaysConverge) {
  std::mt19937 rng(20261221);
  for (int sequence = 0; sequence < 3000; ++sequence) {
    LiveSchedule s;
    LiveTask running;
    bool movedSinceStart = false;
    std::vector<std::string> events;
    for (int step = 0; step < 30; ++step) {
      const int e = std::uniform_int_distribution<int>(0, 5)(rng);
      const double seconds = std::uniform_real_distribution<double>(0.001, 0.3)(rng);
      if (e == 0) {
        events.push_back("moved");
        s.moved();
        movedSinceStart = true;
      } else if (e == 1) {
        events.push_back("restart");
        s.restart();
      } else if (e == 2) {
        events.push_back("budget");
        s.setBudget(seconds);
      } else if (e == 3 && running.kind == LiveTaskKind::Frame) {
        events.push_back("frameDone");
        s.frameDone(seconds);
        running = {};
      } else if (e == 4 && running.kind == LiveTaskKind::Refine) {
        events.push_back("refineDone");
        s.refineDone();
        running = {};
      }
      if (running.kind == LiveTaskKind::Refine && movedSinceStart) {
        ASSERT_TRUE(s.cancelNow()) << describe(events);
      }
      if (s.cancelNow()) {
        events.push_back("cancel");
        s.taskDropped();
        running = {};
      }
      if (running.kind == LiveTaskKind::None) {
        running = s.start();
        movedSinceStart = false;
        if (running.kind != LiveTaskKind::None) {
          events.push_back("start");
        }
      } else {
        ASSERT_EQ(s.start(), LiveTask{}) << "a second task: " << describe(events);
      }
      const int d = s.divisor();
      ASSERT_TRUE(d == 1 || d == 2 || d == 4 || d == 8) << d << ": " << describe(events);
      ASSERT_EQ(s.running(), running.kind) << describe(events);
    }
    // The view stops: finishing whatever runs leads to a refinement, then to convergence.
    for (int i = 0; i < 4 && s.phase() != LivePhase::Converged; ++i) {
      if (running.kind == LiveTaskKind::Frame) s.frameDone(0.01);
      if (running.kind == LiveTaskKind::Refine) s.refineDone();
      running = s.start();
    }
    ASSERT_EQ(s.phase(), LivePhase::Converged) << describe(events);
  }
}

}  // namespace
}  // namespace kdtrace::ui
