#include "app/core/active_slam_worker.h"

#include <chrono>
#include <exception>
#include <thread>

namespace asl::app {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

ActiveSlamWorker::ActiveSlamWorker(std::unique_ptr<ActiveSlamSession> session,
                                   const sim::WorldSpec& world, const sim::RobotModel& robot,
                                   const ActiveSlamWorkerOptions& options)
    : session_(std::move(session)),
      options_(options),
      has_policy_(session_->has_policy()),
      scene_(world, robot),
      viewer_(options.viewer) {
  view_.orbit = sim::ViewerCamera::Overview(world);
}

ActiveSlamWorker::~ActiveSlamWorker() = default;

void ActiveSlamWorker::SetTeleopCommand(double v_mps, double omega_radps) {
  teleop_v_mps_ = v_mps;
  teleop_omega_radps_ = omega_radps;
}

void ActiveSlamWorker::SetView(const ViewerView& view) {
  std::lock_guard<std::mutex> lock(mutex_);
  view_ = view;
}

void ActiveSlamWorker::SetPaused(bool paused) {
  paused_ = paused;
  wake_.notify_all();
}

void ActiveSlamWorker::RequestStop() {
  stop_ = true;
  wake_.notify_all();
}

void ActiveSlamWorker::RequestExport(const QString& folder) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    export_folder_ = folder;
  }
  wake_.notify_all();
}

template <typename Fill>
void ActiveSlamWorker::Post(Fill fill) {
  bool notify = false;
  {
    std::lock_guard<std::mutex> lock(outbox_mutex_);
    fill(outbox_);
    notify = !outbox_notified_;
    outbox_notified_ = true;
  }
  if (notify) emit OutputReady();
}

ActiveSlamWorkerOutput ActiveSlamWorker::TakeOutput() {
  ActiveSlamWorkerOutput output;
  std::lock_guard<std::mutex> lock(outbox_mutex_);
  std::swap(output, outbox_);
  outbox_notified_ = false;
  return output;
}

void ActiveSlamWorker::ServeExport() {
  std::optional<QString> folder;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    folder.swap(export_folder_);
  }
  if (!folder) return;
  ActiveSlamExport done{.folder = *folder, .error = {}};
  try {
    session_->WriteOutputs(folder->toStdString());
  } catch (const std::exception& error) {
    done.error = QString::fromStdString(error.what());
  }
  Post([&done](ActiveSlamWorkerOutput& outbox) { outbox.exports.push_back(std::move(done)); });
}

void ActiveSlamWorker::Publish(double steps_per_s, bool paused) {
  auto frame = std::make_shared<ActiveSlamFrame>();
  const std::vector<ActiveSlamStep>& steps = session_->steps();
  frame->time_s = steps.empty() ? 0.0 : steps.back().time_s;
  frame->step_count = static_cast<int>(steps.size());
  frame->steps_per_s = steps_per_s;
  frame->map = session_->Map();
  frame->true_trajectory.reserve(steps.size());
  for (const ActiveSlamStep& step : steps) frame->true_trajectory.push_back(step.X_WR);
  frame->new_steps.assign(steps.begin() + static_cast<std::ptrdiff_t>(published_steps_),
                          steps.end());
  published_steps_ = steps.size();
  frame->camera = session_->env().last_image();
  frame->scan = session_->last_scan();
  if (session_->has_policy()) frame->frontier = session_->frontier();
  const sim::Simulator& simulator = session_->env().simulator();
  frame->X_WR = simulator.robot_pose();
  ViewerView view;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    view = view_;
  }
  const std::vector<sim::Pose2> obstacles = simulator.obstacle_poses();
  scene_.SetObstaclePoses(obstacles);
  scene_.SetRobotPose(simulator.robot_pose_3d());
  frame->view = viewer_.Render(scene_, view.follow_robot
                                           ? sim::ViewerCamera::FollowPose(view.follow, frame->X_WR)
                                           : sim::ViewerCamera::OrbitPose(view.orbit));
  frame->done = session_->done();
  frame->stop_reason = session_->stop_reason();
  frame->paused = paused;
  Post([&frame](ActiveSlamWorkerOutput& outbox) {
    if (outbox.frame != nullptr) {
      // the GUI has not taken the previous frame: its steps go first
      frame->new_steps.insert(frame->new_steps.begin(), outbox.frame->new_steps.begin(),
                              outbox.frame->new_steps.end());
    }
    outbox.frame = std::move(frame);
  });
}

void ActiveSlamWorker::Run() {
  try {
    Publish(0.0, false);
    const Clock::time_point start = Clock::now();
    double sim_at_start_s = 0.0;  // simulated time when pacing (re)started
    Clock::time_point pace_start = start;
    Clock::time_point last_frame = start;
    int steps_since_rate = 0;
    Clock::time_point rate_start = start;
    double steps_per_s = 0.0;
    bool was_paused = false;        // holding: paused or done
    bool published_paused = false;  // the paused flag of the last frame published
    while (!stop_) {
      ServeExport();
      const bool paused = paused_;
      if (paused || session_->done()) {
        // one frame when the hold begins (and when a pause starts or ends while done)
        if (!was_paused || published_paused != paused) {
          Publish(0.0, paused);
          published_paused = paused;
        }
        was_paused = true;
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(50), [this] {
          return stop_ || export_folder_.has_value() || (!paused_ && !session_->done());
        });
        continue;
      }
      if (was_paused) {
        was_paused = false;
        pace_start = Clock::now();
        sim_at_start_s = session_->steps().empty() ? 0.0 : session_->steps().back().time_s;
      }
      const ActiveSlamStep step =
          has_policy_ ? session_->Step()
                      : session_->Step(sim::VelocityCommand{teleop_v_mps_, teleop_omega_radps_});
      ++steps_since_rate;
      const double rate_window_s = SecondsSince(rate_start);
      if (rate_window_s >= 0.5) {
        steps_per_s = steps_since_rate / rate_window_s;
        steps_since_rate = 0;
        rate_start = Clock::now();
      }
      if (options_.real_time) {
        const double ahead_s = (step.time_s - sim_at_start_s) - SecondsSince(pace_start);
        if (ahead_s > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead_s));
      }
      if (SecondsSince(last_frame) >= options_.frame_period_s || session_->done()) {
        Publish(steps_per_s, false);
        published_paused = false;
        last_frame = Clock::now();
      }
    }
    ServeExport();
  } catch (const std::exception& error) {
    const QString message = QString::fromStdString(error.what());
    Post([&message](ActiveSlamWorkerOutput& outbox) { outbox.failure = message; });
  }
}

}  // namespace asl::app
