// asl explore: Active SLAM end to end. The policy drives from its camera (steered towards the
// nearest frontier of the SLAM map unless --guidance none); the lidar and the odometry feed the
// SLAM; the map, trajectories, velocities and metrics are written.
#include <cstdio>
#include <filesystem>

#include "app/cli/cli.h"
#include "app/cli/exploration_flags.h"
#include "app/core/active_slam_session.h"
#include "rl/exploration_run.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace asl::cli {
namespace {

int RunExplore(Arguments& arguments) {
  const bool json_output = arguments.Switch("--json");
  const std::string world_path = arguments.String("--world", "the world file to explore");
  const std::filesystem::path policy_path =
      arguments.String("--policy", "a checkpoint, e.g. assets/policies/rppo.ckpt");
  const std::filesystem::path out = arguments.String("--out", "the folder to write the map into");
  app::ActiveSlamOptions options;
  options.max_time_s = arguments.Number("--seconds", options.max_time_s);
  if (!(options.max_time_s > 0.0)) throw InputError("asl explore: --seconds must be > 0");
  options.seed = static_cast<uint64_t>(arguments.Integer("--seed", 1));
  options.stochastic = arguments.Switch("--stochastic");
  const bool average = arguments.Switch("--ema");
  options.slam.particles =
      static_cast<int>(arguments.Integer("--particles", options.slam.particles));
  options.coverage_patience_s = arguments.Number("--patience", options.coverage_patience_s);
  const std::string guidance = arguments.Optional("--guidance").value_or("frontier");
  if (guidance != "frontier" && guidance != "none") {
    throw InputError("asl explore: --guidance must be frontier or none, not '" + guidance + "'");
  }
  options.guidance.enabled = guidance == "frontier";

  std::unique_ptr<rl::Policy> policy = rl::Policy::Load(
      policy_path, average ? rl::PolicyWeights::kAverage : rl::PolicyWeights::kTrained);
  rl::PolicyEnvSource env_source = rl::PolicyEnvSource::kCheckpoint;
  options.env = PolicyEnvWithFlags(arguments, *policy, policy_path, env_source);
  arguments.Finish();

  const sim::WorldSpec world = sim::LoadWorld(world_path);
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  app::ActiveSlamSession session(world, robot, std::move(policy), options);
  ProgressBar bar("explore", options.max_time_s);
  while (!session.done()) {
    const app::ActiveSlamStep step = session.Step();
    bar.Update(step.time_s);
  }
  bar.Finish();
  session.WriteOutputs(out);

  nlohmann::json metrics = session.Metrics();
  metrics["world"] = world_path;
  metrics["policy"] = policy_path.string();
  metrics["out"] = out.string();
  metrics["env_source"] = rl::ToString(env_source);
  if (json_output) {
    PrintJson(metrics);
  } else {
    std::printf(
        "explored %s for %.0f s: coverage %.1f%% (%.1f of %.1f m²), map IoU %.3f, "
        "ATE %.3f m, %d collisions, mean speed %.2f m/s (%s); files in %s\n",
        world_path.c_str(), metrics["simulated_s"].get<double>(),
        100.0 * metrics["coverage"].get<double>(), metrics["explored_m2"].get<double>(),
        metrics["reachable_m2"].get<double>(), metrics["map_iou"].get<double>(),
        metrics["ate_rmse_m"].get<double>(), metrics["collisions"].get<int>(),
        metrics["mean_speed"].get<double>(), session.stop_reason().c_str(), out.string().c_str());
  }
  return 0;
}

const bool registered = RegisterCommand({
    .name = "explore",
    .summary = "Active SLAM: the policy drives, the SLAM maps; writes map, trajectories, metrics",
    .usage =
        std::string(
            "  --world W                the world file\n"
            "  --policy CKPT            the policy checkpoint\n"
            "  --out DIR                output folder (map.pgm/yaml/png, CSVs, metrics.json)\n"
            "  --seconds T              simulated seconds at most (default 300)\n"
            "  --patience S             stop when coverage grew < 0.5% in S seconds (default 60)\n"
            "  --seed S                 spawn, obstacles, noise (default 1)\n"
            "  --particles N            SLAM particles (default 80, the Turtlebot preset)\n"
            "  --stochastic             sample actions (default: mean actions)\n"
            "  --ema                    act with the moving average of the weights\n"
            "                           (trained with --ema-decay)\n"
            "  --guidance frontier|none frontier (default): a planner on the SLAM map steers to\n"
            "                           the nearest unmapped space, the policy drives near\n"
            "                           obstacles; none: the policy alone (the paper's "
            "setting)\n") +
        kEnvFlagsUsage + "  --json                   print the metrics as JSON\n",
    .run = RunExplore,
});

}  // namespace
}  // namespace asl::cli
