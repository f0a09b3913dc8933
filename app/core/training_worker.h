#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <mutex>

#include "rl/exploration_run.h"
#include "rl/trainer.h"
#include "sim/world_spec.h"

/// @file
/// Training off the GUI thread: a Qt Core object whose Run() (called on a worker thread)
/// builds the rl::Trainer for an exploration run and trains; the trainer's per-episode and
/// per-update callbacks (on the training thread) copy their stats into queued signals. Stop()
/// from any thread ends the run within one update; the trainer writes its checkpoint on stop.

namespace asl::app {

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

 signals:
  void Episode(asl::rl::EpisodeStats stats);
  void Update(asl::rl::UpdateStats stats);
  /// The run ended; `checkpoint` is the file written (empty on error), `error` empty on success.
  void Finished(QString checkpoint, bool stopped, QString error);

 private:
  sim::WorldSpec world_;
  rl::ExplorationRun run_;
  std::mutex mutex_;
  rl::Trainer* trainer_ = nullptr;  ///< guarded by mutex_; set while Run() trains
  bool stop_ = false;               ///< guarded by mutex_
  bool paused_ = false;             ///< guarded by mutex_
};

}  // namespace asl::app

Q_DECLARE_METATYPE(asl::rl::EpisodeStats)
Q_DECLARE_METATYPE(asl::rl::UpdateStats)
