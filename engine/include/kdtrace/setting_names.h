// The names by which users pick render settings on a command line: one table for `kdtrace`,
// `kdtrace-mpi` and `kdtrace-view`, so that they accept the same words.
#pragma once

#include <map>
#include <string>

#include "kdtrace/render.h"

namespace kdtrace {

inline const std::map<std::string, AaPattern>& aaPatternNames() {
  static const std::map<std::string, AaPattern> names{{"grid", AaPattern::Grid},
                                                      {"jitter", AaPattern::Jitter},
                                                      {"random", AaPattern::Random},
                                                      {"sobol", AaPattern::LowDiscrepancy},
                                                      {"adaptive", AaPattern::Adaptive}};
  return names;
}

inline const std::map<std::string, PixelFilter>& pixelFilterNames() {
  static const std::map<std::string, PixelFilter> names{{"box", PixelFilter::Box},
                                                        {"tent", PixelFilter::Tent}};
  return names;
}

inline const std::map<std::string, Integrator>& integratorNames() {
  static const std::map<std::string, Integrator> names{{"wavefront", Integrator::Wavefront},
                                                       {"recursive", Integrator::Recursive}};
  return names;
}

/// The name integratorNames() gives `integrator`.
inline std::string integratorName(Integrator integrator) {
  for (const auto& [name, value] : integratorNames())
    if (value == integrator) return name;
  return "unknown";
}

}  // namespace kdtrace
