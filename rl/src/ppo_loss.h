#pragma once

// Private: the PPO-clip loss (eq. 4-5 of the paper) in torch.

#include <torch/torch.h>

namespace asl::rl::internal {

struct PpoLossTerms {
  torch::Tensor total;          ///< policy + c₁·value − c₂·entropy + c_b·bound (scalar)
  torch::Tensor policy;         ///< −mean(min(r·A, clip(r, 1−ε, 1+ε)·A))
  torch::Tensor value;          ///< mean((V − R)²)
  torch::Tensor entropy;        ///< Gaussian entropy, summed over action dims
  torch::Tensor bound;          ///< mean over samples of Σ_d max(|mean_d| − 1, 0)²
  torch::Tensor approx_kl;      ///< mean((r − 1) − log r), no gradient
  torch::Tensor clip_fraction;  ///< mean(|r − 1| > ε), no gradient
};

/// log N(actions; mean, exp(log_std)²) per sample: (B, D), (D), (B, D) -> (B).
torch::Tensor GaussianLogProb(const torch::Tensor& mean, const torch::Tensor& log_std,
                              const torch::Tensor& actions);

/// The clipped-surrogate loss. Shapes: mean (B, D), log_std (D), value (B), actions (B, D),
/// old_log_probs (B), advantages (B, already normalised if wanted), returns (B).
/// action_bound_coef: c_b of PpoOptions::action_bound_coef.
PpoLossTerms ComputePpoLoss(const torch::Tensor& mean, const torch::Tensor& log_std,
                            const torch::Tensor& value, const torch::Tensor& actions,
                            const torch::Tensor& old_log_probs, const torch::Tensor& advantages,
                            const torch::Tensor& returns, double clip_epsilon, double value_coef,
                            double entropy_coef, double action_bound_coef);

}  // namespace asl::rl::internal
