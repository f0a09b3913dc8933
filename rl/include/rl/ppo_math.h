#pragma once

#include <cstdint>
#include <vector>

/// @file
/// The torch-free arithmetic of PPO: generalised advantage estimation with terminal vs
/// time-limit handling, the diagonal-Gaussian log-density, and the linear schedules.

namespace asl::rl {

/// One rollout of T steps of N environments, time-major: entry (t, n) at index t·N + n.
struct GaeInput {
  int steps = 0;                    ///< T
  int envs = 0;                     ///< N
  std::vector<float> rewards;       ///< r_t, (T·N)
  std::vector<float> values;        ///< V(s_t) from the acting network, (T·N)
  std::vector<uint8_t> terminated;  ///< 1: s_{t+1} is terminal (collision): no bootstrap, (T·N)
  std::vector<uint8_t> truncated;   ///< 1: the episode was cut by the time limit after step t
  /// V(final observation) where `truncated` is set (unused elsewhere), (T·N)
  std::vector<float> truncation_values;
  std::vector<float> last_values;  ///< V(s_T) of the observation after the rollout, (N)
};

/// GAE(γ, λ): δ_t = r_t + γ·V_next·(1 − terminal_t) − V(s_t), A_t = δ_t + γλ·(1 − end_t)·A_{t+1},
/// where V_next is V(s_{t+1}) inside an episode, V(final obs) after a truncation and
/// `last_values` after the last step; end_t = terminated or truncated. Returns R_t = A_t + V(s_t).
void ComputeGae(const GaeInput& input, double gamma, double lambda, std::vector<float>& advantages,
                std::vector<float>& returns);

/// log N(action; mean, diag(exp(log_std))²), summed over `dims` dimensions.
double GaussianLogProb(const float* mean, const float* log_std, const float* action, int dims);

/// Linear interpolation from `start` (progress 0) to `end` (progress 1), progress clamped.
double LinearSchedule(double start, double end, double progress);

/// The factor of a linear learning-rate warm-up: (update + 1) / warmup_updates for the first
/// `warmup_updates` updates of a run (update counts from 0), then 1; warmup_updates <= 0: 1.
double WarmupFactor(int64_t update, int warmup_updates);

}  // namespace asl::rl
