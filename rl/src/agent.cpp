#include "agent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "common/assert.h"
#include "common/error.h"

#include "network_modules.h"
#include "ppo_loss.h"

namespace asl::rl::internal {

torch::Tensor GaussianLogProb(const torch::Tensor& mean, const torch::Tensor& log_std,
                              const torch::Tensor& actions) {
  const torch::Tensor z = (actions - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - 0.5 * std::log(2.0 * std::numbers::pi)).sum(1);
}

PpoLossTerms ComputePpoLoss(const torch::Tensor& mean, const torch::Tensor& log_std,
                            const torch::Tensor& value, const torch::Tensor& actions,
                            const torch::Tensor& old_log_probs, const torch::Tensor& advantages,
                            const torch::Tensor& returns, double clip_epsilon, double value_coef,
                            double entropy_coef, double action_bound_coef) {
  PpoLossTerms terms;
  const torch::Tensor log_ratio = GaussianLogProb(mean, log_std, actions) - old_log_probs;
  const torch::Tensor ratio = torch::exp(log_ratio);
  const torch::Tensor surrogate = ratio * advantages;
  const torch::Tensor clipped =
      torch::clamp(ratio, 1.0 - clip_epsilon, 1.0 + clip_epsilon) * advantages;
  terms.policy = -torch::min(surrogate, clipped).mean();
  terms.value = (value - returns).pow(2).mean();
  terms.entropy = (log_std + 0.5 * (1.0 + std::log(2.0 * std::numbers::pi))).sum();
  // The env clips actions to [-1, 1]; outside it a mean no longer changes what the robot does.
  terms.bound = torch::relu(mean.abs() - 1.0).pow(2).sum(-1).mean();
  terms.total = terms.policy + value_coef * terms.value - entropy_coef * terms.entropy +
                action_bound_coef * terms.bound;
  {
    torch::NoGradGuard no_grad;
    terms.approx_kl = ((ratio - 1.0) - log_ratio).mean();
    terms.clip_fraction = ((ratio - 1.0).abs() > clip_epsilon).to(torch::kFloat).mean();
  }
  return terms;
}

struct Agent::Impl {
  PpoOptions ppo;
  ActorCritic net{nullptr};
  std::vector<std::string> names;     // parameter names, in registration order
  std::vector<torch::Tensor> params;  // the same parameters
  std::vector<bool> is_trunk;
  std::vector<bool> is_critic;  // the critic's own MLP ("net.critic.*")
  std::vector<bool> is_fresh;   // what UpdateSchedule::fresh_only trains besides the critic
  AdamState adam;
  // the moving average of the parameters (PpoOptions::ema_decay); empty until the first update
  // of a run that keeps one
  std::vector<torch::Tensor> ema;

  void ResetOptimizer() { adam.Reset(params); }

  // The parameters and the Adam state, copied: what an update restores after a blow-up.
  struct Saved {
    std::vector<torch::Tensor> params;
    AdamState adam;
  };

  Saved Save() const {
    torch::NoGradGuard no_grad;
    Saved saved;
    for (size_t i = 0; i < params.size(); ++i) {
      saved.params.push_back(params[i].detach().clone());
      saved.adam.m.push_back(adam.m[i].clone());
      saved.adam.v.push_back(adam.v[i].clone());
    }
    saved.adam.steps = adam.steps;
    return saved;
  }

  // Copies back in place (the tensors stay registered in the network), bit for bit.
  void Restore(const Saved& saved) {
    torch::NoGradGuard no_grad;
    for (size_t i = 0; i < params.size(); ++i) {
      params[i].copy_(saved.params[i]);
      adam.m[i].copy_(saved.adam.m[i]);
      adam.v[i].copy_(saved.adam.v[i]);
      if (params[i].grad().defined()) params[i].mutable_grad().zero_();
    }
    adam.steps = saved.adam.steps;
  }

  // The parameters an update with `schedule` leaves untouched.
  std::vector<bool> Frozen(const UpdateSchedule& schedule) const {
    std::vector<bool> frozen(params.size(), false);
    for (size_t i = 0; i < params.size(); ++i) {
      frozen[i] = (schedule.freeze_trunk && is_trunk[i]) ||
                  (schedule.critic_only && !is_critic[i]) ||
                  (schedule.fresh_only && !is_critic[i] && !is_fresh[i]);
    }
    return frozen;
  }

  // θ̄ ← d·θ̄ + (1 − d)·θ after an update; `start` (the parameters before it) starts the average
  void UpdateAverage(const std::vector<torch::Tensor>& start) {
    torch::NoGradGuard no_grad;
    const double d = ppo.ema_decay;
    if (ema.empty()) {
      for (const torch::Tensor& p : start) ema.push_back(p.clone());
    }
    for (size_t i = 0; i < params.size(); ++i) ema[i].mul_(d).add_(params[i].detach(), 1.0 - d);
  }
};

Agent::Agent(const NetworkOptions& network, const PpoOptions& ppo, const NetworkInput& input,
             uint64_t init_seed)
    : impl_(std::make_unique<Impl>()) {
  impl_->ppo = ppo;
  impl_->net = ActorCritic(network, input);
  std::mt19937_64 rng(init_seed);
  impl_->net->Initialize(rng);
  for (const auto& item : impl_->net->named_parameters()) {
    impl_->names.push_back("net." + item.key());
    impl_->params.push_back(item.value());
    impl_->is_trunk.push_back(item.key().rfind("conv", 0) == 0);
    impl_->is_critic.push_back(item.key().rfind("critic.", 0) == 0);
    impl_->is_fresh.push_back(false);
  }
  impl_->ResetOptimizer();
}

Agent::~Agent() = default;

void Agent::SetThreads(int threads) { torch::set_num_threads(threads); }

const NetworkInput& Agent::input() const { return impl_->net->input; }

NetworkSummary Agent::Describe() const { return impl_->net->Describe(); }

std::array<float, 2> Agent::log_std() const {
  const torch::Tensor s = impl_->net->log_std.detach();
  return {s[0].item<float>(), s[1].item<float>()};
}

void Agent::Act(const float* images, const float* states, int batch, float* mean, float* value) {
  torch::InferenceMode inference;
  const NetworkInput& in = impl_->net->input;
  const torch::Tensor image_tensor = torch::from_blob(
      const_cast<float*>(images), {batch, in.channels, in.height, in.width}, torch::kFloat);
  torch::Tensor state_tensor;
  if (in.state_size > 0) {
    state_tensor =
        torch::from_blob(const_cast<float*>(states), {batch, in.state_size}, torch::kFloat);
  }
  const ActorCriticImpl::Output out = impl_->net->forward(image_tensor, state_tensor);
  const torch::Tensor m = out.mean.contiguous();
  const torch::Tensor v = out.value.contiguous();
  std::copy_n(m.data_ptr<float>(), batch * 2, mean);
  std::copy_n(v.data_ptr<float>(), batch, value);
}

LearnerStats Agent::Update(const RolloutView& r, const UpdateSchedule& schedule,
                           std::mt19937_64& rng,
                           const std::function<void(const GradientStepStats&)>& on_step) {
  Impl& im = *impl_;
  const NetworkInput& in = im.net->input;
  const int64_t k = r.size;
  ASL_DEMAND(k > 0);
  auto wrap = [&](const float* data, std::vector<int64_t> shape) {
    return torch::from_blob(const_cast<float*>(data), shape, torch::kFloat);
  };
  const torch::Tensor images = wrap(r.images, {k, in.channels, in.height, in.width});
  const torch::Tensor states =
      in.state_size > 0 ? wrap(r.states, {k, in.state_size}) : torch::Tensor();
  const torch::Tensor actions = wrap(r.actions, {k, 2});
  const torch::Tensor old_log_probs = wrap(r.log_probs, {k});
  const torch::Tensor returns = wrap(r.returns, {k});
  torch::Tensor advantages = wrap(r.advantages, {k});
  if (im.ppo.normalize_advantages && k > 1) {
    advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8);
  }

  LearnerStats stats;
  {
    const torch::Tensor old_values = wrap(r.values, {k});
    const double var_returns = returns.var().item<double>();
    stats.explained_variance =
        var_returns > 0 ? 1.0 - (returns - old_values).var().item<double>() / var_returns : 0.0;
  }

  // minibatch index lists: i.i.d. with repetition (data batch processing) or epochs
  std::vector<std::vector<int64_t>> minibatches;
  const int64_t size = std::min<int64_t>(im.ppo.minibatch_size, k);
  if (im.ppo.sampling == MinibatchSampling::kWithReplacement) {
    std::uniform_int_distribution<int64_t> pick(0, k - 1);
    for (int m = 0; m < im.ppo.num_minibatches; ++m) {
      std::vector<int64_t> indices(static_cast<size_t>(size));
      for (int64_t& index : indices) index = pick(rng);
      minibatches.push_back(std::move(indices));
    }
  } else {
    std::vector<int64_t> order(static_cast<size_t>(k));
    for (int e = 0; e < im.ppo.epochs; ++e) {
      for (int64_t i = 0; i < k; ++i) order[static_cast<size_t>(i)] = i;
      std::shuffle(order.begin(), order.end(), rng);
      for (int64_t begin = 0; begin < k; begin += size) {
        const int64_t end = std::min(k, begin + size);
        minibatches.emplace_back(order.begin() + begin, order.begin() + end);
      }
    }
  }

  // a blow-up anywhere in the update (a NaN reward, an overflowing ratio, weights gone bad in
  // an earlier minibatch) puts everything back as it was before the update
  const Impl::Saved before = im.Save();
  const std::vector<bool> frozen = im.Frozen(schedule);
  for (std::vector<int64_t>& indices : minibatches) {
    const torch::Tensor index =
        torch::from_blob(indices.data(), {static_cast<int64_t>(indices.size())}, torch::kLong);
    const ActorCriticImpl::Output out = im.net->forward(
        images.index_select(0, index), states.defined() ? states.index_select(0, index) : states);
    const PpoLossTerms loss =
        ComputePpoLoss(out.mean, im.net->log_std, out.value, actions.index_select(0, index),
                       old_log_probs.index_select(0, index), advantages.index_select(0, index),
                       returns.index_select(0, index), schedule.clip_epsilon, im.ppo.value_coef,
                       im.ppo.entropy_coef, im.ppo.action_bound_coef);
    for (torch::Tensor& p : im.params) {
      if (p.grad().defined()) p.mutable_grad().zero_();
    }
    loss.total.backward();
    // frozen parameters neither move nor count towards the clipped gradient norm
    for (size_t i = 0; i < im.params.size(); ++i) {
      if (frozen[i] && im.params[i].grad().defined()) im.params[i].mutable_grad().zero_();
    }
    const double max_norm = im.ppo.max_grad_norm > 0 ? im.ppo.max_grad_norm : 1e30;
    const double grad_norm = torch::nn::utils::clip_grad_norm_(im.params, max_norm);
    const double total = loss.total.item<double>();
    stats.samples += static_cast<int64_t>(indices.size());
    // a numerical blow-up stops the update: restore, report, never apply
    if (!std::isfinite(total) || !std::isfinite(grad_norm)) {
      im.Restore(before);
      stats.nan_restored = true;
      stats.undone_steps = stats.gradient_steps;
      break;
    }
    im.adam.Step(im.params, frozen, schedule.learning_rate, im.ppo.adam_beta1, im.ppo.adam_beta2,
                 im.ppo.adam_epsilon);
    ++stats.gradient_steps;
    GradientStepStats step;
    step.step = stats.gradient_steps;
    step.steps_in_update = static_cast<int>(minibatches.size());
    step.policy_loss = loss.policy.item<double>();
    step.value_loss = loss.value.item<double>();
    step.entropy = loss.entropy.item<double>();
    step.approx_kl = loss.approx_kl.item<double>();
    step.grad_norm = grad_norm;
    stats.policy_loss += step.policy_loss;
    stats.value_loss += step.value_loss;
    stats.entropy += step.entropy;
    stats.approx_kl += step.approx_kl;
    stats.clip_fraction += loss.clip_fraction.item<double>();
    stats.grad_norm += grad_norm;
    if (on_step) on_step(step);
  }
  if (stats.gradient_steps > 0) {
    const double n = stats.gradient_steps;
    stats.policy_loss /= n;
    stats.value_loss /= n;
    stats.entropy /= n;
    stats.approx_kl /= n;
    stats.clip_fraction /= n;
    stats.grad_norm /= n;
  }
  if (stats.nan_restored) stats.gradient_steps = 0;
  if (im.ppo.ema_decay > 0 && !stats.nan_restored) im.UpdateAverage(before.params);
  return stats;
}

std::vector<NamedTensor> Agent::ExportTensors(bool include_optimizer) const {
  const Impl& im = *impl_;
  std::vector<NamedTensor> out;
  for (size_t i = 0; i < im.params.size(); ++i) out.push_back(ToNamed(im.names[i], im.params[i]));
  if (include_optimizer) {
    for (size_t i = 0; i < im.params.size(); ++i) {
      out.push_back(ToNamed("adam.m." + im.names[i], im.adam.m[i]));
      out.push_back(ToNamed("adam.v." + im.names[i], im.adam.v[i]));
      NamedTensor step;
      step.name = "adam.step." + im.names[i];
      step.shape = {1};
      step.values = {static_cast<float>(im.adam.steps[i])};
      out.push_back(std::move(step));
    }
    for (size_t i = 0; i < im.ema.size(); ++i) {
      out.push_back(ToNamed(kAverageTensorPrefix + im.names[i], im.ema[i]));
    }
  }
  return out;
}

void Agent::ImportTensors(const std::vector<NamedTensor>& tensors, const std::string& source) {
  Impl& im = *impl_;
  std::map<std::string, const NamedTensor*> by_name;
  for (const NamedTensor& t : tensors) by_name[t.name] = &t;
  auto find = [&](const std::string& name, const torch::Tensor& target,
                  bool required) -> const NamedTensor* {
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      if (!required) return nullptr;
      throw InputError(source + ": tensor '" + name +
                       "' is missing (the checkpoint was written for a different network; check "
                       "--algo and the observation options)");
    }
    const std::vector<int64_t> expected(target.sizes().begin(), target.sizes().end());
    if (it->second->shape != expected) {
      throw InputError(source + ": tensor '" + name + "' has shape " +
                       ShapeText(it->second->shape) + " but the network expects " +
                       ShapeText(expected) +
                       " (the checkpoint was written with other network or observation options)");
    }
    return it->second;
  };
  // check everything before changing anything, so a failed load leaves the agent intact
  const bool has_optimizer = by_name.count("adam.m." + im.names.front()) != 0;
  const bool has_average = by_name.count(kAverageTensorPrefix + im.names.front()) != 0;
  std::vector<const NamedTensor*> found;
  std::vector<const NamedTensor*> averages;
  for (size_t i = 0; i < im.params.size(); ++i) {
    found.push_back(find(im.names[i], im.params[i], true));
    if (has_optimizer) {
      found.push_back(find("adam.m." + im.names[i], im.adam.m[i], true));
      found.push_back(find("adam.v." + im.names[i], im.adam.v[i], true));
      found.push_back(find("adam.step." + im.names[i], torch::zeros({1}), true));
    }
    if (has_average)
      averages.push_back(find(kAverageTensorPrefix + im.names[i], im.params[i], true));
  }
  for (const NamedTensor& t : tensors) {
    const bool is_average = t.name.rfind(kAverageTensorPrefix, 0) == 0;
    const std::string name = is_average ? t.name.substr(kAverageTensorPrefix.size()) : t.name;
    if (name.rfind("net.", 0) == 0 &&
        std::find(im.names.begin(), im.names.end(), name) == im.names.end()) {
      throw InputError(source + ": tensor '" + t.name +
                       "' does not exist in this network (the checkpoint was written for a "
                       "different --algo or network options)");
    }
  }
  size_t next = 0;
  for (size_t i = 0; i < im.params.size(); ++i) {
    CopyInto(im.params[i], *found[next++]);
    if (has_optimizer) {
      CopyInto(im.adam.m[i], *found[next++]);
      CopyInto(im.adam.v[i], *found[next++]);
      im.adam.steps[i] = static_cast<int64_t>(found[next++]->values[0]);
    }
  }
  im.ema.clear();
  for (size_t i = 0; i < averages.size(); ++i) {
    im.ema.push_back(im.params[i].detach().clone());
    CopyInto(im.ema[i], *averages[i]);
  }
  if (!has_optimizer) im.ResetOptimizer();
}

TransferReport Agent::TransferFrom(const std::vector<NamedTensor>& tensors,
                                   const TransferFrames& frames, double source_weight,
                                   const std::vector<std::string>& fresh) {
  Impl& im = *impl_;
  TransferReport report =
      CopyMatchingTensors(im.names, im.params, tensors, frames, source_weight, fresh);
  im.ResetOptimizer();
  return report;
}

void Agent::SetFreshTensors(const std::vector<std::string>& fresh) {
  Impl& im = *impl_;
  const std::set<std::string> named = ResolveFreshTensors(im.names, fresh);
  for (size_t i = 0; i < im.names.size(); ++i) im.is_fresh[i] = named.count(im.names[i]) > 0;
}

double MeasureMatmulGflops(int threads, int size, double min_seconds) {
  torch::InferenceMode inference;
  const int previous = torch::get_num_threads();
  torch::set_num_threads(threads);
  std::mt19937_64 rng(7);
  torch::Tensor a = torch::empty({size, size});
  torch::Tensor b = torch::empty({size, size});
  OrthogonalInit(a, 1.0, rng);
  OrthogonalInit(b, 1.0, rng);
  torch::Tensor c = torch::mm(a, b);  // warm-up
  int repetitions = 0;
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0.0;
  while (seconds < min_seconds) {
    c = torch::mm(a, b);
    ++repetitions;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  torch::set_num_threads(previous);
  return 2.0 * double(size) * size * size * repetitions / seconds / 1e9;
}

}  // namespace asl::rl::internal
