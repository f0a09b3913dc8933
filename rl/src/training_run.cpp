#include "rl/training_run.h"

#include "rl/d3qn_trainer.h"

namespace asl::rl {
namespace {

// rl::Trainer (PPO) seen through the TrainingRun interface.
class PpoTrainingRun final : public TrainingRun {
 public:
  PpoTrainingRun(const TrainerOptions& options, EnvFactory make_env, TrainerCallbacks callbacks)
      : trainer_(options, std::move(make_env), std::move(callbacks)) {}

  RunSummary Run() override { return trainer_.Run(); }
  void Start() override { trainer_.Start(); }
  RunSummary Wait() override { return trainer_.Wait(); }
  RunSummary Stop() override { return trainer_.Stop(); }
  void Pause() override { trainer_.Pause(); }
  void Continue() override { trainer_.Continue(); }
  void RequestStop() override { trainer_.RequestStop(); }
  bool paused() const override { return trainer_.paused(); }
  TrainingProgress progress() const override { return trainer_.progress(); }
  const TrainerOptions& options() const override { return trainer_.options(); }
  const NetworkInput& network_input() const override { return trainer_.network_input(); }
  NetworkSummary network_summary() const override { return trainer_.network_summary(); }
  const TransferReport& transfer_report() const override { return trainer_.transfer_report(); }
  bool resumed() const override { return trainer_.resumed(); }
  void SaveCheckpoint(const std::filesystem::path& path) const override {
    trainer_.SaveCheckpoint(path);
  }

 private:
  Trainer trainer_;
};

}  // namespace

std::unique_ptr<TrainingRun> MakeTrainingRun(const TrainerOptions& options, EnvFactory make_env,
                                             TrainerCallbacks callbacks) {
  if (options.network.algo == Algo::kD3qn) {
    return std::make_unique<D3qnTrainer>(options, std::move(make_env), std::move(callbacks));
  }
  return std::make_unique<PpoTrainingRun>(options, std::move(make_env), std::move(callbacks));
}

}  // namespace asl::rl
