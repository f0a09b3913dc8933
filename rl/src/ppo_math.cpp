#include "rl/ppo_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/assert.h"

namespace asl::rl {

void ComputeGae(const GaeInput& in, double gamma, double lambda, std::vector<float>& advantages,
                std::vector<float>& returns) {
  const size_t total = static_cast<size_t>(in.steps) * in.envs;
  ASL_DEMAND(in.rewards.size() == total && in.values.size() == total);
  ASL_DEMAND(in.terminated.size() == total && in.truncated.size() == total);
  ASL_DEMAND(in.truncation_values.size() == total);
  ASL_DEMAND(in.last_values.size() == static_cast<size_t>(in.envs));
  advantages.assign(total, 0.0f);
  returns.assign(total, 0.0f);
  for (int n = 0; n < in.envs; ++n) {
    double next_advantage = 0.0;
    for (int t = in.steps - 1; t >= 0; --t) {
      const size_t i = static_cast<size_t>(t) * in.envs + n;
      double next_value;
      if (in.truncated[i]) {
        next_value = in.truncation_values[i];
      } else if (t + 1 < in.steps) {
        next_value = in.values[i + in.envs];
      } else {
        next_value = in.last_values[n];
      }
      if (in.terminated[i]) next_value = 0.0;
      const bool episode_ends = in.terminated[i] || in.truncated[i];
      const double delta = in.rewards[i] + gamma * next_value - in.values[i];
      const double advantage = delta + (episode_ends ? 0.0 : gamma * lambda * next_advantage);
      advantages[i] = static_cast<float>(advantage);
      returns[i] = static_cast<float>(advantage + in.values[i]);
      next_advantage = advantage;
    }
  }
}

double GaussianLogProb(const float* mean, const float* log_std, const float* action, int dims) {
  double log_prob = 0.0;
  for (int d = 0; d < dims; ++d) {
    const double z = (double(action[d]) - mean[d]) / std::exp(double(log_std[d]));
    log_prob += -0.5 * z * z - log_std[d] - 0.5 * std::log(2.0 * std::numbers::pi);
  }
  return log_prob;
}

double LinearSchedule(double start, double end, double progress) {
  const double p = std::clamp(progress, 0.0, 1.0);
  return start + (end - start) * p;
}

double WarmupFactor(int64_t update, int warmup_updates) {
  if (warmup_updates <= 0 || update >= warmup_updates) return 1.0;
  return double(std::max<int64_t>(update, 0) + 1) / double(warmup_updates);
}

}  // namespace asl::rl
