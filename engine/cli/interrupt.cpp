#include "interrupt.h"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <limits>

#include "kdtrace/scene_geometry.h"
#include "kdtree/geometry.h"

namespace kdtrace::cli {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be lock-free");

std::atomic<bool> interruptFlag{false};
std::atomic<bool> exitAtOnce{true};
struct sigaction previousAction {};

// What the handler unlinks on an abort: a folder and a file-name prefix, written before
// `cleanupArmed` is set and only read after seeing it set.
char cleanupFolder[4096];
char cleanupPrefix[512];
std::atomic<bool> cleanupArmed{false};

/// Unlinks the entries of cleanupFolder whose names start with cleanupPrefix, with raw system
/// calls only (open, getdents64, unlinkat and close are async-signal-safe; opendir is not).
void removeTemporaryFiles() {
  const int dir = ::open(cleanupFolder, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return;
  const std::size_t prefixLength = std::strlen(cleanupPrefix);
  alignas(8) char buffer[4096];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, dir, buffer, sizeof buffer);
    if (n <= 0) break;
    for (long offset = 0; offset < n;) {
      // struct linux_dirent64: u64 inode, s64 offset, u16 record length, u8 type, char name[].
      unsigned short length;
      std::memcpy(&length, buffer + offset + 16, sizeof length);
      const char* name = buffer + offset + 19;
      if (std::strncmp(name, cleanupPrefix, prefixLength) == 0) ::unlinkat(dir, name, 0);
      offset += length;
    }
  }
  ::close(dir);
}

extern "C" void onInterrupt(int) {
  if (!interruptFlag.exchange(true) && !exitAtOnce.load()) return;  // ask the renderer to stop
  if (cleanupArmed.load()) removeTemporaryFiles();
  static const char message[] = "\nkdtrace: interrupted\n";
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
  ::_exit(kInterruptedExitCode);
}

void copyBounded(char* to, std::size_t capacity, const std::string& from) {
  const std::size_t n = std::min(capacity - 1, from.size());
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

}  // namespace

InterruptScope::InterruptScope() {
  interruptFlag = false;
  exitAtOnce = true;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previousAction);
}

void InterruptScope::renderStarts() {
  exitAtOnce = false;
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previousAction, nullptr);
}

const std::atomic<bool>& InterruptScope::flag() const {
  return interruptFlag;
}

AbortCleanup::AbortCleanup(const std::filesystem::path& output) {
  const std::filesystem::path folder = output.parent_path().empty() ? "." : output.parent_path();
  copyBounded(cleanupFolder, sizeof cleanupFolder, folder.string());
  copyBounded(cleanupPrefix, sizeof cleanupPrefix,
              output.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-");
  cleanupArmed = true;
}

AbortCleanup::~AbortCleanup() {
  cleanupArmed = false;
}

void FinishedTiles::add(const TileRect& rect) {
  std::lock_guard lock(mutex_);
  tiles_.push_back(rect);
}

std::size_t FinishedTiles::count() const {
  std::lock_guard lock(mutex_);
  return tiles_.size();
}

void FinishedTiles::keepOnly(Image& image) const {
  std::lock_guard lock(mutex_);
  std::vector<bool> keep(image.rgb.size(), false);
  for (const TileRect& r : tiles_)
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) keep[std::size_t(y) * image.width + x] = true;
  const bool aovs = !image.depth.empty();
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) continue;
    image.rgb[i] = glm::vec3(0.0f);
    if (!aovs) continue;
    image.depth[i] = std::numeric_limits<float>::infinity();
    image.normal[i] = glm::vec3(0.0f);
    image.primId[i] = kdt::kNoHit;
    image.instanceId[i] = SurfaceHit::kNotInstanced;
  }
}

}  // namespace kdtrace::cli
