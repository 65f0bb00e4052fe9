// Ctrl-C during `kdtrace render`. The first SIGINT only sets a lock-free atomic flag (the one thing
// a signal handler may safely do besides a few system calls); the renderer polls it between rows
// and stops within a fraction of a second. A second SIGINT ends the process at once with
// _exit(130), after unlinking the half-written temporary image if a write is under way.
#pragma once

#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "kdtrace/render.h"

namespace kdtrace::cli {

/// 128 + SIGINT, what shells report for a process stopped by Ctrl-C.
inline constexpr int kInterruptedExitCode = 130;

/// Installs the SIGINT handler for its lifetime and restores the previous one afterwards.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// Until this is called, a first SIGINT ends the process at once too: while a scene loads
  /// nothing has been written, and loaders are not cancellable.
  void renderStarts();

  /// Set by the first SIGINT; pass it as RenderControl::cancel.
  const std::atomic<bool>& flag() const;
  bool interrupted() const { return flag().load(); }
};

/// While alive, an abort by a second SIGINT also removes the temporary files writeImage() makes
/// beside `output` ("<stem>.tmp-<pid>-<n><ext>", see image_io.cpp), so that no partial file stays.
class AbortCleanup {
 public:
  explicit AbortCleanup(const std::filesystem::path& output);
  ~AbortCleanup();
  AbortCleanup(const AbortCleanup&) = delete;
  AbortCleanup& operator=(const AbortCleanup&) = delete;
};

/// Records the tiles the renderer reports as finished (RenderControl::tileDone, called from worker
/// threads) so that an interrupted render can keep exactly those.
class FinishedTiles {
 public:
  void add(const TileRect& rect);
  /// Blacks out every pixel outside a finished tile (a cancelled tile may hold half its rows), and
  /// gives those pixels the AOVs of a miss.
  void keepOnly(Image& image) const;
  std::size_t count() const;

 private:
  mutable std::mutex mutex_;
  std::vector<TileRect> tiles_;
};

}  // namespace kdtrace::cli
