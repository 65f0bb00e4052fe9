#include "tile_farm.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "kdtrace/error.h"

namespace kdtrace::cli {
namespace {

constexpr int kTagResult = 1;  ///< worker -> 0: the band just finished (or none), and a request
constexpr int kTagWork = 2;    ///< 0 -> worker: the next band, or -1 when there is none

/// What precedes a band's pixels (linear float RGB, row by row) in a result message.
struct ResultHeader {
  std::int64_t unit;  ///< -1: no band, only a request
  std::uint64_t primary, shadow, reflection, refraction;
};

struct Bands {
  int width, height, tileSize, rowsPerBand, count;
  TileRect rect(int unit) const {
    const int span = rowsPerBand * tileSize;
    return {0, unit * span, width, std::min(height, (unit + 1) * span)};
  }
};

Bands bandsOf(const RenderSettings& s, int ranks) {
  const int tileRows = (s.height + s.tileSize - 1) / s.tileSize;
  const int rows = tileRowsPerBand(tileRows, ranks);
  return {s.width, s.height, s.tileSize, rows, (tileRows + rows - 1) / rows};
}

[[noreturn]] void abortJob(MPI_Comm comm, int rank, const std::exception& e) {
  const bool input = dynamic_cast<const InputError*>(&e) != nullptr;
  std::fprintf(stderr, "kdtrace-mpi: %s on rank %d: %s\n", input ? "error" : "internal error", rank,
               e.what());
  std::fflush(stderr);
  MPI_Abort(comm, input ? 2 : 1);
  std::abort();  // MPI_Abort does not return
}

RenderResult renderBand(const Scene& scene, const SceneGeometry& geometry, RenderSettings settings,
                        const TileRect& band) {
  settings.crop = band;
  return render(scene, geometry, settings);
}

// Pixels travel as raw bytes of packed float RGB, the layout of Image::rgb.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float));

std::size_t bandBytes(const Image& image, const TileRect& band) {
  return std::size_t(band.y1 - band.y0) * image.width * sizeof(glm::vec3);
}

/// The band's rows of a full-size image, appended to `out`.
void appendBand(const Image& from, const TileRect& band, std::vector<std::uint8_t>& out) {
  const std::size_t at = out.size();
  out.resize(at + bandBytes(from, band));
  std::memcpy(out.data() + at, from.rgb.data() + std::size_t(band.y0) * from.width,
              bandBytes(from, band));
}

void pasteBand(Image& image, const TileRect& band, const void* rgb) {
  std::memcpy(image.rgb.data() + std::size_t(band.y0) * image.width, rgb, bandBytes(image, band));
}

/// Ranks other than 0: ask, render, send back, until told there is no band left.
RayCounts workerLoop(const Scene& scene, const SceneGeometry& geometry,
                     const RenderSettings& settings, const Bands& bands, MPI_Comm comm) {
  RayCounts total;
  std::vector<std::uint8_t> message(sizeof(ResultHeader));
  ResultHeader header{-1, 0, 0, 0, 0};
  while (true) {
    std::memcpy(message.data(), &header, sizeof header);
    MPI_Send(message.data(), int(message.size()), MPI_BYTE, 0, kTagResult, comm);
    int unit = -1;
    MPI_Recv(&unit, 1, MPI_INT, 0, kTagWork, comm, MPI_STATUS_IGNORE);
    if (unit < 0) return total;
    const TileRect band = bands.rect(unit);
    const RenderResult r = renderBand(scene, geometry, settings, band);
    total += r.rays;
    header = {unit, r.rays.primary, r.rays.shadow, r.rays.reflection, r.rays.refraction};
    message.resize(sizeof header);
    appendBand(r.image, band, message);
  }
}

/// Rank 0's state shared by its serving main thread and its rendering thread.
struct Assembly {
  Image image;
  RayCounts rays;
  std::mutex raysMutex;
  std::atomic<int> next{0};
  std::atomic<bool> localFailed{false};
  std::exception_ptr localError;
};

void localLoop(const Scene& scene, const SceneGeometry& geometry, const RenderSettings& settings,
               const Bands& bands, Assembly& a) {
  try {
    for (int unit = a.next.fetch_add(1); unit < bands.count; unit = a.next.fetch_add(1)) {
      const TileRect band = bands.rect(unit);
      const RenderResult r = renderBand(scene, geometry, settings, band);
      // Bands are disjoint and the buffer is never resized: no lock is needed for the pixels.
      pasteBand(a.image, band, r.image.rgb.data() + std::size_t(band.y0) * r.image.width);
      const std::lock_guard lock(a.raysMutex);
      a.rays += r.rays;
    }
  } catch (...) {
    a.localError = std::current_exception();
    a.localFailed = true;
  }
}

/// Rank 0's main thread: answers requests until every other rank has been sent -1. Polls with
/// MPI_Iprobe and a short sleep, as a blocking probe would spin a core the renderer needs.
void serve(const Bands& bands, int ranks, Assembly& a, MPI_Comm comm) {
  int active = ranks - 1;
  std::vector<std::uint8_t> message;
  while (active > 0) {
    if (a.localFailed) std::rethrow_exception(a.localError);
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, comm, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    message.resize(std::size_t(bytes));
    MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagResult, comm,
             MPI_STATUS_IGNORE);
    ResultHeader h;
    if (message.size() < sizeof h) throw std::runtime_error("a result message without header");
    std::memcpy(&h, message.data(), sizeof h);
    if (h.unit >= bands.count) throw std::runtime_error("a result for an unknown band");
    if (h.unit >= 0) {
      const TileRect band = bands.rect(int(h.unit));
      if (message.size() != sizeof h + bandBytes(a.image, band))
        throw std::runtime_error("rank " + std::to_string(status.MPI_SOURCE) +
                                 " sent a band of the wrong size");
      pasteBand(a.image, band, message.data() + sizeof h);
      const std::lock_guard lock(a.raysMutex);
      a.rays += RayCounts{h.primary, h.shadow, h.reflection, h.refraction, {}};
    }
    int unit = a.next.fetch_add(1);
    if (unit >= bands.count) unit = -1, --active;
    MPI_Send(&unit, 1, MPI_INT, status.MPI_SOURCE, kTagWork, comm);
  }
}

}  // namespace

int tileRowsPerBand(int tileRows, int ranks) {
  return std::max(1, tileRows / (8 * ranks));
}

FarmResult renderFarm(const Scene& scene, const SceneGeometry& geometry,
                      const RenderSettings& settings, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const Bands bands = bandsOf(settings, ranks);
  const auto start = std::chrono::steady_clock::now();
  FarmResult result;
  result.units = bands.count;
  try {
    if (rank != 0) {
      result.rays = workerLoop(scene, geometry, settings, bands, comm);
    } else {
      Assembly a;
      a.image.width = settings.width;
      a.image.height = settings.height;
      a.image.rgb.assign(std::size_t(settings.width) * settings.height, glm::vec3(0.0f));
      std::thread local([&] { localLoop(scene, geometry, settings, bands, a); });
      try {
        serve(bands, ranks, a, comm);
      } catch (...) {
        local.detach();  // MPI_Abort below ends the process, thread included
        throw;
      }
      local.join();
      if (a.localFailed) std::rethrow_exception(a.localError);
      result.image = std::move(a.image);
      result.rays = a.rays;
    }
  } catch (const std::exception& e) {
    abortJob(comm, rank, e);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace kdtrace::cli
