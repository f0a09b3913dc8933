#pragma once

#include <filesystem>
#include <memory>

#include "rl/checkpoint.h"
#include "rl/env.h"
#include "rl/network.h"
#include "rl/options.h"
#include "rl/trainer.h"

/// @file
/// One interface over the two trainers, so that the CLI and the GUI train any `--algo`
/// without knowing which algorithm runs: rppo / ppo / conv go to rl::Trainer (PPO), d3qn to
/// rl::D3qnTrainer (dueling double DQN). Both write the same run folder (checkpoint.ckpt,
/// episodes.csv with the same columns, updates.csv with their own columns), call the same
/// callbacks and honour the same pause / stop / resume contract; see rl/trainer.h for the
/// threading rules, which hold for both.

namespace asl::rl {

/// A training run of either algorithm. Not copyable; destroying it stops and joins a run
/// started with Start().
class TrainingRun {
 public:
  virtual ~TrainingRun() = default;

  /// Trains until total_steps or RequestStop(), then writes the checkpoint. Blocks.
  virtual RunSummary Run() = 0;
  virtual void Start() = 0;                       ///< Run() on an internal thread
  virtual RunSummary Wait() = 0;                  ///< joins Start(); rethrows its exception
  virtual RunSummary Stop() = 0;                  ///< RequestStop() then Wait()
  virtual void Pause() = 0;                       ///< thread-safe
  virtual void Continue() = 0;                    ///< thread-safe
  virtual void RequestStop() = 0;                 ///< thread-safe
  virtual bool paused() const = 0;                ///< thread-safe
  virtual TrainingProgress progress() const = 0;  ///< at the last completed update (thread-safe)
  /// The options in force (after a resume: those of the checkpoint).
  virtual const TrainerOptions& options() const = 0;
  virtual const NetworkInput& network_input() const = 0;
  virtual NetworkSummary network_summary() const = 0;
  virtual const TransferReport& transfer_report() const = 0;
  virtual bool resumed() const = 0;
  /// Writes the state at the last completed update. @pre not running.
  virtual void SaveCheckpoint(const std::filesystem::path& path) const = 0;
};

/// The trainer for `options.network.algo`: rl::Trainer for rppo, ppo and conv, rl::D3qnTrainer
/// for d3qn. For d3qn, `callbacks.on_update` receives the UpdateStats view of each update
/// record: `value_loss` is the TD (Huber) loss, `clip_epsilon` the exploration ε, and the
/// PPO-only fields (policy_loss, entropy, approx_kl, clip_fraction, explained_variance) are 0;
/// D3qnTrainer's own D3qnUpdateStats callback has every field under its own name.
/// @throws InputError as the chosen trainer's constructor.
std::unique_ptr<TrainingRun> MakeTrainingRun(const TrainerOptions& options, EnvFactory make_env,
                                             TrainerCallbacks callbacks = {});

}  // namespace asl::rl
