#include "ppo_loss.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rl/ppo_math.h"

namespace asl::rl {
namespace {

using internal::ComputePpoLoss;

TEST(PpoLossTest, MatchesHandComputedValues) {
  // one action dimension, two samples; log_std = 0 (σ = 1)
  const torch::Tensor mean = torch::tensor({{0.0f}, {1.0f}});
  const torch::Tensor log_std = torch::tensor({0.0f});
  const torch::Tensor actions = torch::tensor({{0.5f}, {1.0f}});
  const torch::Tensor value = torch::tensor({1.0f, 2.0f});
  const torch::Tensor returns = torch::tensor({2.0f, 1.0f});
  const torch::Tensor advantages = torch::tensor({1.0f, -1.0f});
  const double c = 0.5 * std::log(2 * std::numbers::pi);
  // new log-probs: −0.125 − c and −c; old ones chosen so that r₀ = e^{0.5}, r₁ = e^{−0.5}
  const torch::Tensor old_log_probs = torch::tensor({float(-0.125 - c - 0.5), float(-c + 0.5)});
  const double eps = 0.2;
  const auto terms = ComputePpoLoss(mean, log_std, value, actions, old_log_probs, advantages,
                                    returns, eps, 0.5, 0.01, 0.0);
  const double r0 = std::exp(0.5), r1 = std::exp(-0.5);
  // sample 0: A = 1, min(1.6487, 1.2) = 1.2; sample 1: A = −1, min(−0.6065, −0.8) = −0.8
  const double policy =
      -(std::min(r0 * 1.0, (1 + eps) * 1.0) + std::min(r1 * -1.0, (1 - eps) * -1.0)) / 2;
  EXPECT_NEAR(terms.policy.item<double>(), policy, 1e-6);
  EXPECT_NEAR(policy, -0.2, 1e-12);
  EXPECT_NEAR(terms.value.item<double>(), 1.0, 1e-6);  // ((1−2)² + (2−1)²)/2
  const double entropy = 0.5 * (1 + std::log(2 * std::numbers::pi));
  EXPECT_NEAR(terms.entropy.item<double>(), entropy, 1e-6);
  EXPECT_NEAR(terms.total.item<double>(), policy + 0.5 * 1.0 - 0.01 * entropy, 1e-6);
  EXPECT_NEAR(terms.clip_fraction.item<double>(), 1.0, 1e-6);
  const double kl = ((r0 - 1) - 0.5 + (r1 - 1) + 0.5) / 2;
  EXPECT_NEAR(terms.approx_kl.item<double>(), kl, 1e-6);
}

TEST(PpoLossTest, ClippedSideHasNoPolicyGradient) {
  // ratio far above 1 + ε with a positive advantage: the clipped term is active, so the
  // policy loss does not depend on the mean
  const torch::Tensor mean = torch::tensor({{0.0f}}).requires_grad_(true);
  const torch::Tensor log_std = torch::tensor({0.0f});
  const auto terms = ComputePpoLoss(mean, log_std, torch::tensor({0.0f}), torch::tensor({{0.1f}}),
                                    torch::tensor({-5.0f}), torch::tensor({1.0f}),
                                    torch::tensor({0.0f}), 0.2, 0.0, 0.0, 0.0);
  terms.policy.backward();
  EXPECT_EQ(mean.grad().abs().sum().item<double>(), 0.0);
}

TEST(PpoLossTest, ActionBoundPenalisesOnlyMeansBeyondTheClipRange) {
  // means (1.5, −0.3) and (0.2, −2.0): only 1.5 and −2.0 lie outside [−1, 1]
  const torch::Tensor mean = torch::tensor({{1.5f, -0.3f}, {0.2f, -2.0f}}).requires_grad_(true);
  const torch::Tensor log_std = torch::tensor({0.0f, 0.0f});
  const torch::Tensor zeros = torch::zeros({2});
  const double coef = 0.7;
  const auto terms =
      ComputePpoLoss(mean, log_std, zeros, mean.detach(), zeros, zeros, zeros, 0.2, 0.0, 0.0, coef);
  const double bound = (0.5 * 0.5 + 1.0 * 1.0) / 2;  // batch mean of Σ_d max(|μ_d| − 1, 0)²
  EXPECT_NEAR(terms.bound.item<double>(), bound, 1e-6);
  // zero advantages: the surrogate is 0, so the total is the weighted penalty alone
  EXPECT_NEAR(terms.total.item<double>(), coef * bound, 1e-6);
  terms.total.backward();
  // d/dμ of coef·(|μ| − 1)²/B = coef·2(|μ| − 1)·sign(μ)/B, and 0 inside the range
  const torch::Tensor grad = mean.grad();
  EXPECT_NEAR(grad[0][0].item<double>(), coef * 2 * 0.5 / 2, 1e-6);
  EXPECT_NEAR(grad[0][1].item<double>(), 0.0, 1e-9);
  EXPECT_NEAR(grad[1][0].item<double>(), 0.0, 1e-9);
  EXPECT_NEAR(grad[1][1].item<double>(), -coef * 2 * 1.0 / 2, 1e-6);
}

TEST(PpoLossTest, TorchAndPlainLogProbAgree) {
  const float m[2] = {0.3f, -0.2f}, s[2] = {-0.5f, 0.1f}, a[2] = {1.1f, 0.4f};
  const torch::Tensor lp = internal::GaussianLogProb(
      torch::tensor({{m[0], m[1]}}), torch::tensor({s[0], s[1]}), torch::tensor({{a[0], a[1]}}));
  EXPECT_NEAR(lp.item<double>(), GaussianLogProb(m, s, a, 2), 1e-5);
}

}  // namespace
}  // namespace asl::rl
