#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>

#include "app/core/training_worker.h"

class QAction;
class QProgressBar;
class QThread;
class QWidget;

/// @file
/// Run ▸ Train: trains the current world on a worker thread and plots the run's own numbers
/// as they arrive (episode return with a moving average from the episode callbacks; policy and
/// value loss, entropy and ε from the update callbacks), with a progress bar and ETA in the
/// status bar. Closing the window while training asks, then stops (the trainer writes its
/// checkpoint) and joins.

namespace asl::app {

class MainWindow;
class PlotWidget;

/// The questions Train asks; the defaults are dialogs, tests replace them.
struct TrainPrompts {
  /// The run folder to train into; empty when cancelled.
  std::function<QString(QWidget*)> ask_run_folder;
  /// Whether to stop the training running (the window is closing).
  std::function<bool(QWidget*)> confirm_stop;
  std::function<void(QWidget*, const QString& title, const QString& message)> show_error;
};

/// What Train trains.
struct TrainOptions {
  rl::ExplorationEnvOptions env;     ///< the env (camera, rewards, episode length)
  rl::TrainerOptions trainer;        ///< algorithm, steps, PPO; run_dir is set by Train
  int moving_average_episodes = 20;  ///< window of the return's moving average
  int redraw_interval_ms = 33;       ///< the plots' redraw timer (~30 Hz)
};

/// Adds Run ▸ Train / Stop training and the training plots panel to a main window.
class TrainController : public QObject {
  Q_OBJECT

 public:
  TrainController(MainWindow* window, const TrainOptions& options = {}, TrainPrompts prompts = {});
  ~TrainController() override;

  /// Trains the current world into `run_folder` (created). False (error shown) when it cannot.
  bool StartTraining(const QString& run_folder);
  /// Stops the run (the trainer writes its checkpoint) and joins the thread.
  void StopTraining();
  bool running() const { return thread_ != nullptr; }

  PlotWidget* return_plot() const { return return_plot_; }
  PlotWidget* loss_plot() const { return loss_plot_; }
  /// The checkpoint of the last finished run (empty before).
  const QString& last_checkpoint() const { return last_checkpoint_; }

 signals:
  /// A run ended; `error` is empty on success.
  void TrainingFinished(QString checkpoint, bool stopped, QString error);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void OnEpisode(const rl::EpisodeStats& stats);
  void OnUpdate(const rl::UpdateStats& stats);
  void Join();

  MainWindow* window_;
  TrainOptions options_;
  TrainPrompts prompts_;
  PlotWidget* return_plot_ = nullptr;
  PlotWidget* loss_plot_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QAction* train_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  std::unique_ptr<TrainingWorker> worker_;
  QThread* thread_ = nullptr;
  QTimer redraw_timer_;
  QElapsedTimer clock_;
  std::vector<double> returns_;
  double return_sum_ = 0.0;  ///< over the last moving_average_episodes returns
  QString last_checkpoint_;
};

}  // namespace asl::app
