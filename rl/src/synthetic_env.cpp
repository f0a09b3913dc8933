#include "rl/synthetic_env.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace asl::rl {

BrightTargetEnv::BrightTargetEnv(const BrightTargetOptions& options) : options_(options) {
  ThrowUnless(options.channels > 0 && options.height > 0 && options.width > 0,
              "BrightTargetOptions: channels, height and width must be > 0");
  ThrowUnless(options.state_size == 0 || options.state_size == 2,
              "BrightTargetOptions.state_size: must be 0 or 2");
  ThrowUnless(options.max_steps > 0, "BrightTargetOptions.max_steps: must be > 0");
  ThrowUnless(options.noise >= 0 && options.noise < 1,
              "BrightTargetOptions.noise: must be in [0, 1)");
  ThrowUnless(options.work_us >= 0, "BrightTargetOptions.work_us: must be >= 0");
}

ObservationSpec BrightTargetEnv::observation_spec() const {
  return {.channels = options_.channels,
          .height = options_.height,
          .width = options_.width,
          .state_size = options_.state_size};
}

void BrightTargetEnv::Draw(Observation& obs) {
  const int w = options_.width, h = options_.height;
  const double center = (target_x_ + 1.0) * 0.5 * (w - 1);
  const double half_width = std::max(1.0, w / 16.0);
  std::uniform_real_distribution<float> noise(0.0f, static_cast<float>(options_.noise));
  for (int c = 0; c < options_.channels; ++c) {
    float* plane = obs.image.data() + static_cast<size_t>(c) * h * w;
    for (int x = 0; x < w; ++x) {
      const bool bar = std::abs(x - center) <= half_width;
      for (int y = 0; y < h; ++y) {
        plane[y * w + x] = bar ? 1.0f - noise(rng_) : noise(rng_);
      }
    }
  }
}

void BrightTargetEnv::Reset(uint64_t seed, Observation& obs) {
  rng_.seed(seed);
  steps_ = 0;
  target_x_ = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
  std::fill(obs.state.begin(), obs.state.end(), 0.0f);
  Draw(obs);
}

StepResult BrightTargetEnv::Step(const Action& action, Observation& obs) {
  if (options_.work_us > 0) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double, std::micro>(options_.work_us);
    while (std::chrono::steady_clock::now() < until) {
    }
  }
  const double a0 = std::clamp(static_cast<double>(action.continuous[0]), -1.0, 1.0);
  const double a1 = std::clamp(static_cast<double>(action.continuous[1]), -1.0, 1.0);
  const double error = std::abs(a1 - target_x_);
  StepResult result;
  result.info.v_mps = 0.3 + 0.2 * a0;
  result.info.omega_radps = std::numbers::pi / 3.0 * a1;
  ++steps_;
  if (options_.collision_error > 0 && error > options_.collision_error) {
    result.reward = -1.0;
    result.collision = true;
    result.terminated = true;
  } else {
    result.reward = 1.0 - error - 0.25 * (1.0 - a0);
    result.truncated = steps_ >= options_.max_steps;
  }
  if (options_.state_size == 2) {
    obs.state[0] = static_cast<float>(a0);
    obs.state[1] = static_cast<float>(a1);
  }
  target_x_ = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
  Draw(obs);
  return result;
}

}  // namespace asl::rl
