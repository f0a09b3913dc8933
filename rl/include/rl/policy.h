#pragma once

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "rl/checkpoint.h"
#include "rl/env.h"
#include "rl/network.h"
#include "rl/options.h"

/// @file
/// A trained policy loaded from a checkpoint, for evaluation and for driving the robot in the
/// app. Torch-free interface; frame stacking is done inside, exactly as in training.

namespace asl::rl {

/// Which of a checkpoint's weights a Policy acts with.
enum class PolicyWeights {
  kTrained,  ///< the network as training left it ("net.*")
  kAverage,  ///< the moving average of its weights ("ema.net.*", PpoOptions::ema_decay)
};

/// "trained" or "moving average", as the JSON of `asl eval`, `explore` and `export-policy`
/// names them.
const char* ToString(PolicyWeights weights);

class Policy {
 public:
  /// Loads the network weights of `checkpoint` (the optimiser state is ignored).
  /// @throws InputError naming the file, or the tensor that does not fit; for kAverage also
  /// when the file keeps no average.
  static std::unique_ptr<Policy> Load(const std::filesystem::path& checkpoint,
                                      PolicyWeights weights = PolicyWeights::kTrained);
  ~Policy();
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;

  /// The observation an Env must produce for this policy (one frame).
  ObservationSpec env_spec() const;
  const TrainerOptions& options() const;     ///< the training options of the checkpoint
  const TrainingProgress& progress() const;  ///< how far training got
  /// The env its checkpoint carries (Checkpoint::env, an exported policy's); null when none.
  const nlohmann::json& stored_env() const;
  NetworkSummary network_summary() const;
  /// True when the file keeps a moving average of its weights, which PolicyWeights::kAverage
  /// loads (a run trained with PpoOptions::ema_decay > 0), whichever weights this one acts with.
  bool has_average() const;
  /// The weights this one acts with (as loaded).
  PolicyWeights weights() const;

  /// Forgets the frame stack; call at the start of every episode.
  void Reset();

  /// The action for `obs` (the Env's latest observation). Deterministic: the mean action
  /// (evaluate with this, as the prototype showed sampled actions collide far more often), or
  /// for a d3qn policy the discrete action of largest Q (`Action::discrete`).
  /// With `rng` not null: a sample from the Gaussian, for stochastic evaluation; for d3qn an
  /// ε-greedy action with the ε training ended at (`d3qn.epsilon_final`).
  /// Not thread-safe (one Policy per thread).
  /// @throws InputError when `obs` does not have the sizes of env_spec().
  Action Act(const Observation& obs, std::mt19937_64* rng = nullptr);

  /// The critic's value of the last observation given to Act() (d3qn: max_a Q).
  double last_value() const;

  /// Discrete actions of a d3qn policy (its Q head's outputs); 0 for continuous policies.
  int num_discrete_actions() const;
  /// d3qn: Q(s, ·) of the last observation given to Act(); empty for continuous policies.
  const std::vector<float>& last_q_values() const;

 private:
  Policy();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asl::rl
