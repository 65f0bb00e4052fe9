#include "scene_options.h"

#include "kdtrace/setting_names.h"

#include <map>
#include <string>

namespace kdtrace::cli {

void addRenderSettingsOptions(CLI::App& cmd, RenderSettings& s) {
  cmd.add_option("--spp", s.spp, "Primary samples per pixel")->capture_default_str();
  cmd.add_option("--aa", s.aa,
                 "Anti-aliasing pattern: grid, jitter, random, sobol (Owen-scrambled Sobol) or "
                 "adaptive (4 Sobol samples, up to --spp where they disagree)")
      ->transform(CLI::CheckedTransformer(aaPatternNames(), CLI::ignore_case))
      ->default_str("jitter");
  cmd.add_option("--aa-threshold", s.aaThreshold,
                 "Adaptive: per-channel contrast (max-min)/(max+min) above which a pixel gets "
                 "the full --spp")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  cmd.add_option("--filter", s.filter,
                 "Pixel filter: box (the pixel) or tent (radius one pixel, by warping the samples)")
      ->transform(CLI::CheckedTransformer(pixelFilterNames(), CLI::ignore_case))
      ->default_str("box");
  cmd.add_option("--depth", s.maxDepth, "Maximum reflection/refraction depth")
      ->capture_default_str();
  cmd.add_option("--threads", s.threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  // 0 in RenderSettings means "the camera's"; on the command line a size must be given for real.
  cmd.add_option("--width", s.width, "Image width (default: the scene camera's)")
      ->check(CLI::Range(1, kMaxImageSide));
  cmd.add_option("--height", s.height, "Image height (default: the scene camera's)")
      ->check(CLI::Range(1, kMaxImageSide));
  cmd.add_option("--seed", s.seed, "Seed of the per-pixel sample sequences")->capture_default_str();
  // Checked by render(), which names the option: CLI11's range check lets NaN through.
  cmd.add_option("--min-weight", s.minWeight,
                 "Skip reflection/refraction rays whose path weight (product of k_r, k_t) is below "
                 "this in every channel, in [0, 1]; 0 is exact")
      ->capture_default_str();
  cmd.add_option(
         "--integrator", s.integrator,
         "How rays are traced: wavefront (generation by generation, in batches through the "
         "accelerator's streams and packets) or recursive (depth first, one ray at a time); "
         "the same image either way")
      ->transform(CLI::CheckedTransformer(integratorNames(), CLI::ignore_case))
      ->default_str(integratorName(RenderSettings{}.integrator));
}

GivenSettings givenSettings(const CLI::App& cmd) {
  return {cmd.count("--spp") > 0, cmd.count("--aa") > 0, cmd.count("--aa-threshold") > 0,
          cmd.count("--depth") > 0};
}

void addAcceleratorOptions(CLI::App& cmd, AcceleratorChoice& c) {
  const std::map<std::string, AcceleratorKind> kinds{{"kdtree", AcceleratorKind::KdTree},
                                                     {"brute", AcceleratorKind::BruteForce},
                                                     {"embree", AcceleratorKind::Embree}};
  const std::map<std::string, kdt::TriangleTest> tests{
      {"watertight", kdt::TriangleTest::Watertight}, {"moller", kdt::TriangleTest::MollerTrumbore}};
  cmd.add_option("--accel", c.kind,
                 "Accelerator: kdtree, brute or embree (Embree 3, where this build has it)")
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case))
      ->default_str("kdtree");
  cmd.add_option("--triangle-test", c.test, "Ray/triangle test: watertight or moller")
      ->transform(CLI::CheckedTransformer(tests, CLI::ignore_case))
      ->default_str("watertight");
}

}  // namespace kdtrace::cli
