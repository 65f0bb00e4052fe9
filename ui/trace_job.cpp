#include "trace_job.h"

#include <exception>
#include <utility>

#include "kdtrace/image_io.h"

namespace kdtrace::ui {

TraceJob::TraceJob(const Scene& scene, const SceneGeometry& geometry,
                   const RenderSettings& settings)
    : thread_([this, &scene, &geometry, settings] { run(scene, geometry, settings); }) {}

TraceJob::~TraceJob() {
  cancel();
}

void TraceJob::cancel() {
  cancel_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

void TraceJob::run(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings) {
  RenderControl control;
  control.cancel = &cancel_;
  control.target = &target_;
  control.tileDone = [this](const TileRect& rect) { onTileDone(rect); };
  control.progress = [this](int done, int total, std::uint64_t rays) {
    onProgress(done, total, rays);
  };
  try {
    RenderResult result = render(scene, geometry, settings, control);
    const std::lock_guard lock(mutex_);
    progress_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    progress_.rays = result.rays.total();
    if (!result.cancelled) progress_.tilesDone = progress_.tilesTotal;
    result_ = std::move(result);
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    error_ = e.what();
  }
  finished_.store(true, std::memory_order_release);
}

void TraceJob::onTileDone(const TileRect& rect) {
  // A renderer that ignores RenderControl::target leaves it empty: then the image appears only
  // when the render returns.
  if (target_.width <= 0 || rect.x1 > target_.width || rect.y1 > target_.height) return;
  FinishedTile tile{rect, {}};
  tile.rgba.reserve(std::size_t(rect.x1 - rect.x0) * std::size_t(rect.y1 - rect.y0));
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) tile.rgba.push_back(packRgba8(target_.at(x, y)));
  const std::lock_guard lock(mutex_);
  tiles_.push_back(std::move(tile));
}

void TraceJob::onProgress(int done, int total, std::uint64_t rays) {
  const std::lock_guard lock(mutex_);
  progress_.tilesDone = done;
  progress_.tilesTotal = total;
  progress_.rays = rays;
  progress_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
}

bool TraceJob::completed() const {
  if (!finished()) return false;
  const std::lock_guard lock(mutex_);
  return result_ && !result_->cancelled && error_.empty();
}

std::vector<FinishedTile> TraceJob::takeTiles() {
  const std::lock_guard lock(mutex_);
  return std::exchange(tiles_, {});
}

TraceProgress TraceJob::progress() const {
  const std::lock_guard lock(mutex_);
  TraceProgress p = progress_;
  if (!finished_.load(std::memory_order_acquire))
    p.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return p;
}

const RenderResult* TraceJob::result() const {
  if (!finished()) return nullptr;
  const std::lock_guard lock(mutex_);
  return result_ ? &*result_ : nullptr;
}

std::string TraceJob::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace kdtrace::ui
