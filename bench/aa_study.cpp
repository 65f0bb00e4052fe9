// Speed against error of the anti-aliasing patterns and of RenderSettings::minWeight, and thread
// scaling, for bench/report.sh.
//
//   aa_study convergence SCENE OUT.csv [--width 128 --height 96 --ref-spp 1024 --max-spp 256
//                                       --repeats 3 --threads 0 --thresholds 0.02,0.1,0.2
//                                       --reference-image REF.png]
//   aa_study threads SCENE OUT.csv [--spp 1 --repeats 3 --max-threads 0]
//   aa_study minweight SCENE OUT.csv [--width 0 --height 0 --spp 4 --repeats 3 --threads 0
//                                     --weights 0.001,0.01,0.03,0.1,0.3]
//
// convergence renders a reference (jittered, --ref-spp, its own seed), then every pattern at
// 1, 2, 4, ... --max-spp with --repeats seeds: RMSE is the root of the mean squared error over the
// seeds (pixels and channels alike), time the fastest repeat, both wall-clock and CPU (the
// process's, all threads together: steadier than wall-clock when other jobs share the machine).
// Adaptive also runs at each threshold of --thresholds. threads renders SCENE at its camera's size
// on 1 ... --max-threads threads. minweight renders SCENE with RenderSettings::minWeight 0 (exact)
// and at each of --weights: time (fastest repeat), rays, and the error against the exact image, as
// RMSE of the linear values and as the largest difference of an 8-bit sRGB channel (the PNG's).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "kdtrace/render.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace::study {
namespace {

struct Args {
  std::string mode, scene, out;
  std::map<std::string, std::string> options;

  double number(const std::string& key, double fallback) const {
    const auto it = options.find(key);
    return it == options.end() ? fallback : std::stod(it->second);
  }
  std::vector<float> list(const std::string& key, const std::string& fallback) const {
    const auto it = options.find(key);
    std::stringstream in(it == options.end() ? fallback : it->second);
    std::vector<float> values;
    for (std::string item; std::getline(in, item, ',');) values.push_back(std::stof(item));
    return values;
  }
};

Args parse(int argc, char** argv) {
  if (argc < 4)
    throw InputError("aa_study", "usage: aa_study convergence|threads|minweight SCENE OUT.csv");
  Args a{argv[1], argv[2], argv[3], {}};
  for (int i = 4; i + 1 < argc; i += 2) a.options[argv[i]] = argv[i + 1];
  return a;
}

double squaredError(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgb[i][c]) - double(b.rgb[i][c]);
      sum += d * d;
    }
  return sum / double(3 * a.rgb.size());
}

const char* patternName(AaPattern p) {
  switch (p) {
    case AaPattern::Grid:
      return "grid";
    case AaPattern::Jitter:
      return "jitter";
    case AaPattern::Random:
      return "random";
    case AaPattern::LowDiscrepancy:
      return "sobol";
    case AaPattern::Adaptive:
      return "adaptive";
  }
  return "?";
}

struct Study {
  const Scene& scene;
  const SceneGeometry& geometry;
  RenderSettings base;
  const Image& reference;
  int repeats;
  std::ofstream& out;

  void measure(AaPattern pattern, int spp, float threshold) {
    RenderSettings s = base;
    s.aa = pattern;
    s.spp = spp;
    s.aaThreshold = threshold;
    double mse = 0.0, best = 1e30, bestCpu = 1e30;
    std::uint64_t primary = 0, total = 0;
    for (int r = 0; r < repeats; ++r) {
      s.seed = std::uint64_t(r + 1);
      const std::clock_t cpu0 = std::clock();  // the process's CPU time, all threads together
      const RenderResult result = render(scene, geometry, s);
      bestCpu = std::min(bestCpu, double(std::clock() - cpu0) / CLOCKS_PER_SEC);
      mse += squaredError(result.image, reference) / repeats;
      best = std::min(best, result.seconds);
      primary = result.rays.primary;
      total = result.rays.total();
    }
    const double pixels = double(reference.rgb.size());
    out << patternName(pattern) << ',' << spp << ',' << threshold << ',' << best << ',' << bestCpu
        << ',' << std::sqrt(mse) << ',' << double(primary) / pixels << ',' << total << '\n';
    std::fprintf(stderr,
                 "%-8s spp %4d thr %.3f: %.4f s (%.4f CPU s), RMSE %.5f, %.1f samples/pixel\n",
                 patternName(pattern), spp, threshold, best, bestCpu, std::sqrt(mse),
                 double(primary) / pixels);
  }
};

void convergence(const Args& a, const Scene& scene, const SceneGeometry& geometry) {
  RenderSettings base;
  base.width = int(a.number("--width", 128));
  base.height = int(a.number("--height", 96));
  base.threads = int(a.number("--threads", 0));
  RenderSettings ref = base;
  ref.aa = AaPattern::Jitter;
  ref.spp = int(a.number("--ref-spp", 1024));
  ref.seed = 1000003;  // independent of the studied renders' seeds 1, 2, ...
  const RenderResult reference = render(scene, geometry, ref);
  std::fprintf(stderr, "reference: %d spp jittered, %.2f s\n", ref.spp, reference.seconds);
  if (const auto png = a.options.find("--reference-image"); png != a.options.end())
    writeImage(png->second, reference.image);
  std::ofstream out(a.out);
  out << "pattern,spp,threshold,seconds,cpu_seconds,rmse,samples_per_pixel,rays\n";
  Study study{scene, geometry, base, reference.image, int(a.number("--repeats", 3)), out};
  const int maxSpp = int(a.number("--max-spp", 256));
  const float defaultThreshold = RenderSettings{}.aaThreshold;
  for (const AaPattern p : {AaPattern::Grid, AaPattern::Jitter, AaPattern::Random,
                            AaPattern::LowDiscrepancy, AaPattern::Adaptive})
    for (int spp = 1; spp <= maxSpp; spp *= 2) study.measure(p, spp, defaultThreshold);
  for (const float t : a.list("--thresholds", "0.02,0.1,0.2"))
    for (int spp = 4; spp <= maxSpp; spp *= 4) study.measure(AaPattern::Adaptive, spp, t);
}

void threads(const Args& a, const Scene& scene, const SceneGeometry& geometry) {
  RenderSettings s;
  s.spp = int(a.number("--spp", 1));
  const int repeats = int(a.number("--repeats", 3));
  int maxThreads = int(a.number("--max-threads", 0));
  if (maxThreads <= 0) maxThreads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::ofstream out(a.out);
  out << "threads,seconds,rays\n";
  for (int t = 1; t <= maxThreads; ++t) {
    s.threads = t;
    double best = 1e30;
    std::uint64_t rays = 0;
    for (int r = 0; r < repeats; ++r) {
      const RenderResult result = render(scene, geometry, s);
      best = std::min(best, result.seconds);
      rays = result.rays.total();
    }
    out << t << ',' << best << ',' << rays << '\n';
    std::fprintf(stderr, "%2d threads: %.3f s\n", t, best);
  }
}

/// The largest difference of one 8-bit channel between the images as PNGs.
int max8BitDifference(const Image& a, const Image& b) {
  int worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const std::uint32_t pa = packRgba8(a.rgb[i]), pb = packRgba8(b.rgb[i]);
    for (int shift = 0; shift < 24; shift += 8)
      worst = std::max(worst, std::abs(int((pa >> shift) & 0xffu) - int((pb >> shift) & 0xffu)));
  }
  return worst;
}

void minWeight(const Args& a, const Scene& scene, const SceneGeometry& geometry) {
  RenderSettings s;
  s.width = int(a.number("--width", 0));
  s.height = int(a.number("--height", 0));
  s.spp = int(a.number("--spp", 4));
  s.threads = int(a.number("--threads", 0));
  const int repeats = int(a.number("--repeats", 3));
  std::vector<float> weights = a.list("--weights", "0.001,0.01,0.03,0.1,0.3");
  weights.insert(weights.begin(), 0.0f);
  std::ofstream out(a.out);
  out << "min_weight,seconds,rays,secondary_rays,rmse,max_8bit_difference\n";
  Image exact;
  for (const float w : weights) {
    s.minWeight = w;
    double best = 1e30;
    RenderResult result;
    for (int r = 0; r < repeats; ++r) {
      result = render(scene, geometry, s);
      best = std::min(best, result.seconds);
    }
    if (w == 0.0f) exact = result.image;
    const double rmse = std::sqrt(squaredError(result.image, exact));
    const int worst = max8BitDifference(result.image, exact);
    const std::uint64_t secondary = result.rays.reflection + result.rays.refraction;
    out << w << ',' << best << ',' << result.rays.total() << ',' << secondary << ',' << rmse << ','
        << worst << '\n';
    std::fprintf(stderr, "min weight %.4f: %.3f s, %llu rays, RMSE %.6f, max 8-bit difference %d\n",
                 double(w), best, static_cast<unsigned long long>(result.rays.total()), rmse,
                 worst);
  }
}

}  // namespace
}  // namespace kdtrace::study

int main(int argc, char** argv) {
  try {
    const kdtrace::study::Args a = kdtrace::study::parse(argc, argv);
    const kdtrace::Scene scene = kdtrace::loadScene(a.scene);
    const kdtrace::SceneGeometry geometry(scene);
    if (a.mode == "convergence")
      kdtrace::study::convergence(a, scene, geometry);
    else if (a.mode == "threads")
      kdtrace::study::threads(a, scene, geometry);
    else if (a.mode == "minweight")
      kdtrace::study::minWeight(a, scene, geometry);
    else
      throw kdtrace::InputError("aa_study", "unknown mode '" + a.mode + "'");
  } catch (const std::exception& e) {
    std::cerr << "aa_study: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
