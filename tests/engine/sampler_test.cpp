// The anti-aliasing patterns and the counter-based RNG behind them.
#include "../../engine/src/sampler.h"

#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace kdtrace
