#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "app/core/training_worker.h"
#include "app/gui/train_dialogs.h"

class QAction;
class QProgressBar;
class QWidget;

/// @file
/// Run ▸ Train… / Fine-tune… / Stop training / Training settings…, File ▸ Overlay run… and
/// Save checkpoint…: trains on a worker thread and plots the run's own numbers as they arrive
/// (episode return with a moving average and the average instantaneous reward per episode from
/// the episode callbacks; policy and value loss, entropy and ε from the update callbacks, and
/// the losses of each minibatch while the learner works; env 0's reward and speed step by step),
/// with a progress bar and ETA in the status bar. A second run's episodes.csv can be overlaid (e.g.
/// transfer vs. from scratch). Closing the window while training asks, then stops (the trainer
/// writes its checkpoint) and joins.

namespace asl::app {

class LiveController;
class MainWindow;
class PlotWidget;

/// What Fine-tune… asks: the source checkpoint (by default the last policy trained on another
/// world), the budget and the run folder. The target is the world being edited.
struct FineTuneChoice {
  QString source_checkpoint;
  qint64 total_steps = 200'000;  ///< environment steps, summed over envs
  QString run_folder;
};

/// The questions the training actions ask; the defaults are dialogs, tests replace them.
struct TrainPrompts {
  /// The Train dialog: what to train; nullopt when cancelled.
  std::function<std::optional<TrainSetup>(QWidget*, const TrainSetup& defaults,
                                          const QString& current_world)>
      ask_train_setup;
  /// The hyperparameters (the dialog validates them); nullopt when cancelled.
  std::function<std::optional<rl::TrainerOptions>(QWidget*, const rl::TrainerOptions& current)>
      ask_trainer_options;
  /// Fine-tune: source, budget and run folder; nullopt when cancelled.
  std::function<std::optional<FineTuneChoice>(QWidget*, const FineTuneChoice& defaults)>
      ask_finetune;
  /// A run folder to overlay; empty when cancelled.
  std::function<QString(QWidget*)> ask_overlay_folder;
  /// A file to save the checkpoint as; empty when cancelled.
  std::function<QString(QWidget*)> ask_save_checkpoint;
  /// Whether to stop the training running (the window is closing).
  std::function<bool(QWidget*)> confirm_stop;
  std::function<void(QWidget*, const QString& title, const QString& message)> show_error;
};

/// What Train trains, before the dialogs change it.
struct TrainOptions {
  rl::ExplorationEnvOptions env;  ///< the env (camera, rewards, episode length)
  /// Algorithm, steps, PPO; run_dir is set by Train. The Training settings dialog's remembered
  /// values replace the hyperparameters when the window's settings have them.
  rl::TrainerOptions trainer;
  int moving_average_episodes = 20;  ///< window of the return's moving average
  int redraw_interval_ms = 33;       ///< the plots' coalescing redraw timer (~30 Hz)
  size_t live_trace_steps = 600;     ///< env 0's last steps shown in the live plot
};

/// One row of a run's episodes.csv (the columns the plots use).
struct EpisodeRow {
  int64_t episode = 0;  ///< 0-based
  double episode_return = 0.0;
  int length = 0;  ///< steps
};

/// Reads a run's episodes.csv (written by rl::Trainer). @throws InputError naming the file and
/// the line when it cannot be read or a row is malformed.
std::vector<EpisodeRow> ReadEpisodesCsv(const std::filesystem::path& path);

/// A finished run, as remembered in the settings (the Fine-tune default).
struct FinishedRun {
  QString checkpoint;  ///< the checkpoint file
  QString world;       ///< the world file it was trained on (empty: an unsaved world)
};

/// Adds the training actions and the training plots panel to a main window.
class TrainController : public QObject {
  Q_OBJECT

 public:
  TrainController(MainWindow* window, const TrainOptions& options = {}, TrainPrompts prompts = {});
  ~TrainController() override;

  /// Trains the current world from scratch with the current options into `run_folder`.
  /// False (error shown) when it cannot start.
  bool StartTraining(const QString& run_folder);
  /// Trains as the Train dialog says (algorithm, steps, world, seed, observation, folder).
  bool StartTraining(const TrainSetup& setup);
  /// Fine-tunes `choice.source_checkpoint` on the current world (transfer learning, as
  /// `asl finetune`: the source's network, observations and env, its matching tensors copied).
  bool StartFineTune(const FineTuneChoice& choice);
  /// Stops the run (the trainer writes its checkpoint) and joins the thread.
  void StopTraining();
  bool running() const { return thread_.joinable(); }

  /// Draws the episodes.csv of `run_folder` beside the live curves (return moving average and
  /// average instantaneous reward). False (error shown) when it cannot be read.
  bool OverlayRun(const QString& run_folder);
  /// Copies the checkpoint of the running or last run to `path` atomically. False (error
  /// shown) when there is none or it cannot be written.
  bool SaveCheckpoint(const QString& path);

  /// The hyperparameters in force (the settings dialog's).
  const rl::TrainerOptions& trainer_options() const { return options_.trainer; }
  /// Replaces the hyperparameters (validated; remembered). False (error shown) when invalid.
  bool SetTrainerOptions(const rl::TrainerOptions& options);
  /// The finished runs remembered in the settings, newest first.
  std::vector<FinishedRun> FinishedRuns() const;
  /// The newest finished run's checkpoint trained on a world other than the current one
  /// (empty when none): Fine-tune's default source.
  QString DefaultFineTuneSource() const;

  PlotWidget* return_plot() const { return return_plot_; }
  PlotWidget* reward_plot() const { return reward_plot_; }
  PlotWidget* loss_plot() const { return loss_plot_; }
  PlotWidget* live_plot() const { return live_plot_; }
  /// The checkpoint of the last finished run (empty before).
  const QString& last_checkpoint() const { return last_checkpoint_; }
  /// Redraw-timer ticks of the run in progress (or the last) that brought new env-0 steps
  /// (each repaints the live plot once).
  int live_data_ticks() const { return live_data_ticks_; }
  /// Redraw-timer ticks of the run that brought new data to at least one plot (env 0's steps,
  /// the learner's gradient steps, episodes or updates), and the longest time between two of
  /// them (ms): how steadily the plots move while training runs.
  int data_ticks() const { return data_ticks_; }
  qint64 longest_data_gap_ms() const { return longest_data_gap_ms_; }
  /// The run being trained, or the last one (options as given to the worker).
  const std::optional<rl::ExplorationRun>& last_run() const { return last_run_; }

 signals:
  /// The trainer is built: a fine-tune copied/skipped these many tensors (0, 0 from scratch).
  void TrainingStarted(int transfer_copied, int transfer_skipped);
  /// A run ended; `error` is empty on success.
  void TrainingFinished(QString checkpoint, bool stopped, QString error);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool Launch(rl::ExplorationRun run, const sim::WorldSpec& world, const QString& title);
  void CreateActions();
  void OnEpisode(const rl::EpisodeStats& stats);
  void OnUpdate(const rl::UpdateStats& stats);
  /// Takes the worker's queued stats into the plots and redraws them (the redraw timer).
  void OnTimer();
  void RememberRun(const QString& checkpoint, const QString& world);
  void ApplyOverlay();
  /// Joins the training thread, takes the last stats and resets the actions; false when the
  /// run was already joined (then it does nothing).
  bool Join();
  /// Join(), then reports the worker's outcome (status bar or error, TrainingFinished) once.
  void FinishRun(const QString& title);

  MainWindow* window_;
  TrainOptions options_;
  TrainPrompts prompts_;
  PlotWidget* return_plot_ = nullptr;
  PlotWidget* reward_plot_ = nullptr;
  PlotWidget* loss_plot_ = nullptr;
  PlotWidget* live_plot_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QAction* train_action_ = nullptr;
  QAction* finetune_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  QAction* settings_action_ = nullptr;
  std::unique_ptr<TrainingWorker> worker_;
  std::thread thread_;       ///< runs worker_->Run(); joined by Join and the destructor
  bool run_active_ = false;  ///< a run was launched and not joined yet
  QTimer redraw_timer_;
  QElapsedTimer clock_;
  std::vector<double> returns_;
  double return_sum_ = 0.0;  ///< over the last moving_average_episodes returns
  std::vector<double> rewards_;
  double reward_sum_ = 0.0;  ///< over the last moving_average_episodes average rewards
  int live_data_ticks_ = 0;
  int data_ticks_ = 0;
  qint64 longest_data_gap_ms_ = 0;
  QElapsedTimer last_data_tick_;  ///< since the last tick that drew new data
  int64_t total_steps_ = 0;       ///< of the run in progress (the progress bar's 100 %)
  QString run_world_;             ///< the world file of the run in progress
  QString last_checkpoint_;
  std::optional<rl::ExplorationRun> last_run_;
  // the overlaid run (kept across ClearPoints of a new run)
  QString overlay_name_;
  std::vector<QPointF> overlay_return_;
  std::vector<QPointF> overlay_reward_;
  int overlay_return_series_ = -1;
  int overlay_reward_series_ = -1;
};

/// After a run finishes, Run Active SLAM drives with its policy (Live's SetPolicy).
void ConnectTrainingToLive(TrainController* train, LiveController* live);

}  // namespace asl::app
