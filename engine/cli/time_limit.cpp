#include "time_limit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "kdtrace/error.h"
#include "kdtrace/progressive.h"

namespace kdtrace::cli {

void checkTimeLimit(double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw InputError("--time-limit",
                     "must be a positive number of seconds, got " + std::to_string(seconds));
}

namespace {

/// Samples for the next pass: as many as the time left holds at the rate so far, at most as many
/// again as are done (so that a misjudged pass loses at most half the work), at least one.
int nextPassSamples(double secondsLeft, double secondsPerSample, int done, int spp) {
  const double fit = secondsPerSample > 0.0 ? secondsLeft / secondsPerSample : double(spp);
  const int wanted = int(std::clamp(std::floor(fit), 1.0, double(std::max(done, 1))));
  return std::min(wanted, spp - done);
}

}  // namespace

TimedRender renderForTime(const Scene& scene, const SceneGeometry& geometry,
                          const RenderSettings& settings, double seconds,
                          const std::atomic<bool>* cancel) {
  using Clock = ProgressiveRender::Clock;
  ProgressiveRender progressive(scene, geometry, settings);
  const Clock::time_point start = Clock::now();
  const auto deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  RenderControl control;
  control.cancel = cancel;
  TimedRender out;
  int samples = 1;
  while (!progressive.finished()) {
    const bool firstPass = out.passes == 0;
    if (!firstPass && Clock::now() >= deadline) break;
    const PassResult pass =
        progressive.pass(samples, control, firstPass ? std::nullopt : std::optional(deadline));
    out.result.rays += pass.rays;
    if (pass.cancelled) {  // Ctrl-C, or the limit came while the pass ran: it is dropped
      out.result.cancelled = cancel && cancel->load();
      break;
    }
    ++out.passes;
    const double perSample = pass.seconds / double(pass.samplesAfter - pass.samplesBefore);
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    samples = nextPassSamples(left, perSample, pass.samplesAfter, progressive.spp());
  }
  out.samplesDone = progressive.samplesDone();
  out.result.image = progressive.image();
  out.result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace kdtrace::cli
