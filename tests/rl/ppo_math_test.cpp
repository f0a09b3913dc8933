#include "rl/ppo_math.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace asl::rl {
namespace {

GaeInput MakeInput(int steps, int envs) {
  GaeInput in;
  in.steps = steps;
  in.envs = envs;
  const size_t n = static_cast<size_t>(steps) * envs;
  in.rewards.assign(n, 0.0f);
  in.values.assign(n, 0.0f);
  in.terminated.assign(n, 0);
  in.truncated.assign(n, 0);
  in.truncation_values.assign(n, 0.0f);
  in.last_values.assign(static_cast<size_t>(envs), 0.0f);
  return in;
}

TEST(GaeTest, MatchesHandComputedValuesWithBootstrap) {
  // one env, 3 steps, no episode end: bootstrap from last_values
  GaeInput in = MakeInput(3, 1);
  in.rewards = {1.0f, 2.0f, 3.0f};
  in.values = {0.5f, 1.0f, 1.5f};
  in.last_values = {2.0f};
  const double g = 0.9, l = 0.8;
  std::vector<float> adv, ret;
  ComputeGae(in, g, l, adv, ret);
  const double d2 = 3.0 + g * 2.0 - 1.5;  // 3.3
  const double d1 = 2.0 + g * 1.5 - 1.0;  // 2.35
  const double d0 = 1.0 + g * 1.0 - 0.5;  // 1.4
  const double a2 = d2, a1 = d1 + g * l * a2, a0 = d0 + g * l * a1;
  EXPECT_NEAR(adv[2], a2, 1e-5);
  EXPECT_NEAR(adv[1], a1, 1e-5);
  EXPECT_NEAR(adv[0], a0, 1e-5);
  EXPECT_NEAR(ret[0], a0 + 0.5, 1e-5);
  EXPECT_NEAR(ret[2], a2 + 1.5, 1e-5);
}

TEST(GaeTest, TerminalStopsBootstrapAndTruncationUsesFinalValue) {
  // two envs, 2 steps. env 0 terminates at t=0; env 1 is truncated at t=0 with V(final)=4.
  GaeInput in = MakeInput(2, 2);
  in.rewards = {1.0f, 1.0f, 0.5f, 0.5f};
  in.values = {0.2f, 0.3f, 0.7f, 0.9f};
  in.terminated = {1, 0, 0, 0};
  in.truncated = {0, 1, 0, 0};
  in.truncation_values = {0.0f, 4.0f, 0.0f, 0.0f};
  in.last_values = {1.0f, 2.0f};
  const double g = 0.99, l = 0.95;
  std::vector<float> adv, ret;
  ComputeGae(in, g, l, adv, ret);
  // t = 1 (index 2, 3): plain bootstrap from last_values
  const double a_t1_e0 = 0.5 + g * 1.0 - 0.7;
  const double a_t1_e1 = 0.5 + g * 2.0 - 0.9;
  EXPECT_NEAR(adv[2], a_t1_e0, 1e-5);
  EXPECT_NEAR(adv[3], a_t1_e1, 1e-5);
  // t = 0, env 0: terminal -> δ = r − V, no carry from the next episode
  EXPECT_NEAR(adv[0], 1.0 - 0.2, 1e-5);
  // t = 0, env 1: truncated -> bootstrap V(final)=4, still no carry from the next episode
  EXPECT_NEAR(adv[1], 1.0 + g * 4.0 - 0.3, 1e-5);
}

TEST(GaussianLogProbTest, MatchesTheDensity) {
  const float mean[2] = {0.5f, -1.0f};
  const float log_std[2] = {std::log(0.5f), 0.0f};
  const float action[2] = {1.0f, 0.0f};
  // N(1; 0.5, 0.5²)·N(0; −1, 1)
  const double p0 = std::exp(-0.5 * 1.0) / (0.5 * std::sqrt(2 * std::numbers::pi));
  const double p1 = std::exp(-0.5 * 1.0) / std::sqrt(2 * std::numbers::pi);
  EXPECT_NEAR(GaussianLogProb(mean, log_std, action, 2), std::log(p0 * p1), 1e-6);
}

TEST(LinearScheduleTest, InterpolatesAndClamps) {
  EXPECT_DOUBLE_EQ(LinearSchedule(0.2, 0.1, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(LinearSchedule(0.2, 0.1, 0.5), 0.15);
  EXPECT_DOUBLE_EQ(LinearSchedule(0.2, 0.1, 2.0), 0.1);
}

TEST(WarmupFactorTest, RisesLinearlyOverTheWarmupThenStaysAtOne) {
  EXPECT_DOUBLE_EQ(WarmupFactor(0, 4), 0.25);
  EXPECT_DOUBLE_EQ(WarmupFactor(2, 4), 0.75);
  EXPECT_DOUBLE_EQ(WarmupFactor(3, 4), 1.0);
  EXPECT_DOUBLE_EQ(WarmupFactor(500, 4), 1.0);
  EXPECT_DOUBLE_EQ(WarmupFactor(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(WarmupFactor(0, -3), 1.0);
}

}  // namespace
}  // namespace asl::rl
