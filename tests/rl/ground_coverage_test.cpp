#include "rl/ground_coverage.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace asl::rl {
namespace {

TEST(GroundCoverageTest, AStraightRunCoversOneCellPerHalfMetre) {
  GroundCoverage coverage;  // 0.5 m cells
  // 5 m along y = 0.25 (inside one row of cells), sampled every 0.1 m as at 0.5 m/s
  for (int i = 0; i <= 50; ++i) coverage.Add(0.05 + 0.1 * i, 0.25);
  // x from 0.05 to 5.05 m touches cells 0..10: 11 cells of 0.25 m²
  EXPECT_DOUBLE_EQ(coverage.area_m2(), 11 * 0.25);
}

TEST(GroundCoverageTest, CirclingAddsNothingAfterTheFirstLap) {
  // the loop PPO policies drive on simple.json: radius 1.16 m, 0.1 m per step
  GroundCoverage one_lap, five_laps;
  const double radius_m = 1.16, step_rad = 0.1 / radius_m;
  const int steps_per_lap = static_cast<int>(std::ceil(2.0 * M_PI / step_rad));
  for (int i = 0; i < 5 * steps_per_lap; ++i) {
    const double x = radius_m * std::cos(i * step_rad), y = radius_m * std::sin(i * step_rad);
    if (i < steps_per_lap) one_lap.Add(x, y);
    five_laps.Add(x, y);
  }
  EXPECT_DOUBLE_EQ(five_laps.area_m2(), one_lap.area_m2());
  // a 7.3 m circumference crosses about 2 cells per metre (horizontal and vertical edges):
  // between 14 and 24 cells, far below the 60 m² of the room it drives in
  EXPECT_GE(one_lap.area_m2(), 14 * 0.25);
  EXPECT_LE(one_lap.area_m2(), 24 * 0.25);
}

TEST(GroundCoverageTest, UnknownPositionsAreIgnored) {
  GroundCoverage coverage;
  coverage.Add(std::numeric_limits<double>::quiet_NaN(), 1.0);
  EXPECT_EQ(coverage.area_m2(), 0.0);
  EXPECT_TRUE(coverage.Add(-0.1, -0.1));  // the square left of and below the origin
  EXPECT_TRUE(coverage.Add(0.1, 0.1));    // the origin's
  EXPECT_FALSE(coverage.Add(0.4, 0.2));   // the origin's again
  EXPECT_DOUBLE_EQ(coverage.area_m2(), 0.5);
  coverage.Clear();
  EXPECT_EQ(coverage.area_m2(), 0.0);
}

}  // namespace
}  // namespace asl::rl
