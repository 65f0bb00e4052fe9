#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace kdtrace::cli {

Progress::Progress()
    : start_(Clock::now()), lastDraw_(start_), terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::update(int tilesDone, int tilesTotal, std::uint64_t raysSoFar) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = tilesTotal > 0 ? double(tilesDone) / tilesTotal : 1.0;
  const double mrays = elapsed > 0 ? double(raysSoFar) / elapsed * 1e-6 : 0.0;
  if (terminal_) {
    // Redrawing more often than ~20 Hz only costs time.
    if (tilesDone != tilesTotal && now - lastDraw_ < std::chrono::milliseconds(50)) return;
    lastDraw_ = now;
    draw(fraction, elapsed, mrays);
    return;
  }
  const int decile = static_cast<int>(fraction * 10.0);
  if (decile == lastDecile_) return;
  lastDecile_ = decile;
  draw(fraction, elapsed, mrays);
}

void Progress::draw(double fraction, double elapsed, double mrays) {
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    char bar[kWidth + 1];
    const int filled = static_cast<int>(fraction * kWidth);
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %5.1f%%  %.1fs elapsed  ETA %.1fs  %.2f Mrays/s ", bar,
                 fraction * 100.0, elapsed, eta, mrays);
  } else {
    std::fprintf(stderr, "render: %5.1f%%  %.1fs elapsed  ETA %.1fs  %.2f Mrays/s\n",
                 fraction * 100.0, elapsed, eta, mrays);
  }
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (terminal_ && drawn_) std::fputc('\n', stderr);
}

}  // namespace kdtrace::cli
