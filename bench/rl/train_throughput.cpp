// Training throughput and learner FLOP rate on the synthetic 80×60 RGB task, with the default
// trainer configuration, beside a plain sgemm measured in the same process.
//
//   rl_train_throughput [--algo rppo|ppo|conv] [--updates N] [--work-us US]
//                       [--learner-threads T] [--actor-threads T] [--inference-threads T]
//                       [--table]
//
// Prints one JSON object: env_steps_per_s (collection + updates), collect_steps_per_s,
// learner_gflops, sgemm_gflops (same thread count as the learner) and their ratio.

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "rl/synthetic_env.h"
#include "rl/trainer.h"

#include "agent.h"

int main(int argc, char** argv) {
  using namespace asl::rl;
  PrepareProcessForTraining();
  std::string algo = "rppo";
  int updates = 6;
  double work_us = 0.0;
  int learner_threads = TrainerOptions{}.learner_threads;
  int actor_threads = TrainerOptions{}.actor_threads;
  int inference_threads = TrainerOptions{}.inference_threads;
  bool table = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << flag << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (flag == "--algo")
      algo = next();
    else if (flag == "--updates")
      updates = std::stoi(next());
    else if (flag == "--work-us")
      work_us = std::stod(next());
    else if (flag == "--learner-threads")
      learner_threads = std::stoi(next());
    else if (flag == "--inference-threads")
      inference_threads = std::stoi(next());
    else if (flag == "--actor-threads")
      actor_threads = std::stoi(next());
    else if (flag == "--table")
      table = true;
    else {
      std::cerr << "unknown flag " << flag << "\n";
      return 2;
    }
  }
  if (updates < 1) {
    std::cerr << "--updates must be >= 1\n";
    return 2;
  }
  if (table) {
    for (const char* name : {"rppo", "ppo", "conv"}) {
      NetworkOptions n;
      n.algo = ParseAlgo(name);
      std::cout << "## " << name << "\n"
                << FormatLayerTable(DescribeNetwork(
                       n, {.channels = 3, .height = 60, .width = 80, .state_size = 2}))
                << "\n";
    }
  }
  TrainerOptions o;  // the default configuration
  o.network.algo = ParseAlgo(algo);
  o.learner_threads = learner_threads;
  o.actor_threads = actor_threads;
  o.inference_threads = inference_threads;
  o.total_steps = static_cast<int64_t>(updates + 1) * o.num_envs * o.ppo.rollout_length;
  BrightTargetOptions task;
  task.work_us = work_us;
  task.max_steps = 500;
  // the first update warms up allocations and caches; time the rest
  RunSummary total{};
  int seen = 0;
  Trainer trainer(o, [task](int) { return std::make_unique<BrightTargetEnv>(task); },
                  {.on_episode = {},
                   .on_update =
                       [&](const UpdateStats& u) {
                         if (++seen == 1) return;
                         total.collect_seconds +=
                             o.num_envs * o.ppo.rollout_length / u.collect_steps_per_s;
                         const double all = o.num_envs * o.ppo.rollout_length / u.steps_per_s;
                         total.update_seconds +=
                             all - o.num_envs * o.ppo.rollout_length / u.collect_steps_per_s;
                         total.learner_gflops +=
                             u.learner_gflops *
                             (all - o.num_envs * o.ppo.rollout_length / u.collect_steps_per_s);
                         total.steps_this_run += o.num_envs * o.ppo.rollout_length;
                       },
                   .on_gradient_step = {}});
  // batched inference alone, as the actors run it
  double inference_ms = 0.0;
  {
    internal::Agent agent(o.network, o.ppo, trainer.network_input(), 1);
    const NetworkInput& in = trainer.network_input();
    std::vector<float> images(static_cast<size_t>(o.num_envs) * in.channels * in.height * in.width,
                              0.5f);
    std::vector<float> states(static_cast<size_t>(o.num_envs) * in.state_size, 0.1f);
    std::vector<float> mean(o.num_envs * 2), value(o.num_envs);
    internal::Agent::SetThreads(inference_threads);
    agent.Act(images.data(), states.data(), o.num_envs, mean.data(), value.data());
    const int repetitions = 50;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repetitions; ++i) {
      agent.Act(images.data(), states.data(), o.num_envs, mean.data(), value.data());
    }
    inference_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count() /
        repetitions;
  }
  const double sgemm_before = MeasureSgemmGflops(learner_threads);
  trainer.Run();
  const double sgemm_after = MeasureSgemmGflops(learner_threads);
  const double sgemm = 0.5 * (sgemm_before + sgemm_after);
  const double seconds = total.collect_seconds + total.update_seconds;
  const double learner_gflops = total.learner_gflops / total.update_seconds;
  const NetworkSummary net = trainer.network_summary();
  nlohmann::json out = {
      {"algo", algo},
      {"updates_timed", seen - 1},
      {"num_envs", o.num_envs},
      {"rollout_length", o.ppo.rollout_length},
      {"minibatch_size", o.ppo.minibatch_size},
      {"num_minibatches", o.ppo.num_minibatches},
      {"actor_threads", actor_threads},
      {"inference_threads", inference_threads},
      {"learner_threads", learner_threads},
      {"env_work_us", work_us},
      {"parameters", net.parameters},
      {"forward_mflops_per_sample", net.flops / 1e6},
      {"env_steps_per_s", total.steps_this_run / seconds},
      {"collect_steps_per_s", total.steps_this_run / total.collect_seconds},
      {"learner_gflops", learner_gflops},
      {"sgemm_gflops", sgemm},
      {"sgemm_gflops_before", sgemm_before},
      {"sgemm_gflops_after", sgemm_after},
      {"learner_vs_sgemm", learner_gflops / sgemm},
      {"inference_ms_per_step", inference_ms},
      {"update_seconds_mean", total.update_seconds / (seen - 1)},
      {"collect_seconds_mean", total.collect_seconds / (seen - 1)},
  };
  std::cout << out.dump() << std::endl;
  return 0;
}
