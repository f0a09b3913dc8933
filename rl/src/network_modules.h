#pragma once

// Private: libtorch modules of the actor-critic networks. Only a few TUs include this (each
// costs ~20 s to compile); everything outside rl/src speaks rl/network.h.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "rl/network.h"

namespace asl::rl::internal {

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

/// The shared convolutional trunk, relational block(s), and separate actor and critic MLPs.
class ActorCriticImpl : public torch::nn::Module {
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
  int conv1_h = 0, conv1_w = 0, conv2_h = 0, conv2_w = 0;  ///< feature-map sizes
  int entity_size = 0;   ///< channels (+2 coordinates when relational)
  int feature_size = 0;  ///< input size of the actor and critic MLPs
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
  torch::nn::Conv2d conv3_depthwise{nullptr}, conv3_pointwise{nullptr};  ///< rppo, ppo
  torch::nn::Conv2d conv3{nullptr};                                      ///< conv
  torch::nn::ModuleList relational{nullptr};
  torch::nn::Sequential actor{nullptr}, critic{nullptr};
  torch::Tensor log_std;
  torch::Tensor coordinates;  ///< (N, 2) buffer of entity (x, y)
};
TORCH_MODULE(ActorCritic);

}  // namespace asl::rl::internal
