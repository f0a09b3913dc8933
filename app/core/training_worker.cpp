#include "app/core/training_worker.h"

#include <exception>
#include <filesystem>
#include <functional>

#include "sim/robot_model.h"

namespace asl::app {
namespace {

// Forwards to the env the trainer asked for and reports each step to `record` (on the env's
// own thread; the trainer never shares an env between threads).
class RecordingEnv final : public rl::Env {
 public:
  RecordingEnv(std::unique_ptr<rl::Env> env, std::function<void(const TrainingStep&)> record)
      : env_(std::move(env)), record_(std::move(record)) {}

  rl::ObservationSpec observation_spec() const override { return env_->observation_spec(); }
  int num_discrete_actions() const override { return env_->num_discrete_actions(); }
  nlohmann::json recorded_options() const override { return env_->recorded_options(); }
  void Reset(uint64_t seed, rl::Observation& obs) override { env_->Reset(seed, obs); }
  rl::StepResult Step(const rl::Action& action, rl::Observation& obs) override {
    const rl::StepResult result = env_->Step(action, obs);
    record_({.step = ++steps_,
             .reward = result.reward,
             .v_mps = result.info.v_mps,
             .omega_radps = result.info.omega_radps,
             .episode_end = result.terminated || result.truncated});
    return result;
  }

 private:
  std::unique_ptr<rl::Env> env_;
  std::function<void(const TrainingStep&)> record_;
  int64_t steps_ = 0;
};

}  // namespace

TrainingWorker::TrainingWorker(sim::WorldSpec world, rl::ExplorationRun run)
    : world_(std::move(world)), run_(std::move(run)) {}

TrainingWorker::~TrainingWorker() = default;

void TrainingWorker::RequestStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_ = true;
  if (trainer_ != nullptr) trainer_->RequestStop();
}

void TrainingWorker::SetPaused(bool paused) {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = paused;
  if (trainer_ == nullptr) return;
  if (paused) {
    trainer_->Pause();
  } else {
    trainer_->Continue();
  }
}

namespace {

// Everything queued so far, leaving the queue empty, under the lock that guards it.
template <typename T>
std::vector<T> TakeAll(std::mutex& mutex, std::vector<T>& queue) {
  std::vector<T> taken;
  std::lock_guard<std::mutex> lock(mutex);
  taken.swap(queue);
  return taken;
}

// Appends to a live trace that nobody may be collecting: beyond `max_size` the older half goes.
template <typename T>
void AppendBounded(std::vector<T>& trace, const T& item, size_t max_size) {
  if (trace.size() >= max_size) trace.erase(trace.begin(), trace.begin() + max_size / 2);
  trace.push_back(item);
}

}  // namespace

std::vector<TrainingStep> TrainingWorker::TakeLiveSteps() {
  return TakeAll(live_mutex_, live_steps_);
}

std::vector<rl::GradientStepStats> TrainingWorker::TakeGradientSteps() {
  return TakeAll(live_mutex_, gradient_steps_);
}

std::vector<rl::EpisodeStats> TrainingWorker::TakeEpisodes() {
  return TakeAll(live_mutex_, episodes_);
}

std::vector<rl::UpdateStats> TrainingWorker::TakeUpdates() {
  return TakeAll(live_mutex_, updates_);
}

TrainingOutcome TrainingWorker::outcome() {
  std::lock_guard<std::mutex> lock(live_mutex_);
  return outcome_;
}

void TrainingWorker::Run() {
  try {
    const std::filesystem::path run_dir = run_.trainer.run_dir;
    std::filesystem::create_directories(run_dir);
    rl::SaveExplorationRun(run_dir, run_);
    const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
    rl::ExplorationEnvOptions env = run_.env;
    env.simulator.seed = run_.trainer.seed;
    env.camera.seed = run_.trainer.seed;
    rl::TrainerCallbacks callbacks;
    callbacks.on_episode = [this](const rl::EpisodeStats& stats) {
      std::lock_guard<std::mutex> lock(live_mutex_);
      episodes_.push_back(stats);
    };
    callbacks.on_update = [this](const rl::UpdateStats& stats) {
      std::lock_guard<std::mutex> lock(live_mutex_);
      updates_.push_back(stats);
    };
    callbacks.on_gradient_step = [this](const rl::GradientStepStats& step) {
      std::lock_guard<std::mutex> lock(live_mutex_);
      AppendBounded(gradient_steps_, step, kMaxLiveSteps);
    };
    // env 0 also reports its steps: the live trace between updates
    rl::EnvFactory make_env = [this, factory = rl::MakeExplorationEnvFactory(world_, robot, env)](
                                  int env_index) -> std::unique_ptr<rl::Env> {
      std::unique_ptr<rl::Env> made = factory(env_index);
      if (env_index != 0) return made;
      return std::make_unique<RecordingEnv>(std::move(made), [this](const TrainingStep& step) {
        std::lock_guard<std::mutex> lock(live_mutex_);
        AppendBounded(live_steps_, step, kMaxLiveSteps);
      });
    };
    // PPO (rppo / ppo / conv) or D3QN, by run_.trainer.network.algo
    const std::unique_ptr<rl::TrainingRun> trainer =
        rl::MakeTrainingRun(run_.trainer, make_env, callbacks);
    {
      std::lock_guard<std::mutex> lock(live_mutex_);
      outcome_.started = true;
      outcome_.transfer_copied = trainer->transfer_report().copied;
      outcome_.transfer_skipped = trainer->transfer_report().skipped;
    }
    emit Started();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = trainer.get();
      if (stop_) trainer->RequestStop();
      if (paused_) trainer->Pause();
    }
    rl::RunSummary summary;
    try {
      summary = trainer->Run();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = nullptr;
      throw;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = nullptr;
    }
    const QString checkpoint =
        QString::fromStdString((run_dir / rl::Trainer::kCheckpointFile).string());
    std::lock_guard<std::mutex> lock(live_mutex_);
    outcome_.checkpoint = checkpoint;
    outcome_.stopped = summary.stopped;
    outcome_.finished = true;
  } catch (const std::exception& error) {
    std::lock_guard<std::mutex> lock(live_mutex_);
    outcome_.checkpoint.clear();
    outcome_.stopped = false;
    outcome_.error = QString::fromUtf8(error.what());
    outcome_.finished = true;
  }
  emit Finished();
}

}  // namespace asl::app
