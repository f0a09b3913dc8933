#pragma once

// Private: libtorch modules of the actor-critic and Q networks, and the tensor plumbing both
// agents share (Adam, named-tensor copies). Only a few TUs include this (each costs ~20 s to
// compile); everything outside rl/src speaks rl/network.h.

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "rl/checkpoint.h"
#include "rl/network.h"

namespace asl::rl::internal {

/// Adam (Kingma & Ba) with per-parameter step counts, so that parameters frozen for a while
/// (the trunk during a transfer warm-up) start with the right bias correction when released.
struct AdamState {
  std::vector<torch::Tensor> m, v;  ///< first and second moments, one per parameter
  std::vector<int64_t> steps;       ///< steps taken by each parameter

  /// Zero moments and steps for `params`.
  void Reset(const std::vector<torch::Tensor>& params);
  /// One step on every parameter with a gradient, except those marked `frozen`.
  void Step(const std::vector<torch::Tensor>& params, const std::vector<bool>& frozen,
            double learning_rate, double beta1, double beta2, double epsilon);
};

/// A float copy of `tensor` under `name`, for checkpoints.
NamedTensor ToNamed(const std::string& name, const torch::Tensor& tensor);
/// "[a, b, c]".
std::string ShapeText(const std::vector<int64_t>& shape);
/// Copies `source`'s values into `target` (same shape; the caller checked).
void CopyInto(torch::Tensor& target, const NamedTensor& source);

/// The names among `names` that the entries of `fresh` name: an entry is a tensor's name or its
/// module's ("net.actor.4" names "net.actor.4.weight" and "net.actor.4.bias").
/// @throws InputError "transfer.fresh_tensors: ..." for an entry that names no tensor, listing
///   the modules there are.
std::set<std::string> ResolveFreshTensors(const std::vector<std::string>& names,
                                          const std::vector<std::string>& fresh);

/// The transfer both agents share: copies into `params` (named `names`, "net.*") every source
/// tensor of the same name and shape, and inflates the first convolution ("net.conv1.weight")
/// of a source with fewer stacked frames (`frames`). Every copied tensor but "net.log_std" is
/// then blended with the value it had: source_weight * copy + (1 - source_weight) * before
/// (TransferOptions::source_weight; 1: a plain copy). The tensors `fresh` names are not
/// copied: they keep the target's initialisation and are reported skipped. Each entry of `fresh`
/// is resolved by ResolveFreshTensors (TransferOptions::fresh_tensors, and "net.log_std" for
/// reset_log_std), which throws for an entry that names no tensor. The caller resets its
/// optimiser.
TransferReport CopyMatchingTensors(const std::vector<std::string>& names,
                                   std::vector<torch::Tensor>& params,
                                   const std::vector<NamedTensor>& tensors,
                                   const TransferFrames& frames, double source_weight = 1.0,
                                   const std::vector<std::string>& fresh = {});

/// Orthogonal initialisation (Saxe et al.) from our own generator, so a run seed fixes the
/// weights without touching torch's global generator. Biases are zeroed by the caller.
void OrthogonalInit(torch::Tensor weight, double gain, std::mt19937_64& rng);

/// One relational block over entities x (B, N, D):
/// A = concat_h softmax(Q_h K_hᵀ / √d_k) V_h with Q_h = x W_q,h (likewise K, V);
/// y = LayerNorm(x + W₂ ReLU(W₁ A + b₁) + b₂).
class RelationalBlockImpl : public torch::nn::Module {
 public:
  RelationalBlockImpl(int entity_size, int heads, int key_size, int mlp_hidden);
  torch::Tensor forward(const torch::Tensor& x);
  void Initialize(std::mt19937_64& rng);

  int heads = 0;
  int key_size = 0;
  torch::nn::Linear query{nullptr}, key{nullptr}, value{nullptr};
  torch::nn::Linear mlp1{nullptr}, mlp2{nullptr};
  torch::nn::LayerNorm norm{nullptr};
};
TORCH_MODULE(RelationalBlock);

/// The convolutional trunk shared by every network: conv 8×8/4 → ReLU → conv 4×4/2 → ReLU →
/// (depthwise 3×3 → ReLU → pointwise 1×1, or a conventional 3×3 for `conv`) → ReLU.
/// A base of the network modules rather than a submodule of its own, so that its layers are
/// registered on the owner as "conv1", "conv2", "conv3*": checkpoints keep their tensor names,
/// and transfer by name copies the trunk between the actor-critic and the Q network.
struct ConvTrunk {
  /// Registers the layers on `owner` and computes the feature-map sizes.
  /// @throws InputError when the image is too small for the convolutions.
  void RegisterTrunk(torch::nn::Module& owner, const NetworkOptions& options,
                     const NetworkInput& input);
  /// images (B, C, H, W) -> features (B, conv3_channels, conv2_h, conv2_w), after the ReLU.
  torch::Tensor TrunkForward(const torch::Tensor& images);
  /// Orthogonal weights (gain √2), zero biases.
  void InitializeTrunk(std::mt19937_64& rng);
  /// Appends the trunk's rows (conv1, conv2, conv3*) to `summary.layers`.
  void DescribeTrunk(const NetworkOptions& options, const NetworkInput& input,
                     NetworkSummary& summary) const;

  int conv1_h = 0, conv1_w = 0, conv2_h = 0, conv2_w = 0;  ///< feature-map sizes
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::Conv2d conv3_depthwise{nullptr}, conv3_pointwise{nullptr};  ///< rppo, ppo, d3qn
  torch::nn::Conv2d conv3{nullptr};                                      ///< conv
};

/// Appends one row to `summary.layers` (weights and parameters counted from `module`, if any).
void AddLayerRow(NetworkSummary& summary, std::string name, std::string output,
                 const torch::nn::Module* module, int64_t flops);
/// Sums the rows into `summary.parameters` and `summary.flops`.
void TotalLayerRows(NetworkSummary& summary);

/// The shared convolutional trunk, relational block(s), and separate actor and critic MLPs.
class ActorCriticImpl : public torch::nn::Module, public ConvTrunk {
 public:
  ActorCriticImpl(const NetworkOptions& options, const NetworkInput& input);

  struct Output {
    torch::Tensor mean;   ///< (B, 2) action mean
    torch::Tensor value;  ///< (B) state value
  };
  /// images (B, C, H, W), states (B, S) or undefined when S = 0.
  Output forward(const torch::Tensor& images, const torch::Tensor& states);

  /// Orthogonal weights (gain √2 in hidden layers, 0.01 for the action mean, 1 for the value),
  /// zero biases, log_std = options.initial_log_std.
  void Initialize(std::mt19937_64& rng);

  /// The per-layer table (parameters counted from the modules, FLOPs from the shapes).
  NetworkSummary Describe() const;

  /// Parameters of the convolutional trunk (frozen during the first M transfer updates).
  std::vector<torch::Tensor> TrunkParameters() const;

  NetworkOptions options;
  NetworkInput input;
  int entity_size = 0;   ///< channels (+2 coordinates when relational)
  int feature_size = 0;  ///< input size of the actor and critic MLPs
  torch::nn::ModuleList relational{nullptr};
  torch::nn::Sequential actor{nullptr}, critic{nullptr};
  torch::Tensor log_std;
  torch::Tensor coordinates;  ///< (N, 2) buffer of entity (x, y)
};
TORCH_MODULE(ActorCritic);

/// Q(s, ·) = V(s) + A(s, ·) − mean_a A(s, a): the dueling combination (Wang et al. 2016).
/// value (B) or (B, 1), advantages (B, A) -> (B, A).
torch::Tensor CombineDueling(const torch::Tensor& value, const torch::Tensor& advantages);

/// The double-DQN target y = r + γ·(1 − terminal)·Q_target(s', argmax_a Q_online(s', a)) with
/// `double_q`, else r + γ·(1 − terminal)·max_a Q_target(s', a). rewards, terminal (B) (1 for
/// a true terminal state, 0 otherwise, also for a time-limit truncation), next_q_online and
/// next_q_target (B, A) -> (B), without gradient.
torch::Tensor DqnTargets(const torch::Tensor& rewards, const torch::Tensor& terminal,
                         const torch::Tensor& next_q_online, const torch::Tensor& next_q_target,
                         double gamma, bool double_q);

/// Mean Huber loss of `error` (quadratic within ±delta, linear outside, slope delta).
torch::Tensor HuberLoss(const torch::Tensor& error, double delta);

/// The D3QN network: the trunk (as `ppo`, features flattened) [+ state vector] → a value MLP
/// (hidden_sizes) → V(s), and a separate advantage MLP (hidden_sizes) → A(s, ·) over
/// options.num_actions actions; combined by CombineDueling (or the advantage stream alone is Q
/// when `dueling` is off). Layer names: conv*, "value.*", "advantage.*".
class DuelingQImpl : public torch::nn::Module, public ConvTrunk {
 public:
  DuelingQImpl(const NetworkOptions& options, const NetworkInput& input, bool dueling = true);

  /// images (B, C, H, W), states (B, S) or undefined when S = 0 -> Q values (B, num_actions).
  torch::Tensor forward(const torch::Tensor& images, const torch::Tensor& states);

  /// Orthogonal weights (gain √2 in hidden layers, 1 for V, 0.01 for A), zero biases.
  void Initialize(std::mt19937_64& rng);

  NetworkSummary Describe() const;

  NetworkOptions options;
  NetworkInput input;
  bool dueling = true;
  int feature_size = 0;                      ///< input size of the two MLPs
  torch::nn::Sequential value{nullptr};      ///< → 1 (registered only when dueling)
  torch::nn::Sequential advantage{nullptr};  ///< → num_actions
};
TORCH_MODULE(DuelingQ);

}  // namespace asl::rl::internal
