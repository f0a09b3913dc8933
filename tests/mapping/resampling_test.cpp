#include "mapping/resampling.h"

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

namespace asl::mapping {
namespace {

TEST(ResamplingTest, EffectiveSampleSizeOfHandMadeWeights) {
  EXPECT_NEAR(EffectiveSampleSize({0.25, 0.25, 0.25, 0.25}), 4.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({1.0, 0.0, 0.0, 0.0}), 1.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({0.5, 0.5, 0.0, 0.0}), 2.0, 1e-12);
  // 1 / (0.7² + 0.1² · 3) = 1 / 0.52
  EXPECT_NEAR(EffectiveSampleSize({0.7, 0.1, 0.1, 0.1}), 1.0 / 0.52, 1e-12);
}

TEST(ResamplingTest, NormalizationUsesTheGain) {
  // w ∝ exp((l - max) / (ogain · N)), N = 2, ogain = 3: exp(-6/6) = e^-1
  const std::vector<double> w = NormalizeLogWeights({-10.0, -4.0}, 3.0);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0] + w[1], 1.0, 1e-12);
  EXPECT_NEAR(w[0] / w[1], std::exp(-1.0), 1e-12);
  // equal log weights give uniform weights however large they are
  const std::vector<double> u = NormalizeLogWeights({-1e6, -1e6, -1e6}, 3.0);
  for (double x : u) EXPECT_NEAR(x, 1.0 / 3.0, 1e-12);
}

TEST(ResamplingTest, LowVarianceKeepsFloorOrCeilOfNTimesWeight) {
  const std::vector<double> weights{0.5, 0.3, 0.15, 0.05};
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<int> indices = LowVarianceResample(weights, rng);
    ASSERT_EQ(indices.size(), weights.size());
    std::map<int, int> count;
    for (int i : indices) ++count[i];
    for (int i = 0; i < 4; ++i) {
      const double expected = 4 * weights[size_t(i)];
      EXPECT_GE(count[i], int(std::floor(expected))) << "particle " << i;
      EXPECT_LE(count[i], int(std::ceil(expected))) << "particle " << i;
    }
    // indices come out sorted (systematic resampling walks the cumulative sum once)
    EXPECT_TRUE(std::is_sorted(indices.begin(), indices.end()));
  }
}

TEST(ResamplingTest, LowVarianceWithUniformWeightsKeepsEveryone) {
  std::mt19937_64 rng(3);
  const std::vector<int> indices = LowVarianceResample(std::vector<double>(30, 1.0 / 30), rng);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(indices[size_t(i)], i);
}

}  // namespace
}  // namespace asl::mapping
