#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <thread>

#include "app/core/active_slam_worker.h"

class QAction;
class QLabel;
class QProgressBar;
class QWidget;

/// @file
/// The live side of the main window: Run Active SLAM and Teleop on a worker thread, and the
/// panels they feed (occupancy map, camera and lidar, velocity plots). The worker runs on a
/// std::thread; its frames arrive through its outbox (taken on its queued OutputReady()
/// notification); the newest is drawn on a ~30 Hz timer, so the GUI thread never steps the
/// simulator or the network and redraws at most 30 times a second.

namespace asl::app {

class CameraPanel;
class MainWindow;
class MapPanel;
class PlotWidget;
class View3dPanel;

/// The questions the live actions ask; the defaults are file dialogs and message boxes,
/// tests replace them.
struct LivePrompts {
  /// A policy checkpoint to run or load; empty when cancelled.
  std::function<QString(QWidget*)> ask_checkpoint;
  /// A folder to export into; empty when cancelled.
  std::function<QString(QWidget*)> ask_export_folder;
  /// Shows an error.
  std::function<void(QWidget*, const QString& title, const QString& message)> show_error;
};

/// Options of the live actions.
struct LiveOptions {
  ActiveSlamOptions session;       ///< the session (camera, lidar, SLAM, time limit, seed)
  bool real_time = true;           ///< initial state of Run ▸ Real time
  double teleop_speed_mps = 0.3;   ///< forward speed while ↑ is held (m/s)
  double teleop_turn_radps = 1.0;  ///< turn rate while ← or → is held (rad/s)
  int frame_interval_ms = 33;      ///< the redraw timer (~30 Hz)
};

/// Adds the live panels and the Run menu's session actions to a main window and runs
/// sessions. A child of the window; destroying it (with the window) stops and joins the worker.
class LiveController : public QObject {
  Q_OBJECT

 public:
  LiveController(MainWindow* window, const LiveOptions& options = {}, LivePrompts prompts = {});
  ~LiveController() override;

  /// Starts Active SLAM on the current world: the policy of `checkpoint` drives, or the arrow
  /// keys (teleop) when `checkpoint` is empty. Stops a running session first. Errors (bad
  /// checkpoint, world without a spawn) are shown and return false.
  bool StartSession(const QString& checkpoint);
  /// Makes `checkpoint` the policy Run Active SLAM drives with (File ▸ Load checkpoint…; on
  /// start the shipped assets/policies/*.ckpt). It is loaded once to check it: when that fails
  /// the error (naming the file) is shown, the previous policy stays, and it returns false.
  bool SetPolicy(const QString& checkpoint);
  /// The policy Run Active SLAM uses (empty: it asks for one).
  const QString& policy_path() const { return policy_path_; }
  /// True when that policy's file keeps a moving average of its weights: Run ▸ Moving average
  /// of the weights is enabled, and when checked the sessions act with the average.
  bool policy_has_average() const;
  /// Stops the running session and joins its thread (a no-op when none runs).
  void StopSession();
  bool running() const { return thread_.joinable(); }
  /// Pauses or resumes the running session.
  void SetPaused(bool paused);
  /// The teleop command (m/s, rad/s), as the arrow keys set it.
  void SetTeleopCommand(double v_mps, double omega_radps);
  /// Asks the worker to write the map files (map.pgm/yaml/png, CSVs, metrics) into `folder`;
  /// ExportFinished() reports the outcome.
  void ExportMap(const QString& folder);
  /// Writes the velocity plots as PNG and CSV into `folder` (velocity_linear.*,
  /// velocity_angular.*). @throws InputError when not writable.
  void ExportPlots(const QString& folder) const;

  MapPanel* map_panel() const { return map_panel_; }
  CameraPanel* camera_panel() const { return camera_panel_; }
  View3dPanel* view3d_panel() const { return view3d_panel_; }
  PlotWidget* linear_velocity_plot() const { return linear_plot_; }
  PlotWidget* angular_velocity_plot() const { return angular_plot_; }
  /// The newest frame received (null before the first).
  std::shared_ptr<const ActiveSlamFrame> latest_frame() const { return latest_; }
  /// How many frames were drawn (the timer's coalesced redraws).
  int drawn_frames() const { return drawn_frames_; }
  /// True when the panels show latest_frame() (the timer drew it), or there is none.
  bool latest_drawn() const { return latest_drawn_; }

 signals:
  /// An export requested by ExportMap finished; `error` is empty on success.
  void ExportFinished(QString folder, QString error);
  /// A session stopped by itself (time limit, coverage stalled) or failed.
  void SessionEnded(QString reason);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void CreateActions();
  void CreatePanels();
  /// Drains the worker's outbox: the new frame, finished exports, a failure.
  void TakeWorkerOutput();
  void OnFrame(std::shared_ptr<const ActiveSlamFrame> frame);
  void DrawLatest();
  void UpdateActions();
  void UpdateTeleopFromKeys();
  QString DefaultCheckpoint() const;
  void UpdateProgress();
  /// Checks and adopts `checkpoint`; the error message (naming the file), empty on success.
  QString LoadPolicy(const QString& checkpoint);
  /// The status bar's policy label: the file, which of its weights drive, and its env.
  void ShowPolicy();

  MainWindow* window_;
  LiveOptions options_;
  LivePrompts prompts_;
  MapPanel* map_panel_ = nullptr;
  CameraPanel* camera_panel_ = nullptr;
  View3dPanel* view3d_panel_ = nullptr;
  PlotWidget* linear_plot_ = nullptr;
  PlotWidget* angular_plot_ = nullptr;
  QAction* run_action_ = nullptr;
  QAction* teleop_action_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  QAction* real_time_action_ = nullptr;
  QAction* frontier_action_ = nullptr;  ///< Run ▸ Frontier guidance (checkable)
  /// Run ▸ Moving average of the weights (checkable; enabled when the policy keeps one)
  QAction* average_action_ = nullptr;
  QAction* export_map_action_ = nullptr;
  QAction* export_plots_action_ = nullptr;
  std::unique_ptr<ActiveSlamWorker> worker_;
  std::thread thread_;  ///< runs worker_->Run(); joined by StopSession and the destructor
  std::shared_ptr<const ActiveSlamFrame> latest_;
  bool latest_drawn_ = true;
  QTimer frame_timer_;
  QElapsedTimer fps_clock_;
  int drawn_frames_ = 0;
  int fps_frames_ = 0;
  double fps_ = 0.0;
  bool key_up_ = false, key_down_ = false, key_left_ = false, key_right_ = false;
  QString policy_path_;
  QString policy_env_text_;  ///< the env policy_path_ drives in, as DescribePolicyEnv says
  QAction* load_checkpoint_action_ = nullptr;
  QLabel* policy_label_ = nullptr;
  QProgressBar* progress_ = nullptr;  ///< the session's simulated time against its limit
  QElapsedTimer session_clock_;
  double session_max_time_s_ = 0.0;
  QString session_label_;
};

}  // namespace asl::app
