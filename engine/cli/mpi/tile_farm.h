// The MPI tile farm of kdtrace-mpi: rank 0 hands out bands of whole tile rows on request, in the
// order asked ("self-scheduling", Tang & Yew 1986), so fast ranks take more; a thread on rank 0
// renders bands too while its main thread serves. A pixel's samples depend only on (seed, pixel,
// sample index), so the assembled image equals a single-process render bit for bit.
#pragma once

#include <mpi.h>

#include "kdtrace/render.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"

namespace kdtrace::cli {

struct FarmResult {
  Image image;     ///< rank 0 only: the whole image; empty on the other ranks
  RayCounts rays;  ///< rank 0: all ranks' rays; elsewhere this rank's
  double seconds = 0.0;
  int units = 0;  ///< bands the image was split into
};

/// Number of tile rows in each band: about 8 bands per rank (a balance between load balance and
/// the per-band cost of render()'s full-size buffer), at least one tile row.
int tileRowsPerBand(int tileRows, int ranks);

/// Collective over `comm`: every rank calls it with the same settings (width and height resolved)
/// after loading the same scene. Any exception on any rank aborts the job with exit code 2 (bad
/// input) or 1, rather than leaving the others waiting.
FarmResult renderFarm(const Scene& scene, const SceneGeometry& geometry,
                      const RenderSettings& settings, MPI_Comm comm);

}  // namespace kdtrace::cli
