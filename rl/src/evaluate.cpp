#include "rl/evaluate.h"

#include <array>
#include <cmath>
#include <random>

#include "common/error.h"
#include "rl/ground_coverage.h"

namespace asl::rl {

EvaluationResult EvaluatePolicy(Policy& policy, Env& env, const EvaluationOptions& options) {
  ThrowUnless(options.episodes >= 1, "EvaluationOptions.episodes: must be >= 1");
  const ObservationSpec spec = env.observation_spec();
  const ObservationSpec expected = policy.env_spec();
  ThrowUnless(spec.channels == expected.channels && spec.height == expected.height &&
                  spec.width == expected.width && spec.state_size >= expected.state_size,
              "evaluation: the env gives " + ToString(spec) + ", the policy was trained on " +
                  ToString(expected) +
                  " (use the observation options the policy was trained with)");
  std::mt19937_64 rng(options.seed);
  Observation obs;
  obs.Resize(spec);
  EvaluationResult result;
  for (int i = 0; i < options.episodes; ++i) {
    env.Reset(rng(), obs);
    policy.Reset();
    EvaluatedEpisode episode;
    double sum_v = 0.0, sum_omega = 0.0;
    std::array<double, 2> sum_action{};
    int beyond_clip_steps = 0;
    GroundCoverage coverage;
    for (int t = 0; t < options.max_steps; ++t) {
      const Action action = policy.Act(obs, options.stochastic ? &rng : nullptr);
      sum_action[0] += action.continuous[0];
      sum_action[1] += action.continuous[1];
      if (std::abs(action.continuous[0]) > 1.0F || std::abs(action.continuous[1]) > 1.0F) {
        ++beyond_clip_steps;
      }
      const StepResult step = env.Step(action, obs);
      // the task's own return: training shaping is not part of what a policy is scored on
      episode.episode_return += step.reward - step.info.shaping_reward;
      ++episode.length;
      sum_v += step.info.v_mps;
      sum_omega += std::abs(step.info.omega_radps);
      episode.simple_rotations += step.info.simple_rotation ? 1 : 0;
      coverage.Add(step.info.x_m, step.info.y_m);
      if (step.collision && !episode.collision) {
        episode.collision = true;
        episode.collided_with = step.info.collided_with;
        episode.collision_bearing_deg = step.info.collision_bearing_deg;
        episode.collision_step = episode.length;
      }
      if (step.terminated || step.truncated) break;
    }
    episode.mean_v_mps = sum_v / episode.length;
    episode.mean_abs_omega_radps = sum_omega / episode.length;
    episode.mean_action = {sum_action[0] / episode.length, sum_action[1] / episode.length};
    episode.beyond_clip_fraction = static_cast<double>(beyond_clip_steps) / episode.length;
    episode.visited_area_m2 = coverage.area_m2();
    result.episodes.push_back(episode);
  }
  const double n = static_cast<double>(result.episodes.size());
  int collisions = 0;
  for (const EvaluatedEpisode& e : result.episodes) {
    result.mean_return += e.episode_return / n;
    result.mean_length += e.length / n;
    if (e.collision) ++collisions;
  }
  // a count over n, not a sum of 1/n: 100 of 100 is 1 and 7 of 100 is 0.07 exactly as printed
  result.collision_rate = collisions / n;
  for (const EvaluatedEpisode& e : result.episodes) {
    result.std_return +=
        (e.episode_return - result.mean_return) * (e.episode_return - result.mean_return) / n;
  }
  result.std_return = std::sqrt(result.std_return);
  return result;
}

}  // namespace asl::rl
