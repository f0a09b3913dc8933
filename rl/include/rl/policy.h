#pragma once

#include <filesystem>
#include <memory>
#include <random>

#include "rl/checkpoint.h"
#include "rl/env.h"
#include "rl/network.h"
#include "rl/options.h"

/// @file
/// A trained policy loaded from a checkpoint, for evaluation and for driving the robot in the
/// app. Torch-free interface; frame stacking is done inside, exactly as in training.

namespace asl::rl {

class Policy {
 public:
  /// Loads the network weights of `checkpoint` (the optimiser state is ignored).
  /// @throws InputError naming the file, or the tensor that does not fit.
  static std::unique_ptr<Policy> Load(const std::filesystem::path& checkpoint);
  ~Policy();
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;

  /// The observation an Env must produce for this policy (one frame).
  ObservationSpec env_spec() const;
  const TrainerOptions& options() const;     ///< the training options of the checkpoint
  const TrainingProgress& progress() const;  ///< how far training got
  NetworkSummary network_summary() const;

  /// Forgets the frame stack; call at the start of every episode.
  void Reset();

  /// The action for `obs` (the Env's latest observation). Deterministic: the mean action
  /// (evaluate with this, as the prototype showed sampled actions collide far more often).
  /// With `rng` not null: a sample from the Gaussian, for stochastic evaluation.
  /// Not thread-safe (one Policy per thread).
  /// @throws InputError when `obs` does not have the sizes of env_spec().
  Action Act(const Observation& obs, std::mt19937_64* rng = nullptr);

  /// The critic's value of the last observation given to Act().
  double last_value() const;

 private:
  Policy();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asl::rl
