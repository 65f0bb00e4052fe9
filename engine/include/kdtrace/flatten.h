// A scene with its instances applied: every instance's meshes copied into world space, in instance
// order after the non-instanced meshes, so that triangle ids are the two-level tracer's
// (docs/instancing.md, "Triangle ids"). For comparisons (bench/instancing_study.cpp, tests): the
// copy costs the memory instancing saves.
#pragma once

#include "kdtrace/scene.h"

namespace kdtrace {

Scene flattenInstances(const Scene& scene);

}  // namespace kdtrace
