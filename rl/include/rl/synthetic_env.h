#pragma once

#include <random>

#include "rl/env.h"

/// @file
/// A synthetic image task where the optimal action is known, for the CI learning test and the
/// throughput benchmark (no simulator needed).

namespace asl::rl {

/// Options of BrightTargetEnv.
struct BrightTargetOptions {
  int channels = 3;              ///< image channels
  int height = 60;               ///< pixels
  int width = 80;                ///< pixels
  int state_size = 2;            ///< 2: the last clipped action (a₀, a₁) is the state; 0: none
  int max_steps = 50;            ///< time limit (truncation), steps
  double collision_error = 1.5;  ///< |a₁ − x| above this is a "collision" (reward −1, episode
                                 ///< ends, terminal); <= 0: never
  double noise = 0.1;            ///< amplitude of the uniform background noise, in [0, 1)
  double work_us = 0.0;  ///< busy work per step, µs, to mimic a simulator's cost in benchmarks
};

/// A vertical bright bar is drawn at a horizontal position x ∈ [-1, 1] (left to right) on a
/// dim noisy background; x is redrawn every step. The reward of a step is
/// 1 − |clip(a₁) − x| − 0.25·(1 − clip(a₀)), so the optimal policy "steers at the bar"
/// (a₁ = x) "at full speed" (a₀ = 1) and earns 1 per step, `max_steps` per episode; a policy
/// that ignores the image (a = (1, 0)) earns about 0.5 per step. StepInfo reports v = 0.3 + 0.2·a₀
/// and ω = (π/3)·a₁ as the exploration env would.
class BrightTargetEnv : public Env {
 public:
  /// @throws InputError for non-positive sizes or a noise outside [0, 1).
  explicit BrightTargetEnv(const BrightTargetOptions& options);

  ObservationSpec observation_spec() const override;
  void Reset(uint64_t seed, Observation& obs) override;
  StepResult Step(const Action& action, Observation& obs) override;

  /// The bar's position in the current observation (for tests), in [-1, 1].
  double target_x() const { return target_x_; }

 private:
  void Draw(Observation& obs);

  BrightTargetOptions options_;
  std::mt19937_64 rng_;
  double target_x_ = 0.0;
  int steps_ = 0;
};

}  // namespace asl::rl
