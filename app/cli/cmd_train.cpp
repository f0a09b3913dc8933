// asl train / asl finetune: train the exploration policy (PPO / RPPO / the D3QN baseline) in a
// world, from scratch or from another run's checkpoint (transfer learning).
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/exploration_flags.h"
#include "common/atomic_file.h"
#include "common/json_reader.h"
#include "rl/checkpoint.h"
#include "rl/exploration_run.h"
#include "rl/trainer.h"
#include "rl/training_run.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace asl::cli {
namespace {

// Set by SIGINT/SIGTERM; the training thread's callbacks turn it into a clean stop. The
// signal's number is kept for the exit status: 128 + it, as a shell reports a process the
// signal ended, so that `asl train ... && next` does not go on after a Ctrl-C.
std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};

void OnStopSignal(int signal_number) {
  g_stop_signal.store(signal_number);
  g_stop_requested.store(true);
}

const char* const kTrainUsage =
    "  --world W                world file (e.g. assets/worlds/simple.json)\n"
    "  --steps N                environment steps to train for (summed over envs)\n"
    "  --out RUN                run folder: checkpoint.ckpt, episodes.csv, updates.csv, run.json\n"
    "  --resume                 continue the run in RUN from its last checkpoint\n"
    "  --seed S                 seed of the run (default 1)\n"
    "  --envs N                 environments stepped together (default 8)\n"
    "  --checkpoint-every N     updates between checkpoints (default 10)\n"
    "  --keep-checkpoints N     also keep every N-th update's checkpoint as checkpoint_u<N>.ckpt\n"
    "  --actor-threads N        threads stepping the envs (default 2; --config, resume: theirs)\n"
    "  --learner-threads N      torch threads in updates (default 2; --config, resume: theirs)\n"
    "  --config FILE            trainer options as JSON (see rl/options.h), strict\n"
    "  --action-bound C         weight of the penalty on action means beyond the clip range\n"
    "                           (ppo.action_bound_coef; default 0: the paper's loss)\n"
    "  --lr-warmup N            the learning rate rises linearly over the first N updates\n"
    "                           (ppo.learning_rate_warmup_updates; default 0: off)\n"
    "  --ema-decay D            also keep a moving average of the weights, decay D per update\n"
    "                           (ppo.ema_decay, e.g. 0.99; default 0: off), for asl eval --ema\n"
    "  --frame-stack K          the last K camera frames as the network's image (default 1;\n"
    "                           finetune: the source's, or more: its first conv is inflated)\n";

const char* const kFinetuneExtraUsage =
    "  --from CKPT              source checkpoint (e.g. runs/simple/checkpoint.ckpt)\n"
    "  --freeze-trunk M         keep the conv trunk fixed for the first M updates (default 0)\n"
    "  --critic-warmup M        train only the critic for the first M updates: the policy\n"
    "                           collects as copied while the critic learns the new world\n"
    "                           (transfer.critic_warmup_updates; default 0)\n"
    "  --source-weight W        start from W * source + (1 - W) * a fresh initialisation\n"
    "                           (shrink and perturb; the log-std as copied; default 1)\n"
    "  --reset-log-std          start the policy's log-std (its action noise) at its initial\n"
    "                           value instead of the source's (transfer.reset_log_std)\n"
    "  --fresh NAMES            tensors or modules, comma-separated, that keep their fresh\n"
    "                           initialisation, e.g. net.actor.4 (the actor's output layer;\n"
    "                           transfer.fresh_tensors; the transfer report lists the names)\n"
    "  --fresh-only M           train only the --fresh tensors and the critic for the first M\n"
    "                           updates, then everything (LP-FT; transfer.fresh_only_updates)\n";

bool SameJson(const nlohmann::json& a, const nlohmann::json& b) { return a == b; }

// "net.actor.4, net.critic.4" -> {"net.actor.4", "net.critic.4"}; empty items are dropped
std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> names;
  std::string item;
  std::istringstream stream(text);
  while (std::getline(stream, item, ',')) {
    const size_t first = item.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    names.push_back(item.substr(first, item.find_last_not_of(" \t") - first + 1));
  }
  return names;
}

// A flag that is part of a run's identity: resuming the run with another value is refused.
void RefuseChangeOnResume(const Arguments& arguments, bool have_run,
                          const std::filesystem::path& out, const std::string& flag, bool changed,
                          const std::string& started_with) {
  if (!have_run || !changed) return;
  throw InputError("asl " + arguments.command() + ": " + out.string() + " was started with " +
                   flag + " " + started_with + "; drop " + flag +
                   " to resume it, or start a new --out");
}

// A count of updates that shapes a run (a warm-up, a frozen trunk): in [0, 1000000], so that a
// huge value cannot overflow the option's int, and refused on a resume that changes it.
int UpdateCountFlag(Arguments& arguments, bool have_run, const std::filesystem::path& out,
                    const std::string& flag, int current) {
  const long long value = arguments.Integer(flag, current);
  RefuseChangeOnResume(arguments, have_run, out, flag, value != current, std::to_string(current));
  if (value < 0 || value > 1'000'000) {
    throw InputError("asl " + arguments.command() + ": " + flag +
                     " must be in [0, 1000000] updates (got " + std::to_string(value) + ")");
  }
  return static_cast<int>(value);
}

int RunTraining(Arguments& arguments, bool finetune) {
  const bool json_output = arguments.Switch("--json");
  const std::filesystem::path out =
      arguments.String("--out", "the run folder to write, e.g. runs/simple-rppo");
  const bool resume = arguments.Switch("--resume");
  const bool have_run = resume && std::filesystem::exists(out / rl::ExplorationRun::kFileName);

  rl::ExplorationRun run;
  if (have_run) run = rl::LoadExplorationRun(out);
  const rl::ExplorationRun stored = run;

  // world
  if (const auto world = arguments.Optional("--world")) {
    if (have_run && *world != run.world_path) {
      throw InputError("asl " + arguments.command() + ": " + out.string() + " was trained on " +
                       run.world_path + "; drop --world to resume it, or start a new --out");
    }
    run.world_path = *world;
  } else if (!have_run) {
    arguments.String("--world", "the world file, e.g. assets/worlds/simple.json");
  }

  // the trainer's options: a config file first, then the flags on top
  if (const auto config = arguments.Optional("--config")) {
    if (have_run) {
      throw InputError("asl " + arguments.command() +
                       ": --config cannot change a run being resumed (its options are in " +
                       (out / rl::ExplorationRun::kFileName).string() + ")");
    }
    run.trainer = rl::TrainerOptionsFromJson(ParseJsonText(ReadFile(*config), *config), *config);
  }
  if (!finetune) {
    if (const auto algo = arguments.Optional("--algo")) {
      rl::Algo parsed = rl::Algo::kRppo;
      try {
        parsed = rl::ParseAlgo(*algo);
      } catch (const InputError& error) {
        throw InputError("asl train: --algo: " + std::string(error.what()));
      }
      if (have_run && parsed != run.trainer.network.algo) {
        throw InputError("asl train: " + out.string() + " trains " +
                         rl::ToString(run.trainer.network.algo) + "; drop --algo to resume it");
      }
      run.trainer.network.algo = parsed;
    }
  }
  const long long steps = arguments.Integer("--steps", have_run ? run.trainer.total_steps : -1);
  if (steps <= 0) {
    throw InputError("asl " + arguments.command() +
                     ": --steps is required and must be > 0 (e.g. --steps 500000)");
  }
  run.trainer.total_steps = steps;
  // the seed and the env count are part of a run's identity: a resume takes them from the
  // checkpoint (the trainer ignores new values), so refuse a change instead of writing a
  // run.json that disagrees with the checkpoint
  const long long seed = arguments.Integer("--seed", static_cast<long long>(run.trainer.seed));
  const long long envs = arguments.Integer("--envs", run.trainer.num_envs);
  if (have_run &&
      (static_cast<uint64_t>(seed) != run.trainer.seed || envs != run.trainer.num_envs)) {
    throw InputError("asl " + arguments.command() + ": " + out.string() + " was started with " +
                     "--seed " + std::to_string(run.trainer.seed) + " --envs " +
                     std::to_string(run.trainer.num_envs) +
                     "; drop --seed and --envs to resume it, or start a new --out");
  }
  run.trainer.seed = static_cast<uint64_t>(seed);
  run.trainer.num_envs = static_cast<int>(envs);
  // threads are not part of the run's identity: a resume may use other counts
  run.trainer.actor_threads =
      static_cast<int>(arguments.Integer("--actor-threads", run.trainer.actor_threads));
  run.trainer.learner_threads =
      static_cast<int>(arguments.Integer("--learner-threads", run.trainer.learner_threads));
  run.trainer.checkpoint_every_updates = static_cast<int>(
      arguments.Integer("--checkpoint-every", run.trainer.checkpoint_every_updates));
  run.trainer.keep_checkpoint_every_updates = static_cast<int>(
      arguments.Integer("--keep-checkpoints", run.trainer.keep_checkpoint_every_updates));
  const double action_bound = arguments.Number("--action-bound", run.trainer.ppo.action_bound_coef);
  RefuseChangeOnResume(arguments, have_run, out, "--action-bound",
                       action_bound != run.trainer.ppo.action_bound_coef,
                       nlohmann::json(run.trainer.ppo.action_bound_coef).dump());
  run.trainer.ppo.action_bound_coef = action_bound;
  run.trainer.ppo.learning_rate_warmup_updates = UpdateCountFlag(
      arguments, have_run, out, "--lr-warmup", run.trainer.ppo.learning_rate_warmup_updates);
  const double ema_decay = arguments.Number("--ema-decay", run.trainer.ppo.ema_decay);
  RefuseChangeOnResume(arguments, have_run, out, "--ema-decay",
                       ema_decay != run.trainer.ppo.ema_decay,
                       nlohmann::json(run.trainer.ppo.ema_decay).dump());
  if (!(ema_decay >= 0 && ema_decay < 1)) {
    throw InputError("asl " + arguments.command() + ": --ema-decay must be in [0, 1) (got " +
                     nlohmann::json(ema_decay).dump() + "; 0.99 averages over about 100 updates)");
  }
  run.trainer.ppo.ema_decay = ema_decay;
  run.trainer.run_dir = out.string();
  run.trainer.resume = resume;

  if (finetune) {
    const auto from = arguments.Optional("--from");
    if (!from && !have_run) {
      arguments.String("--from", "the source checkpoint, e.g. runs/simple/checkpoint.ckpt");
    }
    if (from) {
      // the network, observations and env of the source (unless resuming: the run's own);
      // the env flags below still override the env
      if (!have_run) {
        rl::PrepareFineTune(*from, run);
      } else {
        run.trainer.transfer.source_checkpoint = *from;
      }
    }
    run.trainer.transfer.freeze_trunk_updates = UpdateCountFlag(
        arguments, have_run, out, "--freeze-trunk", run.trainer.transfer.freeze_trunk_updates);
    run.trainer.transfer.critic_warmup_updates = UpdateCountFlag(
        arguments, have_run, out, "--critic-warmup", run.trainer.transfer.critic_warmup_updates);
    run.trainer.transfer.fresh_only_updates = UpdateCountFlag(
        arguments, have_run, out, "--fresh-only", run.trainer.transfer.fresh_only_updates);
    const double source_weight =
        arguments.Number("--source-weight", run.trainer.transfer.source_weight);
    RefuseChangeOnResume(arguments, have_run, out, "--source-weight",
                         source_weight != run.trainer.transfer.source_weight,
                         nlohmann::json(run.trainer.transfer.source_weight).dump());
    if (!(source_weight > 0.0 && source_weight <= 1.0)) {
      throw InputError("asl finetune: --source-weight must be in (0, 1] (got " +
                       nlohmann::json(source_weight).dump() +
                       "); 1 copies the source as it is, 0.8 keeps 80 % of it");
    }
    run.trainer.transfer.source_weight = source_weight;
    // a switch only turns it on: without it, a --config's or a resumed run's value stays
    const bool reset_log_std =
        arguments.Switch("--reset-log-std") || run.trainer.transfer.reset_log_std;
    RefuseChangeOnResume(arguments, have_run, out, "--reset-log-std",
                         reset_log_std != run.trainer.transfer.reset_log_std, "false");
    run.trainer.transfer.reset_log_std = reset_log_std;
    if (const auto fresh = arguments.Optional("--fresh")) {
      const std::vector<std::string> names = SplitNames(*fresh);
      if (names.empty()) {
        throw InputError(
            "asl finetune: --fresh needs one or more tensor or module names, "
            "comma-separated, e.g. --fresh net.actor.4");
      }
      RefuseChangeOnResume(arguments, have_run, out, "--fresh",
                           names != run.trainer.transfer.fresh_tensors,
                           nlohmann::json(run.trainer.transfer.fresh_tensors).dump());
      run.trainer.transfer.fresh_tensors = names;
    }
  }
  // after the source's options, so that a fine-tuned network can see more frames than its source
  const long long frame_stack =
      arguments.Integer("--frame-stack", run.trainer.observation.frame_stack);
  RefuseChangeOnResume(arguments, have_run, out, "--frame-stack",
                       frame_stack != run.trainer.observation.frame_stack,
                       std::to_string(run.trainer.observation.frame_stack));
  if (frame_stack < 1 || frame_stack > 16) {
    throw InputError("asl " + arguments.command() + ": --frame-stack must be in [1, 16] (got " +
                     std::to_string(frame_stack) + ")");
  }
  run.trainer.observation.frame_stack = static_cast<int>(frame_stack);
  ReadEnvFlags(arguments, run.env);
  arguments.Finish();
  if (have_run && !SameJson(rl::EnvOptionsToJson(run.env), rl::EnvOptionsToJson(stored.env))) {
    throw InputError("asl " + arguments.command() + ": the environment flags differ from those " +
                     out.string() + " was started with (see its run.json); drop them to resume");
  }
  rl::Validate(run.trainer);

  // load what the run needs, and build one env (spawn, meshes, camera), before creating
  // anything on disk: a bad world fails here and leaves no partial run folder
  const sim::WorldSpec world = sim::LoadWorld(run.world_path);
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  rl::ExplorationEnvOptions env_options = run.env;
  env_options.simulator.seed = run.trainer.seed;
  env_options.camera.seed = run.trainer.seed;
  rl::ExplorationEnv(world, robot, env_options);
  const bool new_folder = !std::filesystem::exists(out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) {
    throw InputError(out.string() + ": cannot create the run folder: " + error.message());
  }
  rl::PrepareProcessForTraining();

  ProgressBar bar(arguments.command(), static_cast<double>(run.trainer.total_steps));
  rl::TrainingRun* trainer_pointer = nullptr;
  double last_return = std::nan("");
  rl::TrainerCallbacks callbacks;
  callbacks.on_episode = [&](const rl::EpisodeStats&) {
    if (g_stop_requested.load() && trainer_pointer != nullptr) trainer_pointer->RequestStop();
  };
  callbacks.on_update = [&](const rl::UpdateStats& stats) {
    if (std::isfinite(stats.mean_return)) last_return = stats.mean_return;
    char detail[160];
    std::snprintf(detail, sizeof detail, "update %lld  return %.1f  %.0f steps/s",
                  static_cast<long long>(stats.update), last_return, stats.steps_per_s);
    bar.Update(static_cast<double>(stats.env_steps), detail);
    if (stats.nan_restored) {
      std::fprintf(stderr,
                   "\nwarning: update %lld: a loss or gradient was not finite; the update was "
                   "stopped and the weights and Adam state restored to those before it\n",
                   static_cast<long long>(stats.update));
    }
    if (g_stop_requested.load() && trainer_pointer != nullptr) trainer_pointer->RequestStop();
  };
  std::unique_ptr<rl::TrainingRun> trainer_owner;
  try {
    // PPO (rppo, ppo, conv) or D3QN (d3qn), by run.trainer.network.algo
    trainer_owner = rl::MakeTrainingRun(
        run.trainer, rl::MakeExplorationEnvFactory(world, robot, env_options), callbacks);
  } catch (...) {
    // a bad source checkpoint or resume file: leave no folder behind that we made
    if (new_folder) std::filesystem::remove_all(out, error);
    throw;
  }
  rl::TrainingRun& trainer = *trainer_owner;
  SaveExplorationRun(out, run);
  trainer_pointer = &trainer;
  if (!json_output) {
    std::fprintf(stderr, "%s", rl::FormatLayerTable(trainer.network_summary()).c_str());
    if (trainer.resumed()) {
      std::fprintf(stderr, "resuming %s at update %lld (%lld steps)\n", out.string().c_str(),
                   static_cast<long long>(trainer.progress().updates),
                   static_cast<long long>(trainer.progress().env_steps));
    }
    if (finetune && trainer.transfer_report().copied > 0) {
      const rl::TransferReport& report = trainer.transfer_report();
      // a resumed run copied them at its first start (the checkpoint keeps the report)
      std::fprintf(stderr, "transfer%s: %d tensors copied, %d kept as initialised\n",
                   trainer.resumed() ? " (at the run's first start)" : "", report.copied,
                   report.skipped);
      for (const std::string& name : report.inflated_names) {
        std::fprintf(stderr,
                     "transfer: %s inflated onto the newest of %d stacked frames (older frames "
                     "start at zero)\n",
                     name.c_str(), run.trainer.observation.frame_stack);
      }
      if (run.trainer.transfer.source_weight < 1.0) {
        std::fprintf(stderr,
                     "transfer: each copied tensor is %g x source + %g x its fresh "
                     "initialisation (the log-std as copied)\n",
                     run.trainer.transfer.source_weight, 1.0 - run.trainer.transfer.source_weight);
      }
      if (run.trainer.transfer.reset_log_std) {
        std::fprintf(stderr,
                     "transfer: the log-std starts at %g (network.initial_log_std), not "
                     "the source's\n",
                     run.trainer.network.initial_log_std);
      }
      for (const std::string& name : run.trainer.transfer.fresh_tensors) {
        std::fprintf(stderr, "transfer: %s keeps its fresh initialisation (--fresh)\n",
                     name.c_str());
      }
    }
  }
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  const rl::RunSummary summary = trainer.Run();
  bar.Finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const double sgemm_gflops = rl::MeasureSgemmGflops(run.trainer.learner_threads);

  nlohmann::json result = {
      {"run", out.string()},
      {"checkpoint", (out / rl::Trainer::kCheckpointFile).string()},
      {"world", run.world_path},
      {"algo", rl::ToString(run.trainer.network.algo)},
      {"updates", summary.progress.updates},
      {"env_steps", summary.progress.env_steps},
      {"episodes", summary.progress.episodes},
      {"steps_this_run", summary.steps_this_run},
      {"stopped", summary.stopped},
      {"resumed", trainer.resumed()},
      {"env_steps_per_s", summary.env_steps_per_s},
      {"collect_steps_per_s", summary.collect_steps_per_s},
      {"learner_gflops", summary.learner_gflops},
      {"sgemm_gflops", sgemm_gflops},
      {"learner_sgemm_fraction", sgemm_gflops > 0 ? summary.learner_gflops / sgemm_gflops : 0.0},
      {"nan_restored_updates", summary.nan_restored_updates},
      {"last_mean_return",
       std::isfinite(last_return) ? nlohmann::json(last_return) : nlohmann::json()},
  };
  if (finetune) {
    result["transfer_copied"] = trainer.transfer_report().copied;
    result["transfer_skipped"] = trainer.transfer_report().skipped;
    result["transfer_inflated"] = trainer.transfer_report().inflated_names;
    result["transfer_source_weight"] = run.trainer.transfer.source_weight;
    result["transfer_reset_log_std"] = run.trainer.transfer.reset_log_std;
    result["transfer_fresh_tensors"] = run.trainer.transfer.fresh_tensors;
  }
  if (json_output) {
    PrintJson(result);
  } else {
    std::printf(
        "%s: %lld updates, %lld steps, %.0f steps/s (collection alone %.0f), learner "
        "%.1f GFLOP/s = %.0f%% of sgemm; checkpoint %s\n",
        summary.stopped ? "stopped" : "done", static_cast<long long>(summary.progress.updates),
        static_cast<long long>(summary.progress.env_steps), summary.env_steps_per_s,
        summary.collect_steps_per_s, summary.learner_gflops,
        100.0 * result["learner_sgemm_fraction"].get<double>(),
        result["checkpoint"].get<std::string>().c_str());
  }
  const int stop_signal = g_stop_signal.load();
  return summary.stopped && stop_signal != 0 ? 128 + stop_signal : 0;
}

const bool registered_train = RegisterCommand({
    .name = "train",
    .summary = "train the exploration policy (PPO / RPPO / D3QN) in a world",
    .usage = std::string("  --algo rppo|ppo|conv|d3qn  network (default rppo; d3qn: the dueling\n"
                         "                           double DQN baseline over 3 v x 5 omega)\n") +
             kTrainUsage + kEnvFlagsUsage +
             "  --json                   print the summary as JSON\n",
    .run = [](Arguments& arguments) { return RunTraining(arguments, false); },
});

const bool registered_finetune = RegisterCommand({
    .name = "finetune",
    .summary = "fine-tune a trained policy in another world (transfer learning)",
    .usage = std::string(kFinetuneExtraUsage) + kTrainUsage + kEnvFlagsUsage +
             "  --json                   print the summary as JSON\n",
    .run = [](Arguments& arguments) { return RunTraining(arguments, true); },
});

}  // namespace
}  // namespace asl::cli
