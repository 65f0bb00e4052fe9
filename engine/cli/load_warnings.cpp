#include "load_warnings.h"

#include <cstdio>

namespace kdtrace::cli {

void printLoadWarnings(const Scene& scene) {
  for (const std::string& w : scene.loadStats.warnings)
    std::fprintf(stderr, "kdtrace: warning: %s\n", w.c_str());
}

}  // namespace kdtrace::cli
