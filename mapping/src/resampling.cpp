#include "mapping/resampling.h"

#include <algorithm>
#include <cmath>

#include "common/assert.h"

namespace asl::mapping {

std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double ogain) {
  ASL_DEMAND(!log_weights.empty() && ogain > 0.0);
  const double gain = 1.0 / (ogain * double(log_weights.size()));
  const double max_log = *std::max_element(log_weights.begin(), log_weights.end());
  std::vector<double> weights(log_weights.size());
  double sum = 0.0;
  for (size_t i = 0; i < log_weights.size(); ++i) {
    weights[i] = std::exp(gain * (log_weights[i] - max_log));
    sum += weights[i];
  }
  for (double& w : weights) w /= sum;
  return weights;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double sum_sq = 0.0;
  for (double w : weights) sum_sq += w * w;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

std::vector<int> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng) {
  ASL_DEMAND(!weights.empty());
  const int n = int(weights.size());
  const double step = 1.0 / n;
  std::uniform_real_distribution<double> uniform(0.0, step);
  double pointer = uniform(rng);
  double cumulative = weights[0];
  std::vector<int> indices;
  indices.reserve(n);
  int i = 0;
  for (int m = 0; m < n; ++m) {
    while (pointer > cumulative && i < n - 1) cumulative += weights[++i];
    indices.push_back(i);
    pointer += step;
  }
  return indices;
}

}  // namespace asl::mapping
