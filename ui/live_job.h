// One live-mode task on a background thread: a low-resolution frame (render() at a fraction of the
// window's size, one sample, scaled up by nearest-neighbour pixel replication) or a full-resolution
// refinement (ProgressiveRender, one pass after another up to the settings' spp). Every image it
// completes is published as packed sRGB pixels of the window's size; the GL thread takes the
// newest one each frame, so a slow display never queues stale images.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "live_schedule.h"

namespace kdtrace::ui {

struct LiveImage {
  int width = 0, height = 0;        ///< the window's size (the pixels below)
  std::vector<std::uint32_t> rgba;  ///< kdtrace::packRgba8 of each pixel, row 0 at the top
  int divisor = 1;                  ///< traced at (width / divisor) x (height / divisor)
  int spp = 1;                      ///< samples per pixel in this image
  double traceSeconds = 0.0;        ///< the frame's (or pass's) tracing time
  RayCounts rays;                   ///< of that frame or pass
};

/// Pixel replication: each pixel of the low-resolution `image` becomes a divisor x divisor block
/// of the width x height result (the blocks on the right and bottom edges clipped).
std::vector<std::uint32_t> scaleUpNearest(const Image& image, int divisor, int width, int height);

class LiveJob {
 public:
  /// `settings.width/height` are the window's size. Starts at once; `scene` and `geometry` must
  /// outlive the job and stay unchanged while it runs.
  LiveJob(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings,
          LiveTask task);
  ~LiveJob();  ///< cancels and joins
  LiveJob(const LiveJob&) = delete;
  LiveJob& operator=(const LiveJob&) = delete;

  /// Stops within a row of pixels per worker and waits for the thread.
  void cancel();
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  /// Finished with every image traced (not cancelled, no error).
  bool completed() const;
  LiveTask task() const { return task_; }
  /// The newest image not taken yet, if any.
  std::optional<LiveImage> takeImage();
  std::string error() const;

 private:
  void run(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings);
  void frame(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings);
  /// One sample per pixel at its centre, at 1/d of the resolution per side, published scaled up;
  /// false when cancelled.
  bool traceCentres(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings,
                    int d);
  void refine(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings);
  void publish(LiveImage image);

  LiveTask task_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  bool completed_ = false;  ///< written by the job's thread before finished_

  mutable std::mutex mutex_;  // guards the two below
  std::optional<LiveImage> latest_;
  std::string error_;

  std::thread thread_;  // last: it starts after every member above exists
};

}  // namespace kdtrace::ui
