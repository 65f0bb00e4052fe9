// The anti-aliasing patterns and the counter-based RNG behind them.
#include "render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace kdtrace {
namespace {

TEST(Sampler, StrataLayoutIsTheFactorPairNearestASquare) {
  const std::pair<int, int> expected[] = {{1, 1}, {2, 1}, {3, 1}, {2, 2}, {5, 1},
                                          {3, 2}, {7, 1}, {4, 2}, {3, 3}, {5, 2}};
  for (int spp = 1; spp <= 10; ++spp) {
    const StrataLayout l = strataLayout(spp);
    EXPECT_EQ(l.cols * l.rows, spp);
    EXPECT_EQ(std::pair(l.cols, l.rows), expected[spp - 1]) << "spp " << spp;
  }
  EXPECT_EQ(strataLayout(16).cols, 4);
  EXPECT_EQ(strataLayout(65536).cols, 256);
}

TEST(Sampler, JitterSamplesFallOnePerStratum) {
  for (const int spp : {4, 6, 9, 16, 7}) {
    const StrataLayout l = strataLayout(spp);
    for (int px = 0; px < 20; ++px) {
      std::set<int> strata;
      for (int s = 0; s < spp; ++s) {
        const glm::vec2 p = pixelSample(AaPattern::Jitter, spp, 42, px, 3 * px + 1, s);
        ASSERT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)
            << "spp " << spp << " sample " << s << " at " << p.x << "," << p.y;
        strata.insert(int(p.y * l.rows) * l.cols + int(p.x * l.cols));
      }
      EXPECT_EQ(int(strata.size()), spp) << "spp " << spp << " pixel " << px;
    }
  }
}

TEST(Sampler, GridSamplesAreStratumCentresAndOneSampleIsThePixelCentre) {
  EXPECT_EQ(pixelSample(AaPattern::Grid, 4, 0, 0, 0, 0), glm::vec2(0.25f, 0.25f));
  EXPECT_EQ(pixelSample(AaPattern::Grid, 4, 0, 5, 5, 3), glm::vec2(0.75f, 0.75f));
  EXPECT_EQ(pixelSample(AaPattern::Grid, 2, 0, 5, 5, 1), glm::vec2(0.75f, 0.5f));
  for (const AaPattern p : {AaPattern::Grid, AaPattern::Jitter, AaPattern::Random})
    EXPECT_EQ(pixelSample(p, 1, 77, 3, 4, 0), glm::vec2(0.5f, 0.5f));
}

TEST(Sampler, RandomNumbersDependOnlyOnTheirCounter) {
  // The same counter in any order gives the same number; each counter word matters.
  std::vector<float> forward, backward;
  for (std::uint32_t s = 0; s < 64; ++s) forward.push_back(counterUniform(9, 10, 11, s, 0));
  for (std::uint32_t s = 64; s-- > 0;)
    backward.insert(backward.begin(), counterUniform(9, 10, 11, s, 0));
  EXPECT_EQ(forward, backward);
  const float base = counterUniform(1, 2, 3, 4, 5);
  EXPECT_EQ(base, counterUniform(1, 2, 3, 4, 5));
  EXPECT_NE(base, counterUniform(2, 2, 3, 4, 5));
  EXPECT_NE(base, counterUniform(1, 3, 3, 4, 5));
  EXPECT_NE(base, counterUniform(1, 2, 4, 4, 5));
  EXPECT_NE(base, counterUniform(1, 2, 3, 5, 5));
  EXPECT_NE(base, counterUniform(1, 2, 3, 4, 6));
  EXPECT_NE(counterUniform(0, 1, 0, 0, 0), counterUniform(0, 0, 1, 0, 0));  // x and y not mixed up
}

TEST(Sampler, RandomNumbersAreRoughlyUniform) {
  // 16 bins over 64k draws: each bin within 5% of its expected 4096.
  int bins[16] = {};
  for (std::uint32_t i = 0; i < 65536; ++i) {
    const float u = counterUniform(5, i % 256, i / 256, 0, 0);
    ASSERT_TRUE(u >= 0.0f && u < 1.0f) << u;
    ++bins[int(u * 16)];
  }
  for (int b = 0; b < 16; ++b) EXPECT_NEAR(bins[b], 4096, 205) << "bin " << b;
}

/// Cell of point p in the 2^a × 2^b grid of elementary intervals.
int cellOf(glm::vec2 p, int a, int b) {
  return int(p.y * float(1 << b)) * (1 << a) + int(p.x * float(1 << a));
}

TEST(Sampler, SobolPointsFillEveryElementaryIntervalOnce) {
  // The first 2^k scrambled Sobol points of any pixel form a (0,k,2)-net: each 2^a × 2^(k-a) grid
  // has exactly one point per cell.
  for (const std::uint64_t seed : {0ull, 7ull, 123456789ull})
    for (int px = 0; px < 6; ++px)
      for (int k = 0; k <= 8; ++k)
        for (int a = 0; a <= k; ++a) {
          std::set<int> cells;
          for (int s = 0; s < (1 << k); ++s) {
            const glm::vec2 p = pixelSample(AaPattern::LowDiscrepancy, 256, seed, px, 2 * px, s);
            ASSERT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)
                << "sample " << s << " at " << p.x << "," << p.y;
            cells.insert(cellOf(p, a, k - a));
          }
          EXPECT_EQ(int(cells.size()), 1 << k) << "seed " << seed << " pixel " << px << " k " << k
                                               << " grid " << (1 << a) << "x" << (1 << (k - a));
        }
}

/// The n most significant bits of v (a shift by 32 would be undefined for n = 0).
std::uint32_t topBits(std::uint32_t v, int n) {
  return n == 0 ? 0u : v >> (32 - n);
}

TEST(Sampler, LaterSobolBlocksAreNetsToo) {
  // Points [256, 512) of the sequence: the refinement of an adaptive pixel stays well spread.
  for (int a = 0; a <= 8; ++a) {
    std::set<std::uint32_t> cells;
    for (std::uint32_t i = 256; i < 512; ++i) {
      const glm::uvec2 p = sobolOwen(i, 0xDEADBEEFu, 0x12345678u);
      cells.insert((topBits(p.y, 8 - a) << a) | topBits(p.x, a));
    }
    EXPECT_EQ(cells.size(), 256u) << "grid " << (1 << a) << "x" << (1 << (8 - a));
  }
}

TEST(Sampler, SobolScramblingDiffersBetweenPixelsAndSeeds) {
  const glm::vec2 base = pixelSample(AaPattern::LowDiscrepancy, 16, 1, 10, 10, 3);
  EXPECT_NE(base, pixelSample(AaPattern::LowDiscrepancy, 16, 1, 11, 10, 3));
  EXPECT_NE(base, pixelSample(AaPattern::LowDiscrepancy, 16, 1, 10, 11, 3));
  EXPECT_NE(base, pixelSample(AaPattern::LowDiscrepancy, 16, 2, 10, 10, 3));
  EXPECT_EQ(base, pixelSample(AaPattern::Adaptive, 16, 1, 10, 10, 3));  // one sequence for both
  EXPECT_EQ(pixelSample(AaPattern::LowDiscrepancy, 1, 1, 10, 10, 0), glm::vec2(0.5f, 0.5f));
}

/// Mean squared error of the area of a half-plane inside the unit square, estimated from 16
/// samples, over 2000 random edges.
double edgeCoverageMse(AaPattern pattern) {
  double sum = 0.0;
  constexpr int kEdges = 2000, kSpp = 16;
  for (int e = 0; e < kEdges; ++e) {
    // Edge through (cx, cy) with angle theta: points with (p - c)·n < 0 are covered.
    const float theta = 6.2831853f * counterUniform(99, e, 0, 0, 0);
    const glm::vec2 c{counterUniform(99, e, 0, 0, 1), counterUniform(99, e, 0, 0, 2)};
    const glm::vec2 n{std::cos(theta), std::sin(theta)};
    int inside = 0, fine = 0;
    for (int s = 0; s < kSpp; ++s)
      inside += glm::dot(pixelSample(pattern, kSpp, 5, e, 1, s) - c, n) < 0.0f;
    for (int i = 0; i < 256; ++i)  // the exact area on a 256 × 256 grid of cell centres
      for (int j = 0; j < 256; ++j)
        fine += glm::dot(glm::vec2((i + 0.5f) / 256.0f, (j + 0.5f) / 256.0f) - c, n) < 0.0f;
    const double err = double(inside) / kSpp - double(fine) / 65536.0;
    sum += err * err;
  }
  return sum / kEdges;
}

TEST(Sampler, SobolAndJitterEstimateEdgeCoverageBetterThanRandom) {
  // Stratified estimates of an edge's coverage converge as N^-3/4 against random's N^-1/2
  // (Mitchell 1987): at 16 spp their error must be well under half of random's.
  const double random = edgeCoverageMse(AaPattern::Random);
  const double sobol = edgeCoverageMse(AaPattern::LowDiscrepancy);
  const double jitter = edgeCoverageMse(AaPattern::Jitter);
  EXPECT_LT(sobol, 0.5 * random) << "sobol " << sobol << " random " << random;
  EXPECT_LT(jitter, 0.5 * random) << "jitter " << jitter << " random " << random;
}

TEST(Sampler, TentWarpHasTheTentDensityAndKeepsTheCentre) {
  EXPECT_EQ(tentWarp({0.5f, 0.5f}), glm::vec2(0.5f, 0.5f));
  // 2^16 stratified u in each axis; 8 bins over the tent's support [-0.5, 1.5).
  constexpr int kN = 1 << 16, kBins = 8;
  int bins[kBins] = {};
  for (int i = 0; i < kN; ++i) {
    const float x = tentWarp({(float(i) + 0.5f) / kN, 0.5f}).x;
    ASSERT_TRUE(x >= -0.5f && x < 1.5f) << x;
    ++bins[int((x + 0.5f) * kBins / 2.0f)];
  }
  for (int b = 0; b < kBins; ++b) {
    // The tent's mass between d0 and d1 (offsets from the centre, d in [-1, 1]).
    const auto cdf = [](double d) {
      return d < 0 ? 0.5 * (1 + d) * (1 + d) : 1 - 0.5 * (1 - d) * (1 - d);
    };
    const double d0 = -1.0 + 2.0 * b / kBins, d1 = -1.0 + 2.0 * (b + 1) / kBins;
    EXPECT_NEAR(bins[b] / double(kN), cdf(d1) - cdf(d0), 1e-3) << "bin " << b;
  }
}

}  // namespace
}  // namespace kdtrace
