#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/core/active_slam_session.h"
#include "mapping/occupancy_grid.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/rasterizer.h"
#include "sim/render_scene.h"

/// @file
/// The Active SLAM session on a worker thread: a Qt Core object that owns an
/// ActiveSlamSession and steps it in Run() (called on a worker thread). What the GUI shows
/// (map, camera image, scan, new steps), finished exports and a failure go into the worker's
/// outbox, a std::mutex-guarded value the GUI drains with TakeOutput() when the payload-free
/// OutputReady() signal (queued) tells it to. The hand-over is a std::mutex that
/// ThreadSanitizer sees, not Qt's event queue (whose lock an uninstrumented Qt hides). The GUI
/// thread never touches the session; it only sets atomics (pause, stop, teleop command) and
/// queues exports, which the worker serves between steps.

namespace asl::app {

/// What the GUI draws after some steps: values, owned by the frame.
struct ActiveSlamFrame {
  double time_s = 0.0;                      ///< simulated time (s)
  int step_count = 0;                       ///< control steps so far
  double steps_per_s = 0.0;                 ///< control steps per wall-clock second
  mapping::MapSnapshot map;                 ///< the SLAM's best map, trajectory and particles
  std::vector<sim::Pose2> true_trajectory;  ///< ground truth, one pose per step
  std::vector<ActiveSlamStep> new_steps;    ///< the steps since the previous frame, in order
  sim::RgbdImage camera;                    ///< the robot camera's last image
  sim::LaserScan scan;                      ///< the last lidar scan
  /// Where the frontier guidance steers (map frame); `found` is false without guidance, in
  /// teleop and once nothing reachable is left unmapped.
  mapping::FrontierGuidance frontier;
  sim::Pose2 X_WR;          ///< ground-truth robot pose (m, rad)
  sim::RgbdImage view;      ///< the 3D view (viewer camera), robot included
  bool done = false;        ///< the session stopped by itself
  std::string stop_reason;  ///< why, when done
  /// The worker holds (paused): the frame it publishes when a pause takes effect (a step in
  /// flight when the pause was asked for finishes first). No step follows until it resumes.
  bool paused = false;
};

/// An export the worker finished.
struct ActiveSlamExport {
  QString folder;  ///< as given to RequestExport
  QString error;   ///< empty on success
};

/// What the worker handed out since the GUI last took it.
struct ActiveSlamWorkerOutput {
  /// The newest frame (null when none): when the GUI did not take the frames before it, their
  /// new_steps are prepended to its own, so every step reaches the GUI exactly once, in order.
  std::shared_ptr<const ActiveSlamFrame> frame;
  std::vector<ActiveSlamExport> exports;  ///< in the order they finished
  std::optional<QString> failure;         ///< stepping failed (the session is unusable)
};

/// Where the 3D view looks from: orbiting a point, or following the robot.
struct ViewerView {
  bool follow_robot = false;
  sim::OrbitView orbit;
  sim::FollowView follow;
};

/// How the worker paces the session.
struct ActiveSlamWorkerOptions {
  sim::ViewerOptions viewer{.width = 480, .height = 360};  ///< the 3D view's image
  bool real_time = true;               ///< sleep so simulated time follows wall-clock time
  double frame_period_s = 1.0 / 30.0;  ///< at most one frame per this wall-clock time (s)
};

/// Steps an ActiveSlamSession on a worker thread. Create it on the GUI thread (it keeps that
/// thread's affinity: OutputReady() reaches GUI-thread receivers queued), call Run() on a
/// std::thread (whose start and join ThreadSanitizer sees), connect OutputReady() to a slot
/// that calls TakeOutput(); to end it, RequestStop() then join the thread.
class ActiveSlamWorker : public QObject {
  Q_OBJECT

 public:
  /// `world` and `robot` are those of the session (the 3D view draws them).
  ActiveSlamWorker(std::unique_ptr<ActiveSlamSession> session, const sim::WorldSpec& world,
                   const sim::RobotModel& robot, const ActiveSlamWorkerOptions& options);
  ~ActiveSlamWorker() override;

  /// The teleop command (m/s, rad/s) used while the session has no policy. Any thread.
  void SetTeleopCommand(double v_mps, double omega_radps);
  /// Pauses or resumes stepping. Any thread.
  void SetPaused(bool paused);
  /// Makes Run() return soon. Any thread.
  void RequestStop();
  /// Queues writing the session's outputs (map.pgm/yaml/png, CSVs, metrics.json) into
  /// `folder`; the worker writes them between steps (also while paused or done) and emits
  /// Exported(). Any thread.
  void RequestExport(const QString& folder);
  bool has_policy() const { return has_policy_; }
  /// Where the 3D view looks from, used from the next frame on. Any thread.
  void SetView(const ViewerView& view);
  /// Empties the outbox: the newest frame (with the steps of any frames it replaced), the
  /// finished exports, a failure. Any thread; the GUI calls it on OutputReady().
  ActiveSlamWorkerOutput TakeOutput();

 public slots:
  /// Steps until stopped; after the session is done it keeps serving exports until stopped.
  void Run();

 signals:
  /// The outbox went from empty to holding something (a frame, an export, a failure): call
  /// TakeOutput(). Emitted on the worker thread, once until the next take;
  /// receive it queued. It carries nothing: the data crosses threads under the worker's mutex.
  void OutputReady();

 private:
  void Publish(double steps_per_s, bool paused);
  void ServeExport();
  /// Runs `fill` on the outbox under the lock; emits OutputReady() when it was empty before.
  template <typename Fill>
  void Post(Fill fill);

  std::unique_ptr<ActiveSlamSession> session_;
  ActiveSlamWorkerOptions options_;
  bool has_policy_ = false;
  std::atomic<double> teleop_v_mps_{0.0};
  std::atomic<double> teleop_omega_radps_{0.0};
  std::atomic<bool> paused_{false};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<QString> export_folder_;  ///< guarded by mutex_
  ViewerView view_;                       ///< guarded by mutex_
  std::mutex outbox_mutex_;
  ActiveSlamWorkerOutput outbox_;  ///< guarded by outbox_mutex_
  bool outbox_notified_ = false;   ///< OutputReady() emitted since the last take; outbox_mutex_
  sim::RenderScene scene_;         ///< the 3D view's scene (worker thread)
  sim::ViewerCamera viewer_;       ///< the 3D view's camera (worker thread)
  size_t published_steps_ = 0;     ///< steps already sent in frames
};

}  // namespace asl::app
