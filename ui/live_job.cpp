#include "live_job.h"

#include <algorithm>
#include <exception>
#include <utility>

#include "kdtrace/image_io.h"
#include "kdtrace/progressive.h"

namespace kdtrace::ui {

std::vector<std::uint32_t> scaleUpNearest(const Image& image, int divisor, int width, int height) {
  std::vector<std::uint32_t> out(std::size_t(width) * std::size_t(height));
  std::vector<std::uint32_t> row(std::size_t(image.width));
  for (int y = 0; y < height; ++y) {
    const int sy = std::min(y / divisor, image.height - 1);
    if (y % divisor == 0 || y == 0)
      for (int x = 0; x < image.width; ++x) row[std::size_t(x)] = packRgba8(image.at(x, sy));
    std::uint32_t* dst = out.data() + std::size_t(y) * std::size_t(width);
    for (int x = 0; x < width; ++x)
      dst[x] = row[std::size_t(std::min(x / divisor, image.width - 1))];
  }
  return out;
}

LiveJob::LiveJob(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings,
                 LiveTask task)
    : task_(task),
      thread_([this, &scene, &geometry, settings] { run(scene, geometry, settings); }) {}

LiveJob::~LiveJob() {
  cancel();
}

void LiveJob::cancel() {
  cancel_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

void LiveJob::run(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings) {
  try {
    if (task_.kind == LiveTaskKind::Frame)
      frame(scene, geometry, settings);
    else
      refine(scene, geometry, settings);
  } catch (const std::exception& e) {
    const std::lock_guard lock(mutex_);
    error_ = e.what();
    completed_ = false;
  }
  finished_.store(true, std::memory_order_release);
}

void LiveJob::frame(const Scene& scene, const SceneGeometry& geometry,
                    const RenderSettings& settings) {
  if (traceCentres(scene, geometry, settings, std::max(task_.divisor, 1))) completed_ = true;
}

bool LiveJob::traceCentres(const Scene& scene, const SceneGeometry& geometry,
                           RenderSettings settings, int d) {
  const int width = settings.width, height = settings.height;
  settings.width = (width + d - 1) / d;
  settings.height = (height + d - 1) / d;
  settings.spp = 1;  // one sample: the pixel centre, whatever the pattern
  settings.aa = AaPattern::Grid;
  RenderControl control;
  control.cancel = &cancel_;
  const RenderResult r = render(scene, geometry, settings, control);
  if (r.cancelled) return false;
  publish({width, height, scaleUpNearest(r.image, d, width, height), d, 1, r.seconds, r.rays});
  return true;
}

void LiveJob::refine(const Scene& scene, const SceneGeometry& geometry,
                     const RenderSettings& settings) {
  // Adaptive sampling's first pass traces min(spp, 4) samples of every pixel at once
  // (kdtrace/progressive.h): a full-resolution image of the pixel centres is shown first, within
  // a 1-spp frame's time, and the passes replace it. The passes' buffers (tens of MiB) are made
  // only after it, so that a move during it, the common case, allocates none of them.
  if (settings.aa == AaPattern::Adaptive && settings.spp > 1 &&
      !traceCentres(scene, geometry, settings, 1))
    return;
  ProgressiveRender progressive(scene, geometry, settings);
  RenderControl control;
  control.cancel = &cancel_;
  while (!progressive.finished()) {
    const PassResult pass = progressive.pass(1, control);
    if (pass.cancelled) return;
    publish({settings.width, settings.height,
             scaleUpNearest(progressive.image(), 1, settings.width, settings.height), 1,
             pass.samplesAfter, pass.seconds, pass.rays});
  }
  completed_ = true;
}

void LiveJob::publish(LiveImage image) {
  const std::lock_guard lock(mutex_);
  latest_ = std::move(image);
}

bool LiveJob::completed() const {
  return finished() && completed_;
}

std::optional<LiveImage> LiveJob::takeImage() {
  const std::lock_guard lock(mutex_);
  return std::exchange(latest_, std::nullopt);
}

std::string LiveJob::error() const {
  const std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace kdtrace::ui
