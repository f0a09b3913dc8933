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
/// ActiveSlamSession, steps it in Run() (on the thread it was moved to) and hands copies of
/// what the GUI shows (map, camera image, scan, new steps) out by queued signals. The GUI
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
  sim::Pose2 X_WR;                          ///< ground-truth robot pose (m, rad)
  sim::RgbdImage view;                      ///< the 3D view (viewer camera), robot included
  bool done = false;                        ///< the session stopped by itself
  std::string stop_reason;                  ///< why, when done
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

/// Steps an ActiveSlamSession on the thread it lives on. Create it on the GUI thread, move it
/// to a QThread, connect QThread::started to Run(); RequestStop() then QThread::quit/wait.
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

 public slots:
  /// Steps until stopped; after the session is done it keeps serving exports until stopped.
  void Run();

 signals:
  /// A new frame (emitted on the worker thread; receive it queued).
  void FrameReady(std::shared_ptr<const asl::app::ActiveSlamFrame> frame);
  /// An export finished: `error` is empty on success.
  void Exported(QString folder, QString error);
  /// Stepping failed with this message (the session is unusable afterwards).
  void Failed(QString message);
  /// Run() returned.
  void Finished();

 private:
  void Publish(double steps_per_s);
  void ServeExport();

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
  sim::RenderScene scene_;                ///< the 3D view's scene (worker thread)
  sim::ViewerCamera viewer_;              ///< the 3D view's camera (worker thread)
  size_t published_steps_ = 0;            ///< steps already sent in frames
};

}  // namespace asl::app

Q_DECLARE_METATYPE(std::shared_ptr<const asl::app::ActiveSlamFrame>)
