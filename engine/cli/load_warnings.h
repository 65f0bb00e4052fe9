// The loaders' warnings, printed once per load in one form: "kdtrace: warning: FILE: what".
#pragma once

#include "kdtrace/scene.h"

namespace kdtrace::cli {

/// Prints each of the scene's load warnings to stderr.
void printLoadWarnings(const Scene& scene);

}  // namespace kdtrace::cli
