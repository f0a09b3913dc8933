#pragma once

// Private: the actor-critic network with its optimiser, behind a torch-free interface so that
// only agent.cpp and network.cpp pay for including torch.

#include <array>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rl/checkpoint.h"
#include "rl/network.h"
#include "rl/options.h"
#include "rl/trainer.h"

namespace asl::rl::internal {

/// K samples of a rollout, as flat arrays (not owned; valid during Agent::Update).
struct RolloutView {
  int size = 0;                       ///< K
  const float* images = nullptr;      ///< (K, C, H, W)
  const float* states = nullptr;      ///< (K, S), or null when S = 0
  const float* actions = nullptr;     ///< (K, 2) unclipped samples
  const float* log_probs = nullptr;   ///< (K) log π_old(a|s)
  const float* advantages = nullptr;  ///< (K) GAE advantages (not normalised)
  const float* returns = nullptr;     ///< (K) value targets
  const float* values = nullptr;      ///< (K) V_old(s), for the explained variance
};

/// What changes from one update to the next.
struct UpdateSchedule {
  double clip_epsilon = 0.2;
  double learning_rate = 3e-4;
  bool freeze_trunk = false;  ///< leave the convolutional trunk untouched (transfer warm-up)
  /// train only the critic's MLP (TransferOptions::critic_warmup_updates): everything the
  /// policy's output depends on stays untouched
  bool critic_only = false;
  /// train only the critic's MLP and the tensors Agent::SetFreshTensors names
  /// (TransferOptions::fresh_only_updates): the trunk and every copied policy tensor stay
  bool fresh_only = false;
};

/// Averages over the gradient steps of one update.
struct LearnerStats {
  double policy_loss = 0.0;
  double value_loss = 0.0;
  double entropy = 0.0;
  double approx_kl = 0.0;           ///< mean of (r − 1) − log r, r the probability ratio
  double clip_fraction = 0.0;       ///< fraction of samples with |r − 1| > ε
  double grad_norm = 0.0;           ///< before clipping
  double explained_variance = 0.0;  ///< 1 − Var(R − V_old)/Var(R) over the rollout
  int gradient_steps = 0;           ///< applied and kept (0 when nan_restored)
  int64_t samples = 0;              ///< samples through forward + backward
  /// A loss or gradient norm was not finite: the update stopped at that minibatch and the
  /// weights and Adam state were restored, bit for bit, to what they were before the update.
  /// The loss averages above are then those of the minibatches before the blow-up.
  bool nan_restored = false;
  int undone_steps = 0;  ///< gradient steps applied before the blow-up, then undone
};

class Agent {
 public:
  /// Builds and initialises (orthogonally, from `init_seed`) the network for `input`.
  Agent(const NetworkOptions& network, const PpoOptions& ppo, const NetworkInput& input,
        uint64_t init_seed);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// Batched inference without gradients: mean (B, 2) and value (B) into the outputs.
  void Act(const float* images, const float* states, int batch, float* mean, float* value);

  /// The state-independent log-std of the Gaussian.
  std::array<float, 2> log_std() const;

  /// One PPO update over `rollout` (minibatches drawn with `rng`). A non-finite loss or
  /// gradient norm stops it and restores the state from before it (LearnerStats::nan_restored).
  /// `on_step`, when set, gets each applied gradient step (`update` left 0 for the caller).
  LearnerStats Update(const RolloutView& rollout, const UpdateSchedule& schedule,
                      std::mt19937_64& rng,
                      const std::function<void(const GradientStepStats&)>& on_step = {});

  /// "net.*" parameters and, with `include_optimizer`, the training state: "adam.*" and, once a
  /// run with PpoOptions::ema_decay has updated, the moving average ("ema.net.*").
  std::vector<NamedTensor> ExportTensors(bool include_optimizer) const;

  /// Loads every "net.*" (and, when present, "adam.*" and "ema.net.*") tensor, demanding exact
  /// names and shapes. Without "ema.net.*" the moving average starts again at the next update.
  /// @throws InputError "<source>: tensor '<name>' ..." on the first mismatch.
  void ImportTensors(const std::vector<NamedTensor>& tensors, const std::string& source);

  /// Copies the "net.*" tensors whose name and shape match, and inflates the first convolution of a
  /// source with fewer stacked frames (`frames`, rl/checkpoint.h); resets the optimiser.
  /// Each copied tensor but the log-std is blended with its fresh initialisation:
  /// source_weight * source + (1 - source_weight) * fresh (TransferOptions::source_weight).
  /// The tensors `fresh` names keep their initialisation instead (CopyMatchingTensors;
  /// FreshTensors(TransferOptions)).
  TransferReport TransferFrom(const std::vector<NamedTensor>& tensors,
                              const TransferFrames& frames = {}, double source_weight = 1.0,
                              const std::vector<std::string>& fresh = {});

  /// The tensors an update with UpdateSchedule::fresh_only trains besides the critic: each
  /// entry a tensor's name or its module's, as TransferFrom's `fresh` (none before this call).
  /// @throws InputError "transfer.fresh_tensors: ..." for an entry that names no tensor.
  void SetFreshTensors(const std::vector<std::string>& fresh);

  NetworkSummary Describe() const;
  const NetworkInput& input() const;

  /// Sets torch's intra-op thread count (process-wide).
  static void SetThreads(int threads);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// GFLOP/s of an n×n float torch::mm on `threads` threads, timed for >= min_seconds.
double MeasureMatmulGflops(int threads, int size, double min_seconds);

}  // namespace asl::rl::internal
