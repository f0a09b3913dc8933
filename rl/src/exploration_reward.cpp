#include "rl/exploration_reward.h"

#include <cmath>

#include "common/assert.h"

namespace asl::rl {
namespace {

double Wrap(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

}  // namespace

SpinDetector::SpinDetector(const SpinDetectorOptions& options) : options_(options) {
  ASL_DEMAND(options.window_s > 0.0 && options.min_turn_rad > 0.0 && options.max_extent_m > 0.0);
}

void SpinDetector::Reset() {
  window_.clear();
  has_last_ = false;
}

bool SpinDetector::Update(double time_s, double x_m, double y_m, double theta_rad) {
  const double turn = has_last_ ? Wrap(theta_rad - last_theta_rad_) : 0.0;
  last_theta_rad_ = theta_rad;
  has_last_ = true;
  window_.push_back({time_s, x_m, y_m, turn});

  // drop samples older than the window (the oldest kept one anchors the position check)
  while (window_.size() > 1 && time_s - window_.front().time_s > options_.window_s) {
    window_.pop_front();
  }
  // the first sample's turn happened before the window began
  double net_turn = 0.0;
  for (size_t i = 1; i < window_.size(); ++i) net_turn += window_[i].turn_rad;
  if (std::abs(net_turn) <= options_.min_turn_rad) return false;

  const Sample& anchor = window_.front();
  for (const Sample& sample : window_) {
    if (std::hypot(sample.x_m - anchor.x_m, sample.y_m - anchor.y_m) > options_.max_extent_m) {
      return false;
    }
  }
  // fired: start over so that the next firing needs another full turn
  window_.clear();
  window_.push_back({time_s, x_m, y_m, 0.0});
  return true;
}

StepReward ComputeReward(const RewardOptions& options, double v_mps, double omega_radps,
                         bool collision, bool spinning) {
  if (collision) return {options.collision_reward, RewardCase::kCollision};
  if (spinning) return {options.spin_reward, RewardCase::kSpin};
  return {options.alpha * v_mps * std::cos(omega_radps), RewardCase::kMotion};
}

}  // namespace asl::rl
