// One ray trace of the viewer on a background thread. The GL thread polls it each frame for the
// tiles that finished since the last poll (a mutex-guarded queue, since tiles finish on the
// renderer's worker threads) and for its progress; it never touches GL itself.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace::ui {

/// A finished tile, as the packed sRGB pixels both renderers show (kdtrace::packRgba8), row by
/// row from the rectangle's top row.
struct FinishedTile {
  TileRect rect;
  std::vector<std::uint32_t> rgba;
};

struct TraceProgress {
  int tilesDone = 0;
  int tilesTotal = 0;
  std::uint64_t rays = 0;
  double seconds = 0.0;  ///< since the job started
  double mraysPerSecond() const { return seconds > 0.0 ? double(rays) / seconds * 1e-6 : 0.0; }
  /// Seconds left at the rate so far; negative while nothing is known yet.
  double etaSeconds() const {
    return tilesDone > 0 ? seconds * double(tilesTotal - tilesDone) / tilesDone : -1.0;
  }
};

class TraceJob {
 public:
  /// Starts tracing at once. `scene` and `geometry` must outlive the job and stay unchanged while
  /// it runs (the viewer applies panel edits to them only between jobs).
  TraceJob(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings);
  /// Cancels and joins: a job may be dropped at any moment, e.g. when the window closes.
  ~TraceJob();
  TraceJob(const TraceJob&) = delete;
  TraceJob& operator=(const TraceJob&) = delete;

  /// Asks the renderer to stop after its current tiles and waits for the thread.
  void cancel();
  /// The thread has ended: completed, cancelled or failed.
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  /// Finished and not cancelled, with no error: result() holds the whole image.
  bool completed() const;
  /// The tiles finished since the previous call, in completion order.
  std::vector<FinishedTile> takeTiles();
  TraceProgress progress() const;
  /// The render's result once finished() (and not cancelled); null before.
  const RenderResult* result() const;
  /// The renderer's exception message, if it threw.
  std::string error() const;

 private:
  void run(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings);
  void onTileDone(const TileRect& rect);
  void onProgress(int done, int total, std::uint64_t rays);

  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  Image target_;  ///< the renderer writes here when it honours RenderControl::target

  mutable std::mutex mutex_;  // guards everything below
  std::vector<FinishedTile> tiles_;
  TraceProgress progress_;
  std::optional<RenderResult> result_;
  std::string error_;

  std::thread thread_;  // last: it starts after every member above exists
};

}  // namespace kdtrace::ui
