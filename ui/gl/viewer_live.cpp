// The viewer's live mode: one LiveJob at a time, chosen by the LiveSchedule (live_schedule.h), and
// each image it completes uploaded once and logged (--frame-log).
#include <algorithm>
#include <cstdio>

#include "gl/viewer_app.h"

namespace kdtrace::ui {
namespace {

constexpr std::size_t kFpsWindow = 20;  ///< displayed images the fps figure averages over

}  // namespace

void ViewerApp::dropLive() {
  if (!live_) return;
  live_.reset();  // cancels and joins: a row of pixels per worker at most
  schedule_.taskDropped();
}

void ViewerApp::startLiveTask() {
  const LiveTask task = schedule_.start();
  if (task.kind == LiveTaskKind::None) return;
  applyParamsToScene();
  RenderSettings settings = options_.settings;
  settings.width = compositor_.width();
  settings.height = compositor_.height();
  live_ = std::make_unique<LiveJob>(scene_, geometry_, settings, task);
}

void ViewerApp::showLiveImage(const LiveImage& image) {
  // An image of the size before a resize is dropped: the resize restarted the frames.
  if (image.width != compositor_.width() || image.height != compositor_.height()) return;
  compositor_.uploadWhole(image.rgba);
  liveShown_ = true;
  requestRedraw();
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  shownAt_.push_back(now);
  while (shownAt_.size() > kFpsWindow) shownAt_.pop_front();
  LiveStats stats;
  stats.frameMs = image.traceSeconds * 1e3;
  stats.fps = shownAt_.size() > 1
                  ? double(shownAt_.size() - 1) / (shownAt_.back() - shownAt_.front())
                  : 0.0;
  stats.divisor = image.divisor;
  stats.spp = image.spp;
  stats.mraysPerSecond =
      image.traceSeconds > 0 ? double(image.rays.total()) / image.traceSeconds * 1e-6 : 0.0;
  stats.phase = std::string(toString(schedule_.phase()));
  panel_.live = stats;
  if (frameLog_) {
    std::fprintf(frameLog_, "%.4f\t1/%d\t%d\t%.2f\n", now, image.divisor, image.spp,
                 image.traceSeconds * 1e3);
    std::fflush(frameLog_);
  }
}

void ViewerApp::pollLive() {
  if (machine_.state() != ViewState::Live) return;
  if (live_ && schedule_.cancelNow()) dropLive();
  if (live_) {
    if (std::optional<LiveImage> image = live_->takeImage()) showLiveImage(*image);
    if (!live_->finished()) return;
    if (live_->completed()) {
      const bool refined = live_->task().kind == LiveTaskKind::Refine;
      const double seconds = panel_.live ? panel_.live->frameMs * 1e-3 : 0.0;
      live_.reset();
      if (refined) {
        schedule_.refineDone();
        screenshotDue_ = !options_.screenshotOnTraceDone.empty();
      } else {
        schedule_.frameDone(seconds);
      }
      if (panel_.live) panel_.live->phase = std::string(toString(schedule_.phase()));
    } else {
      const std::string error = live_->error();
      dropLive();
      if (!error.empty()) {
        std::fprintf(stderr, "kdtrace-view: trace failed: %s\n", error.c_str());
        panel_.message = "trace failed: " + error;
        dispatch(ViewEvent::KeyY);
        return;
      }
    }
  }
  startLiveTask();
}

}  // namespace kdtrace::ui
