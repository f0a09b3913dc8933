#pragma once

#include <memory>
#include <utility>

#include "rl/env.h"

namespace asl::rl {

/// `inner` with a training shaping of `shaping` on every step, declared in
/// StepInfo::shaping_reward: what a reported return must not include.
class ShapedEnv final : public Env {
 public:
  explicit ShapedEnv(std::unique_ptr<Env> inner, double shaping = 0.75)
      : inner_(std::move(inner)), shaping_(shaping) {}
  ObservationSpec observation_spec() const override { return inner_->observation_spec(); }
  int num_discrete_actions() const override { return inner_->num_discrete_actions(); }
  void Reset(uint64_t seed, Observation& obs) override { inner_->Reset(seed, obs); }
  StepResult Step(const Action& action, Observation& obs) override {
    StepResult result = inner_->Step(action, obs);
    result.reward += shaping_;
    result.info.shaping_reward = shaping_;
    return result;
  }

 private:
  std::unique_ptr<Env> inner_;
  double shaping_;
};

}  // namespace asl::rl
