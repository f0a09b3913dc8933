#pragma once

// Private: the D3QN learner (online and target dueling Q networks with their optimiser) behind
// a torch-free interface, so that only q_agent.cpp and network.cpp pay for including torch.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rl/checkpoint.h"
#include "rl/network.h"
#include "rl/options.h"

namespace asl::rl::internal {

/// A minibatch of transitions as flat arrays (not owned; valid during QAgent::Learn).
struct QBatchView {
  int size = 0;                        ///< B
  const float* images = nullptr;       ///< (B, C, H, W) stacked observation s
  const float* states = nullptr;       ///< (B, S), or null when S = 0
  const int64_t* actions = nullptr;    ///< (B) index of the action taken in s
  const float* rewards = nullptr;      ///< (B)
  const float* terminal = nullptr;     ///< (B) 1 for a true terminal s' (collision), else 0
  const float* next_images = nullptr;  ///< (B, C, H, W) s'
  const float* next_states = nullptr;  ///< (B, S), or null when S = 0
};

/// What one gradient step did.
struct QLearnerStats {
  double loss = 0.0;       ///< mean Huber TD loss
  double mean_q = 0.0;     ///< mean Q_online(s, a) of the batch
  double grad_norm = 0.0;  ///< before clipping
  bool skipped = false;    ///< the loss or gradient was not finite: nothing was applied
  int64_t samples = 0;     ///< B
};

class QAgent {
 public:
  /// Builds the online network (orthogonal initialisation from `init_seed`) and the target
  /// network as its copy. @throws InputError when the image is too small.
  QAgent(const NetworkOptions& network, const D3qnOptions& d3qn, const NetworkInput& input,
         uint64_t init_seed);
  ~QAgent();
  QAgent(const QAgent&) = delete;
  QAgent& operator=(const QAgent&) = delete;

  /// Batched greedy inference of the online network without gradients: Q values
  /// (batch, num_actions) into `q`.
  void Act(const float* images, const float* states, int batch, float* q);

  /// One gradient step on the Huber loss of Q_online(s, a) against the (double-)DQN target
  /// computed with the target network; the trunk is left untouched with `freeze_trunk`.
  QLearnerStats Learn(const QBatchView& batch, double learning_rate, bool freeze_trunk);

  /// θ' ← τθ + (1 − τ)θ'; τ = 1 is the hard copy.
  void UpdateTarget(double tau);

  /// "net.*" online parameters and, with `include_training_state`, "target.*" and "adam.*".
  std::vector<NamedTensor> ExportTensors(bool include_training_state) const;

  /// Loads every "net.*" tensor (exact names and shapes) and, when present, "target.*" and
  /// "adam.*" (a missing target becomes a copy of the online network, a missing optimiser
  /// state a fresh one). @throws InputError "<source>: tensor '<name>' ..." on a mismatch.
  void ImportTensors(const std::vector<NamedTensor>& tensors, const std::string& source);

  /// Copies the "net.*" tensors whose name and shape match (e.g. the trunk of a ppo
  /// checkpoint; a source with fewer stacked frames: see TransferFrames), sets the target to the
  /// result and resets the optimiser.
  /// Each copied tensor but the log-std is blended with its fresh initialisation:
  /// source_weight * source + (1 - source_weight) * fresh (TransferOptions::source_weight).
  /// The tensors `fresh` names keep their initialisation (TransferOptions::fresh_tensors).
  TransferReport TransferFrom(const std::vector<NamedTensor>& tensors,
                              const TransferFrames& frames = {}, double source_weight = 1.0,
                              const std::vector<std::string>& fresh = {});

  NetworkSummary Describe() const;
  const NetworkInput& input() const;
  int num_actions() const;

  /// Sets torch's intra-op thread count (process-wide).
  static void SetThreads(int threads);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asl::rl::internal
