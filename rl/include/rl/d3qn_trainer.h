#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "rl/checkpoint.h"
#include "rl/env.h"
#include "rl/network.h"
#include "rl/options.h"
#include "rl/trainer.h"
#include "rl/training_run.h"

/// @file
/// The D3QN baseline of the paper: dueling double DQN over the Env's discrete (v, ω) actions,
/// with a replay buffer and a target network, on the same camera input, trunk and reward as
/// RPPO (options in D3qnOptions, rl/options.h).
///
/// Loop: every env step, one batched inference of Q_online over the N envs (skipped when every
/// env explores), an ε-greedy action per env (ε linear from epsilon_start to epsilon_final over
/// epsilon_decay_fraction·total_steps), the envs stepped in parallel by `actor_threads`, each
/// transition stored in the replay (frames once, as bytes). Once the replay holds warmup_steps
/// transitions, every train_every_steps env steps: gradient_steps steps of Adam on the mean
/// Huber loss of Q_online(s, a) against r + γ·(1 − terminal)·Q_target(s', argmax_a
/// Q_online(s', a)), on batch_size transitions drawn uniformly; the target network is copied
/// every target_update_every_steps env steps (or Polyak-averaged with target_tau). A collision
/// is terminal; the MAX_T time limit is not (its s' is bootstrapped).
///
/// One "update" is a chunk of steps_per_update env steps: one row of updates.csv, one
/// callback, the unit of checkpoint_every_updates and of transfer.freeze_trunk_updates.
///
/// Files in `run_dir` as rl::Trainer: checkpoint.ckpt (online and target weights, Adam state,
/// options, RNG states, progress; atomic, CRC-checked), episodes.csv (the same columns as PPO),
/// updates.csv (D3QN's own columns, see D3qnUpdateStats). The replay buffer is *not* saved: a
/// resumed run refills it (warmup_steps transitions with the current ε) before learning again.
///
/// Threading as rl::Trainer: construct and query from one thread; Run() blocks, Start() runs it
/// on an internal thread; Pause(), Continue(), RequestStop() and progress() are thread-safe;
/// callbacks run on the training thread. A stop takes effect at the next env step (the chunk
/// so far is recorded as a last, shorter update).

namespace asl::rl {

/// One update record (a chunk of steps_per_update env steps).
struct D3qnUpdateStats {
  int64_t update = 0;          ///< 1-based
  int64_t env_steps = 0;       ///< total after this update
  int64_t episodes = 0;        ///< total finished episodes
  double loss = 0.0;           ///< mean Huber TD loss of the chunk's gradient steps (NaN: none)
  double mean_q = 0.0;         ///< mean Q_online(s, a) of the sampled transitions (NaN: none)
  double epsilon = 0.0;        ///< ε of ε-greedy at the end of the chunk
  double learning_rate = 0.0;  ///< Adam step size used
  double grad_norm = 0.0;      ///< mean gradient norm before clipping
  int gradient_steps = 0;      ///< applied in this chunk
  int skipped_steps = 0;       ///< gradient steps skipped for a non-finite loss or gradient
  int target_updates = 0;      ///< hard target copies in this chunk (0 with Polyak averaging)
  int64_t replay_size = 0;     ///< transitions in the replay at the end of the chunk
  bool trunk_frozen = false;   ///< the conv trunk was frozen (transfer warm-up)
  double mean_return = 0.0;    ///< mean return of the episodes finished in the chunk (NaN: none)
  double steps_per_s = 0.0;    ///< env steps / (collection + learning) seconds of the chunk
  double collect_steps_per_s = 0.0;  ///< env steps / collection seconds of the chunk
  double learner_gflops = 0.0;       ///< counted learner FLOPs / learning seconds
};

/// Converts a D3QN record to the PPO record the generic callbacks take (see MakeTrainingRun).
UpdateStats ToUpdateStats(const D3qnUpdateStats& stats);

class D3qnTrainer final : public TrainingRun {
 public:
  /// Validates the options (network.algo must be d3qn, network.num_actions the Env's
  /// num_discrete_actions()), creates the N envs on their worker threads and the networks,
  /// then resumes from `run_dir/checkpoint.ckpt` (options.resume, when it exists; the network,
  /// observation, D3QN options and seed are then the checkpoint's), or copies matching tensors
  /// from `options.transfer.source_checkpoint`, or initialises from `options.seed`.
  /// `callbacks.on_update` gets ToUpdateStats of each record, `on_d3qn_update` the record.
  /// @throws InputError for bad options, a bad checkpoint, envs without discrete actions or
  /// with differing specs.
  D3qnTrainer(const TrainerOptions& options, EnvFactory make_env, TrainerCallbacks callbacks = {},
              std::function<void(const D3qnUpdateStats&)> on_d3qn_update = {});
  ~D3qnTrainer() override;
  D3qnTrainer(const D3qnTrainer&) = delete;
  D3qnTrainer& operator=(const D3qnTrainer&) = delete;

  RunSummary Run() override;
  void Start() override;
  RunSummary Wait() override;
  RunSummary Stop() override;
  void Pause() override;
  void Continue() override;
  void RequestStop() override;
  bool paused() const override;
  TrainingProgress progress() const override;
  const TrainerOptions& options() const override;
  const NetworkInput& network_input() const override;
  NetworkSummary network_summary() const override;
  const TransferReport& transfer_report() const override;
  bool resumed() const override;
  void SaveCheckpoint(const std::filesystem::path& path) const override;

  /// Transitions in the replay now (0 after construction, also after a resume).
  int64_t replay_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asl::rl
