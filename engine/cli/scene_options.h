// Command-line options shared by the subcommands that trace rays.
#pragma once

#include <CLI/CLI.hpp>

#include "kdtrace/accelerator.h"
#include "kdtrace/render.h"
#include "kdtrace/render_hints.h"

namespace kdtrace::cli {

/// More threads than this is a typo, not a machine.
inline constexpr int kMaxThreads = 4096;

/// The largest image side the renderer accepts (render() checks the pixel count too).
inline constexpr int kMaxImageSide = 65536;

struct AcceleratorChoice {
  AcceleratorKind kind = AcceleratorKind::KdTree;
  kdt::TriangleTest test = kdt::TriangleTest::Watertight;

  AcceleratorOptions options(int threads) const { return {kind, test, threads}; }
};

/// --spp, --aa, --depth, --threads, --width, --height, --seed.
void addRenderSettingsOptions(CLI::App& cmd, RenderSettings& settings);
/// Which of the settings a scene may hint at `cmd`'s command line set (after parsing).
GivenSettings givenSettings(const CLI::App& cmd);
/// --accel, --triangle-test.
void addAcceleratorOptions(CLI::App& cmd, AcceleratorChoice& choice);

}  // namespace kdtrace::cli
