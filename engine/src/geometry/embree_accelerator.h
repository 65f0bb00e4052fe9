// Embree 3 behind the Accelerator interface, where the build found it (KDTRACE_HAVE_EMBREE).
#pragma once

#include <memory>
#include <vector>

#include "kdtrace/accelerator.h"

namespace kdtrace {

/// Whether this build has Embree (found by CMake's find_package(embree 3)).
bool embreeAvailable();

/// Builds Embree's BVH on `threads` threads (0: all cores). Throws InputError naming --accel when
/// this build has no Embree.
std::unique_ptr<Accelerator> makeEmbreeAccelerator(const std::vector<kdt::Triangle>& triangles,
                                                   int threads);

}  // namespace kdtrace
