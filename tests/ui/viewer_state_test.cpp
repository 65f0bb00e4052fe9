#include "viewer_state.h"

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace kdtrace::ui {
namespace {

std::string describe(const std::vector<ViewEvent>& events) {
  std::ostringstream out;
  for (ViewEvent e : events) out << toString(e) << ' ';
  return out.str();
}

TEST(ViewerState, XStartsTraceAndYCancelsAndReturnsToPreview) {
  ViewerStateMachine m;
  EXPECT_EQ(m.state(), ViewState::Preview);
  EXPECT_EQ(m.handle(ViewEvent::KeyX), (ViewActions{.startTrace = true}));
  EXPECT_EQ(m.state(), ViewState::Tracing);
  EXPECT_TRUE(m.showsTrace());
  EXPECT_EQ(m.handle(ViewEvent::KeyY), (ViewActions{.cancelTrace = true, .clearImage = true}));
  EXPECT_EQ(m.state(), ViewState::Preview);
  EXPECT_FALSE(m.showsTrace());
}

TEST(ViewerState, FinishedImageStaysUntilYClearsIt) {
  ViewerStateMachine m;
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::TraceFinished), ViewActions{});
  EXPECT_EQ(m.state(), ViewState::Done);
  EXPECT_TRUE(m.showsTrace());
  EXPECT_EQ(m.handle(ViewEvent::KeyY), (ViewActions{.clearImage = true}));
  EXPECT_EQ(m.state(), ViewState::Preview);
}

TEST(ViewerState, EditDuringTraceRestartsItInRayTraceMode) {
  ViewerStateMachine m;
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::Edit),
            (ViewActions{.cancelTrace = true, .clearImage = true, .startTrace = true}));
  EXPECT_EQ(m.state(), ViewState::Tracing);
  m.handle(ViewEvent::TraceFinished);
  EXPECT_EQ(m.handle(ViewEvent::Edit), (ViewActions{.clearImage = true, .startTrace = true}));
  EXPECT_EQ(m.state(), ViewState::Tracing);
}

TEST(ViewerState, EditInPreviewNeedsNoTrace) {
  ViewerStateMachine m;
  EXPECT_EQ(m.handle(ViewEvent::Edit), ViewActions{});
  EXPECT_EQ(m.state(), ViewState::Preview);
}

TEST(ViewerState, CameraMoveLeavesRayTraceModeFromTracingAndDone) {
  ViewerStateMachine m;
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::CameraMoved),
            (ViewActions{.cancelTrace = true, .clearImage = true}));
  EXPECT_EQ(m.state(), ViewState::Preview);
  m.handle(ViewEvent::KeyX);
  m.handle(ViewEvent::TraceFinished);
  EXPECT_EQ(m.handle(ViewEvent::CameraMoved), (ViewActions{.clearImage = true}));
  EXPECT_EQ(m.state(), ViewState::Preview);
}

TEST(ViewerState, CloseDuringTraceCancelsItAndQuits) {
  ViewerStateMachine m;
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::Close), (ViewActions{.cancelTrace = true, .quit = true}));
  EXPECT_EQ(m.state(), ViewState::Closed);
  // Nothing may start a trace while the window shuts down.
  for (ViewEvent e : {ViewEvent::KeyX, ViewEvent::Edit, ViewEvent::Close})
    EXPECT_EQ(m.handle(e), ViewActions{}) << toString(e);
}

TEST(ViewerState, XWhileTracingDoesNotStartASecondTrace) {
  ViewerStateMachine m;
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::KeyX), ViewActions{});
  EXPECT_EQ(m.state(), ViewState::Tracing);
}

// Drives the machine as the application does (TraceFinished only arrives while a trace runs) and
// checks, after every event, that at most one trace runs, that cancels only hit a running trace,
// that the window shows a trace image exactly when one exists, and that quit comes once.
TEST(ViewerState, RandomEventSequencesKeepOneTraceAndConsistentImage) {
  std::mt19937 rng(20260412);
  const ViewEvent all[] = {ViewEvent::KeyX,        ViewEvent::KeyY,          ViewEvent::Edit,
                           ViewEvent::CameraMoved, ViewEvent::TraceFinished, ViewEvent::Close};
  for (int sequence = 0; sequence < 2000; ++sequence) {
    ViewerStateMachine m;
    bool running = false, image = false;
    int quits = 0;
    std::vector<ViewEvent> events;
    for (int step = 0; step < 25; ++step) {
      ViewEvent e = all[std::uniform_int_distribution<int>(0, 5)(rng)];
      if (e == ViewEvent::TraceFinished && !running) continue;
      events.push_back(e);
      const ViewActions a = m.handle(e);
      if (e == ViewEvent::TraceFinished) running = false;
      ASSERT_FALSE(a.cancelTrace && !running) << describe(events);
      if (a.cancelTrace) running = false;
      if (a.clearImage) image = false;
      ASSERT_FALSE(a.startTrace && running) << describe(events);
      if (a.startTrace) running = image = true;
      quits += a.quit;
      if (m.state() == ViewState::Closed) {
        ASSERT_FALSE(running) << describe(events);
      } else {
        ASSERT_EQ(m.showsTrace(), image) << describe(events);
        ASSERT_EQ(m.state() == ViewState::Tracing, running) << describe(events);
      }
    }
    ASSERT_LE(quits, 1) << describe(events);
    ASSERT_EQ(quits == 1, m.state() == ViewState::Closed) << describe(events);
  }
}

TEST(ViewerState, LiveModeStaysRayTracedWhileTheViewChanges) {
  ViewerStateMachine m;
  m.handle(ViewEvent::LiveOn);
  EXPECT_EQ(m.handle(ViewEvent::KeyX), (ViewActions{.startTrace = true}));
  EXPECT_EQ(m.state(), ViewState::Live);
  EXPECT_EQ(m.handle(ViewEvent::CameraMoved), (ViewActions{.liveMoved = true}));
  EXPECT_EQ(m.handle(ViewEvent::Edit), (ViewActions{.liveMoved = true}));
  EXPECT_EQ(m.state(), ViewState::Live);
  EXPECT_TRUE(m.showsTrace());
  EXPECT_EQ(m.handle(ViewEvent::KeyX), (ViewActions{.cancelTrace = true, .startTrace = true}));
  EXPECT_EQ(m.handle(ViewEvent::KeyY), (ViewActions{.cancelTrace = true, .clearImage = true}));
  EXPECT_EQ(m.state(), ViewState::Preview);
}

TEST(ViewerState, LiveOffInLiveModeTracesOnceAsBefore) {
  ViewerStateMachine m;
  m.handle(ViewEvent::LiveOn);
  m.handle(ViewEvent::KeyX);
  EXPECT_EQ(m.handle(ViewEvent::LiveOff),
            (ViewActions{.cancelTrace = true, .clearImage = true, .startTrace = true}));
  EXPECT_EQ(m.state(), ViewState::Tracing);
  EXPECT_EQ(m.handle(ViewEvent::CameraMoved),
            (ViewActions{.cancelTrace = true, .clearImage = true}));
}

// Random sequences with the live toggle: Live is entered only while live is on, shows a trace
// image, never leaves a job running after y or close, and quit comes once.
TEST(ViewerState, RandomSequencesWithLiveModeStayConsistent) {
  std::mt19937 rng(20261222);
  const ViewEvent all[] = {ViewEvent::KeyX,          ViewEvent::KeyY,   ViewEvent::Edit,
                           ViewEvent::CameraMoved,   ViewEvent::Close,  ViewEvent::LiveOn,
                           ViewEvent::TraceFinished, ViewEvent::LiveOff};
  for (int sequence = 0; sequence < 2000; ++sequence) {
    ViewerStateMachine m;
    bool live = false, running = false;
    int quits = 0;
    std::vector<ViewEvent> events;
    for (int step = 0; step < 30; ++step) {
      const ViewEvent e = all[std::uniform_int_distribution<int>(0, 7)(rng)];
      if (e == ViewEvent::TraceFinished && m.state() != ViewState::Tracing) continue;
      events.push_back(e);
      if (m.state() != ViewState::Closed && e == ViewEvent::LiveOn) live = true;
      if (m.state() != ViewState::Closed && e == ViewEvent::LiveOff) live = false;
      const ViewActions a = m.handle(e);
      if (e == ViewEvent::TraceFinished) running = false;
      if (a.cancelTrace) running = false;
      ASSERT_FALSE(a.startTrace && running) << describe(events);
      if (a.startTrace) running = true;
      ASSERT_FALSE(a.liveMoved && m.state() != ViewState::Live) << describe(events);
      quits += a.quit;
      ASSERT_EQ(m.live(), live) << describe(events);
      if (m.state() == ViewState::Live) {
        ASSERT_TRUE(live) << describe(events);
        ASSERT_TRUE(m.showsTrace()) << describe(events);
        ASSERT_TRUE(running) << describe(events);
      }
      if (m.state() == ViewState::Preview || m.state() == ViewState::Closed) {
        ASSERT_FALSE(running) << describe(events);
      }
    }
    ASSERT_LE(quits, 1) << describe(events);
  }
}

}  // namespace
}  // namespace kdtrace::ui
