#include "q_agent.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/assert.h"
#include "common/error.h"

#include "network_modules.h"

namespace asl::rl::internal {
namespace {

std::vector<int64_t> ShapeOf(const torch::Tensor& t) {
  return {t.sizes().begin(), t.sizes().end()};
}

}  // namespace

struct QAgent::Impl {
  D3qnOptions d3qn;
  DuelingQ online{nullptr}, target{nullptr};
  std::vector<std::string> names;     // "net.<parameter>", in registration order
  std::vector<torch::Tensor> params;  // online parameters
  std::vector<torch::Tensor> target_params;
  std::vector<bool> is_trunk;
  AdamState adam;

  void ResetOptimizer() { adam.Reset(params); }

  void AdamStep(double learning_rate, bool freeze_trunk) {
    const std::vector<bool> frozen = freeze_trunk ? is_trunk : std::vector<bool>(params.size());
    adam.Step(params, frozen, learning_rate, d3qn.adam_beta1, d3qn.adam_beta2, d3qn.adam_epsilon);
  }

  torch::Tensor Wrap(const float* data, std::vector<int64_t> shape) const {
    return torch::from_blob(const_cast<float*>(data), shape, torch::kFloat);
  }
  torch::Tensor Images(const float* data, int64_t batch) const {
    const NetworkInput& in = online->input;
    return Wrap(data, {batch, in.channels, in.height, in.width});
  }
  torch::Tensor States(const float* data, int64_t batch) const {
    const NetworkInput& in = online->input;
    return in.state_size > 0 ? Wrap(data, {batch, in.state_size}) : torch::Tensor();
  }
};

QAgent::QAgent(const NetworkOptions& network, const D3qnOptions& d3qn, const NetworkInput& input,
               uint64_t init_seed)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.d3qn = d3qn;
  im.online = DuelingQ(network, input, d3qn.dueling);
  im.target = DuelingQ(network, input, d3qn.dueling);
  std::mt19937_64 rng(init_seed);
  im.online->Initialize(rng);
  for (const auto& item : im.online->named_parameters()) {
    im.names.push_back("net." + item.key());
    im.params.push_back(item.value());
    im.is_trunk.push_back(item.key().rfind("conv", 0) == 0);
  }
  for (const auto& item : im.target->named_parameters()) {
    item.value().set_requires_grad(false);
    im.target_params.push_back(item.value());
  }
  ASL_DEMAND(im.target_params.size() == im.params.size());
  UpdateTarget(1.0);
  im.ResetOptimizer();
}

QAgent::~QAgent() = default;

void QAgent::SetThreads(int threads) { torch::set_num_threads(threads); }
const NetworkInput& QAgent::input() const { return impl_->online->input; }
int QAgent::num_actions() const { return impl_->online->options.num_actions; }
NetworkSummary QAgent::Describe() const { return impl_->online->Describe(); }

void QAgent::Act(const float* images, const float* states, int batch, float* q) {
  torch::InferenceMode inference;
  Impl& im = *impl_;
  const torch::Tensor out =
      im.online->forward(im.Images(images, batch), im.States(states, batch)).contiguous();
  std::copy_n(out.data_ptr<float>(), static_cast<size_t>(batch) * num_actions(), q);
}

QLearnerStats QAgent::Learn(const QBatchView& b, double learning_rate, bool freeze_trunk) {
  Impl& im = *impl_;
  ASL_DEMAND(b.size > 0);
  const int64_t n = b.size;
  const torch::Tensor actions =
      torch::from_blob(const_cast<int64_t*>(b.actions), {n, 1}, torch::kLong);
  const torch::Tensor rewards = im.Wrap(b.rewards, {n});
  const torch::Tensor terminal = im.Wrap(b.terminal, {n});

  // the target: r + γ(1 − terminal)·Q_target(s', argmax_a Q_online(s', a)), no gradient
  torch::Tensor targets;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor next_images = im.Images(b.next_images, n);
    const torch::Tensor next_states = im.States(b.next_states, n);
    const torch::Tensor next_target = im.target->forward(next_images, next_states);
    const torch::Tensor next_online =
        im.d3qn.double_q ? im.online->forward(next_images, next_states) : next_target;
    targets =
        DqnTargets(rewards, terminal, next_online, next_target, im.d3qn.gamma, im.d3qn.double_q);
  }

  const torch::Tensor q = im.online->forward(im.Images(b.images, n), im.States(b.states, n));
  const torch::Tensor q_taken = q.gather(1, actions).squeeze(1);
  const torch::Tensor loss = HuberLoss(q_taken - targets, im.d3qn.huber_delta);
  for (torch::Tensor& p : im.params) {
    if (p.grad().defined()) p.mutable_grad().zero_();
  }
  loss.backward();
  if (freeze_trunk) {
    for (size_t i = 0; i < im.params.size(); ++i) {
      if (im.is_trunk[i] && im.params[i].grad().defined()) im.params[i].mutable_grad().zero_();
    }
  }
  const double max_norm = im.d3qn.max_grad_norm > 0 ? im.d3qn.max_grad_norm : 1e30;
  QLearnerStats stats;
  stats.grad_norm = torch::nn::utils::clip_grad_norm_(im.params, max_norm);
  stats.loss = loss.item<double>();
  stats.mean_q = q_taken.mean().item<double>();
  stats.samples = n;
  // a numerical blow-up is counted and the step skipped, never applied
  if (!std::isfinite(stats.loss) || !std::isfinite(stats.grad_norm)) {
    stats.skipped = true;
    return stats;
  }
  im.AdamStep(learning_rate, freeze_trunk);
  return stats;
}

void QAgent::UpdateTarget(double tau) {
  torch::NoGradGuard no_grad;
  Impl& im = *impl_;
  for (size_t i = 0; i < im.params.size(); ++i) {
    if (tau >= 1.0) {
      im.target_params[i].copy_(im.params[i]);
    } else {
      im.target_params[i].mul_(1.0 - tau).add_(im.params[i], tau);
    }
  }
}

std::vector<NamedTensor> QAgent::ExportTensors(bool include_training_state) const {
  const Impl& im = *impl_;
  std::vector<NamedTensor> out;
  for (size_t i = 0; i < im.params.size(); ++i) out.push_back(ToNamed(im.names[i], im.params[i]));
  if (!include_training_state) return out;
  for (size_t i = 0; i < im.params.size(); ++i) {
    // "net.x" -> "target.x"
    out.push_back(ToNamed("target." + im.names[i].substr(4), im.target_params[i]));
  }
  for (size_t i = 0; i < im.params.size(); ++i) {
    out.push_back(ToNamed("adam.m." + im.names[i], im.adam.m[i]));
    out.push_back(ToNamed("adam.v." + im.names[i], im.adam.v[i]));
    NamedTensor step;
    step.name = "adam.step." + im.names[i];
    step.shape = {1};
    step.values = {static_cast<float>(im.adam.steps[i])};
    out.push_back(std::move(step));
  }
  return out;
}

void QAgent::ImportTensors(const std::vector<NamedTensor>& tensors, const std::string& source) {
  Impl& im = *impl_;
  std::map<std::string, const NamedTensor*> by_name;
  for (const NamedTensor& t : tensors) by_name[t.name] = &t;
  auto find = [&](const std::string& name,
                  const std::vector<int64_t>& expected) -> const NamedTensor* {
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      throw InputError(source + ": tensor '" + name +
                       "' is missing (the checkpoint was written for a different network; check "
                       "--algo and the observation options)");
    }
    if (it->second->shape != expected) {
      throw InputError(source + ": tensor '" + name + "' has shape " +
                       ShapeText(it->second->shape) + " but the network expects " +
                       ShapeText(expected) +
                       " (the checkpoint was written with other network or observation options)");
    }
    return it->second;
  };
  // check everything before changing anything, so a failed load leaves the agent intact
  const std::string first = im.names.front().substr(4);
  const bool has_target = by_name.count("target." + first) != 0;
  const bool has_optimizer = by_name.count("adam.m." + im.names.front()) != 0;
  std::vector<const NamedTensor*> net, target, m, v, steps;
  for (size_t i = 0; i < im.params.size(); ++i) {
    const std::vector<int64_t> shape = ShapeOf(im.params[i]);
    net.push_back(find(im.names[i], shape));
    if (has_target) target.push_back(find("target." + im.names[i].substr(4), shape));
    if (has_optimizer) {
      m.push_back(find("adam.m." + im.names[i], shape));
      v.push_back(find("adam.v." + im.names[i], shape));
      steps.push_back(find("adam.step." + im.names[i], {1}));
    }
  }
  for (const NamedTensor& t : tensors) {
    if (t.name.rfind("net.", 0) == 0 &&
        std::find(im.names.begin(), im.names.end(), t.name) == im.names.end()) {
      throw InputError(source + ": tensor '" + t.name +
                       "' does not exist in this network (the checkpoint was written for a "
                       "different --algo or network options)");
    }
  }
  for (size_t i = 0; i < im.params.size(); ++i) {
    CopyInto(im.params[i], *net[i]);
    if (has_target) CopyInto(im.target_params[i], *target[i]);
  }
  if (!has_target) UpdateTarget(1.0);
  if (has_optimizer) {
    for (size_t i = 0; i < im.params.size(); ++i) {
      CopyInto(im.adam.m[i], *m[i]);
      CopyInto(im.adam.v[i], *v[i]);
      im.adam.steps[i] = static_cast<int64_t>(steps[i]->values[0]);
    }
  } else {
    im.ResetOptimizer();
  }
}

TransferReport QAgent::TransferFrom(const std::vector<NamedTensor>& tensors,
                                    const TransferFrames& frames, double source_weight,
                                    const std::vector<std::string>& fresh) {
  Impl& im = *impl_;
  TransferReport report =
      CopyMatchingTensors(im.names, im.params, tensors, frames, source_weight, fresh);
  UpdateTarget(1.0);
  im.ResetOptimizer();
  return report;
}

}  // namespace asl::rl::internal
