#include "rl/policy.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

#include "agent.h"
#include "q_agent.h"

namespace asl::rl {

struct Policy::Impl {
  Checkpoint checkpoint;  // without tensors after loading
  ObservationSpec spec;
  std::unique_ptr<internal::Agent> agent;     // rppo, ppo, conv
  std::unique_ptr<internal::QAgent> q_agent;  // d3qn
  std::vector<float> q;                       // Q values of the last Act (d3qn)
  std::vector<float> stacked;
  bool empty = true;
  bool has_average = false;  // the file holds "ema.net.*" tensors
  PolicyWeights weights = PolicyWeights::kTrained;
  float value = 0.0f;
};

const char* ToString(PolicyWeights weights) {
  switch (weights) {
    case PolicyWeights::kTrained:
      return "trained";
    case PolicyWeights::kAverage:
      return "moving average";
  }
  return "?";
}

Policy::Policy() : impl_(std::make_unique<Impl>()) {}
Policy::~Policy() = default;

std::unique_ptr<Policy> Policy::Load(const std::filesystem::path& path, PolicyWeights which) {
  std::unique_ptr<Policy> policy(new Policy());
  Impl& im = *policy->impl_;
  im.checkpoint = LoadCheckpoint(path);
  im.weights = which;
  const Checkpoint& c = im.checkpoint;
  const int k = c.options.observation.frame_stack;
  ThrowUnless(c.env_channels > 0 && c.env_channels * k == c.input.channels,
              path.string() + ": env_channels " + std::to_string(c.env_channels) +
                  " x frame_stack " + std::to_string(k) + " does not give the network's " +
                  std::to_string(c.input.channels) + " channels (the file is damaged)");
  im.spec = {.channels = c.env_channels,
             .height = c.input.height,
             .width = c.input.width,
             .state_size = c.input.state_size};
  // the average's tensors are the network's under a prefix: read without it, they load as
  // the network itself
  const std::string average_prefix = kAverageTensorPrefix + "net.";
  const std::string prefix = which == PolicyWeights::kAverage ? average_prefix : "net.";
  std::vector<NamedTensor> weights;
  for (const NamedTensor& t : c.tensors) {
    if (t.name.rfind(average_prefix, 0) == 0) im.has_average = true;
    if (t.name.rfind(prefix, 0) != 0) continue;
    weights.push_back(t);
    if (which == PolicyWeights::kAverage) weights.back().name.erase(0, kAverageTensorPrefix.size());
  }
  if (which == PolicyWeights::kAverage && weights.empty()) {
    throw InputError(
        path.string() +
        ": keeps no moving average of its weights (ema.net.*); train with "
        "--ema-decay 0.99 (ppo.ema_decay) to keep one, or act with its trained weights");
  }
  if (c.options.network.algo == Algo::kD3qn) {
    im.q_agent = std::make_unique<internal::QAgent>(c.options.network, c.options.d3qn, c.input, 0);
    im.q_agent->ImportTensors(weights, path.string());
    im.q.assign(static_cast<size_t>(im.q_agent->num_actions()), 0.0f);
  } else {
    im.agent = std::make_unique<internal::Agent>(c.options.network, c.options.ppo, c.input, 0);
    im.agent->ImportTensors(weights, path.string());
  }
  im.checkpoint.tensors.clear();
  im.stacked.assign(static_cast<size_t>(c.input.channels) * c.input.height * c.input.width, 0.0f);
  return policy;
}

ObservationSpec Policy::env_spec() const { return impl_->spec; }
const TrainerOptions& Policy::options() const { return impl_->checkpoint.options; }
const TrainingProgress& Policy::progress() const { return impl_->checkpoint.progress; }
const nlohmann::json& Policy::stored_env() const { return impl_->checkpoint.env; }
NetworkSummary Policy::network_summary() const {
  return impl_->q_agent ? impl_->q_agent->Describe() : impl_->agent->Describe();
}
bool Policy::has_average() const { return impl_->has_average; }
PolicyWeights Policy::weights() const { return impl_->weights; }
int Policy::num_discrete_actions() const {
  return impl_->q_agent ? impl_->q_agent->num_actions() : 0;
}
const std::vector<float>& Policy::last_q_values() const { return impl_->q; }
double Policy::last_value() const { return impl_->value; }

void Policy::Reset() { impl_->empty = true; }

Action Policy::Act(const Observation& obs, std::mt19937_64* rng) {
  Impl& im = *impl_;
  const size_t frame = static_cast<size_t>(im.spec.image_size());
  ThrowUnless(obs.image.size() == frame,
              "Policy::Act: the image has " + std::to_string(obs.image.size()) +
                  " values, the policy expects " + std::to_string(frame) + " (" +
                  std::to_string(im.spec.channels) + "x" + std::to_string(im.spec.height) + "x" +
                  std::to_string(im.spec.width) + ")");
  const int state_size = im.spec.state_size;
  ThrowUnless(static_cast<int>(obs.state.size()) >= state_size,
              "Policy::Act: the state vector has " + std::to_string(obs.state.size()) +
                  " values, the policy expects " + std::to_string(state_size));
  // the frame stack, oldest first, filled with the first frame of an episode
  const size_t frames = im.stacked.size() / frame;
  if (im.empty) {
    for (size_t i = 0; i < frames; ++i) {
      std::copy(obs.image.begin(), obs.image.end(), im.stacked.begin() + i * frame);
    }
    im.empty = false;
  } else {
    std::copy(im.stacked.begin() + frame, im.stacked.end(), im.stacked.begin());
    std::copy(obs.image.begin(), obs.image.end(), im.stacked.end() - frame);
  }
  if (im.q_agent) {
    // d3qn: greedy in Q, or ε-greedy with the training's final ε when sampling
    im.q_agent->Act(im.stacked.data(), obs.state.data(), 1, im.q.data());
    const auto best = std::max_element(im.q.begin(), im.q.end());
    im.value = *best;
    Action action;
    action.discrete = static_cast<int>(best - im.q.begin());
    if (rng != nullptr &&
        std::uniform_real_distribution<double>(0.0, 1.0)(*rng) < options().d3qn.epsilon_final) {
      action.discrete =
          std::uniform_int_distribution<int>(0, static_cast<int>(im.q.size()) - 1)(*rng);
    }
    return action;
  }
  float mean[2];
  im.agent->Act(im.stacked.data(), obs.state.data(), 1, mean, &im.value);
  Action action;
  action.continuous = {mean[0], mean[1]};
  if (rng != nullptr) {
    const std::array<float, 2> log_std = im.agent->log_std();
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (int d = 0; d < 2; ++d) action.continuous[d] += std::exp(log_std[d]) * normal(*rng);
  }
  return action;
}

}  // namespace asl::rl
