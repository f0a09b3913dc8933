#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <mutex>
#include <vector>

#include "rl/exploration_run.h"
#include "rl/training_run.h"
#include "sim/world_spec.h"

/// @file
/// Training off the GUI thread: a Qt Core object whose Run() (called on a worker thread)
/// builds the trainer (rl::MakeTrainingRun: PPO or D3QN) for an exploration run and trains; the
/// trainer's per-episode and per-update callbacks (on the training thread) copy their stats into
/// queued signals. Stop() from any thread ends the run within one update; the trainer writes its
/// checkpoint on stop.

namespace asl::app {

/// One control step of env 0 while training: the live trace the GUI plots while the envs
/// collect (the learner's gradient steps are the trace while they wait).
struct TrainingStep {
  int64_t step = 0;          ///< env 0's step count over the run, from 1
  double reward = 0.0;       ///< the step's reward
  double v_mps = 0.0;        ///< applied forward velocity (m/s)
  double omega_radps = 0.0;  ///< applied yaw rate (rad/s)
  bool episode_end = false;  ///< the episode ended with this step (collision or MAX_T)
};

/// Trains one exploration run. Create on the GUI thread, call Run() on a worker thread.
class TrainingWorker : public QObject {
  Q_OBJECT

 public:
  /// `run.trainer.run_dir` must be set: run.json, the checkpoint and the CSVs go there.
  TrainingWorker(sim::WorldSpec world, rl::ExplorationRun run);
  ~TrainingWorker() override;

  /// Blocks until the run ends (total steps, RequestStop or an error).
  void Run();
  /// Ends the run within one update (any thread; also before Run() started).
  void RequestStop();
  void SetPaused(bool paused);  ///< any thread
  const rl::ExplorationRun& run() const { return run_; }
  /// The steps env 0 took since the previous call, oldest first (at most kMaxLiveSteps: older
  /// ones are dropped when nobody collects them). Any thread; the GUI calls it from its timer.
  std::vector<TrainingStep> TakeLiveSteps();
  static constexpr size_t kMaxLiveSteps = 4096;
  /// The learner's gradient steps since the previous call, oldest first (PPO only; at most
  /// kMaxLiveSteps, as TakeLiveSteps): the live trace while the actors wait for the update.
  std::vector<rl::GradientStepStats> TakeGradientSteps();

 signals:
  /// The trainer is built and about to train. From a transfer source (fine-tuning) it copied
  /// `transfer_copied` tensors and left `transfer_skipped` as initialised; 0 and 0 otherwise.
  void Started(int transfer_copied, int transfer_skipped);
  void Episode(asl::rl::EpisodeStats stats);
  void Update(asl::rl::UpdateStats stats);
  /// The run ended; `checkpoint` is the file written (empty on error), `error` empty on success.
  void Finished(QString checkpoint, bool stopped, QString error);

 private:
  sim::WorldSpec world_;
  rl::ExplorationRun run_;
  std::mutex mutex_;
  rl::TrainingRun* trainer_ = nullptr;  ///< guarded by mutex_; set while Run() trains
  bool stop_ = false;                   ///< guarded by mutex_
  bool paused_ = false;                 ///< guarded by mutex_
  std::mutex live_mutex_;
  std::vector<TrainingStep> live_steps_;               ///< guarded by live_mutex_
  std::vector<rl::GradientStepStats> gradient_steps_;  ///< guarded by live_mutex_
};

}  // namespace asl::app

Q_DECLARE_METATYPE(asl::rl::EpisodeStats)
Q_DECLARE_METATYPE(asl::rl::UpdateStats)
