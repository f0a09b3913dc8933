#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rl/env.h"
#include "rl/policy.h"

/// @file
/// Evaluation of a trained policy on one Env (what `asl eval` reports).

namespace asl::rl {

struct EvaluationOptions {
  int episodes = 10;        ///< episodes to run
  bool stochastic = false;  ///< sample actions instead of taking the mean (the mean is the default)
  uint64_t seed = 1;        ///< episode seeds and, when stochastic, the action noise
  int max_steps = 100'000;  ///< safety cap per episode, steps (the Env's own limit should end it)
};

/// One evaluated episode.
struct EvaluatedEpisode {
  double episode_return = 0.0;  ///< undiscounted
  int length = 0;               ///< steps
  bool collision = false;
  double mean_v_mps = 0.0;
  double mean_abs_omega_radps = 0.0;
  int simple_rotations = 0;  ///< steps that got r_s (the spin detector fired)
  /// How much ground the episode covered (GroundCoverage, m²). A robot circling on a 2 m loop
  /// covers a few m²; one that crosses a room covers tens. 0 when the env reports no position.
  double visited_area_m2 = 0.0;
  /// The first collision, when there was one: what was hit and where on the robot (StepInfo's
  /// collided_with and collision_bearing_deg), and in which step.
  std::string collided_with;
  double collision_bearing_deg = std::numeric_limits<double>::quiet_NaN();
  int collision_step = -1;  ///< 1-based; equals `length` when the collision ended the episode
  /// The mean over the episode's steps of the action (a₀, a₁) as the policy gave it, before the
  /// env's clip to [-1, 1] (with mean actions: the network's means). A mean of 3 drives exactly
  /// as one of 1 does, but a loss term on the means (PpoOptions::action_bound_coef) sees it.
  /// Zero for a policy of discrete actions (d3qn).
  std::array<double, 2> mean_action{};
  /// The fraction of the episode's steps with a₀ or a₁ outside [-1, 1], where the clip makes
  /// small changes of the policy's mean change nothing the robot does.
  double beyond_clip_fraction = 0.0;
};

struct EvaluationResult {
  std::vector<EvaluatedEpisode> episodes;
  double mean_return = 0.0;
  double std_return = 0.0;      ///< population standard deviation over episodes
  double collision_rate = 0.0;  ///< fraction of episodes ended by a collision
  double mean_length = 0.0;     ///< steps
};

/// Runs `options.episodes` episodes of `policy` on `env` (episode i reset with a seed drawn from
/// a generator seeded with `options.seed`). Deterministic for a given seed.
/// @throws InputError when the env's observation does not fit the policy.
EvaluationResult EvaluatePolicy(Policy& policy, Env& env, const EvaluationOptions& options);

}  // namespace asl::rl
