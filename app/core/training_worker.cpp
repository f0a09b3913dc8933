#include "app/core/training_worker.h"

#include <exception>
#include <filesystem>

#include "sim/robot_model.h"

namespace asl::app {

TrainingWorker::TrainingWorker(sim::WorldSpec world, rl::ExplorationRun run)
    : world_(std::move(world)), run_(std::move(run)) {
  qRegisterMetaType<asl::rl::EpisodeStats>();
  qRegisterMetaType<asl::rl::UpdateStats>();
}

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
    callbacks.on_episode = [this](const rl::EpisodeStats& stats) { emit Episode(stats); };
    callbacks.on_update = [this](const rl::UpdateStats& stats) { emit Update(stats); };
    rl::Trainer trainer(run_.trainer, rl::MakeExplorationEnvFactory(world_, robot, env), callbacks);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = &trainer;
      if (stop_) trainer.RequestStop();
      if (paused_) trainer.Pause();
    }
    rl::RunSummary summary;
    try {
      summary = trainer.Run();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = nullptr;
      throw;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      trainer_ = nullptr;
    }
    emit Finished(QString::fromStdString((run_dir / rl::Trainer::kCheckpointFile).string()),
                  summary.stopped, QString());
  } catch (const std::exception& error) {
    emit Finished(QString(), false, QString::fromUtf8(error.what()));
  }
}

}  // namespace asl::app
