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
/// trainer's callbacks (on the training thread) queue their stats (episodes, updates, gradient
/// steps, env 0's steps) under a std::mutex, and the GUI takes them on its timer. The start and
/// the end of the run (TrainingOutcome) are kept the same way and announced by payload-free
/// signals. The data never crosses threads as queued signal arguments: a std::mutex of ours is
/// a hand-over ThreadSanitizer sees, Qt's event queue (an uninstrumented Qt's futex) is not.
/// RequestStop() from any thread ends the run within one update; the trainer writes its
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

/// How a run started and ended.
struct TrainingOutcome {
  bool started = false;      ///< the trainer was built and trains
  int transfer_copied = 0;   ///< tensors copied from a transfer source (fine-tuning), else 0
  int transfer_skipped = 0;  ///< tensors of the transfer source left as initialised, else 0
  bool finished = false;     ///< Run() ended: the fields below are set
  QString checkpoint;        ///< the checkpoint written (empty on error)
  bool stopped = false;      ///< ended by RequestStop before the total steps
  QString error;             ///< empty on success
};

/// Trains one exploration run. Create on the GUI thread (its signals then reach GUI-thread
/// receivers queued), call Run() on a worker thread (a std::thread: start and join visible to
/// ThreadSanitizer).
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
  /// The episodes that ended since the previous call, in the order the trainer reported them
  /// (all of them: the plots show every episode of episodes.csv). Any thread.
  std::vector<rl::EpisodeStats> TakeEpisodes();
  /// The updates since the previous call, oldest first (all of them). Any thread.
  std::vector<rl::UpdateStats> TakeUpdates();
  /// How the run started and ended so far (a copy). Any thread.
  TrainingOutcome outcome();

 signals:
  /// The trainer is built and about to train (outcome().started; the transfer counts there).
  void Started();
  /// Run() ended (outcome().finished); the last stats are queued before it.
  void Finished();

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
  std::vector<rl::EpisodeStats> episodes_;             ///< guarded by live_mutex_
  std::vector<rl::UpdateStats> updates_;               ///< guarded by live_mutex_
  TrainingOutcome outcome_;                            ///< guarded by live_mutex_
};

}  // namespace asl::app
