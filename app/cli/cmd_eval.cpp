// asl eval: evaluate a trained policy in a world, the paper's Table 2 way.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include "app/cli/cli.h"
#include "app/cli/exploration_flags.h"
#include "common/atomic_file.h"
#include "rl/evaluate.h"
#include "rl/exploration_env.h"
#include "rl/exploration_run.h"
#include "rl/policy.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace asl::cli {
namespace {

int RunEval(Arguments& arguments) {
  const bool json_output = arguments.Switch("--json");
  const std::filesystem::path policy_path =
      arguments.String("--policy", "a checkpoint, e.g. runs/simple-rppo/checkpoint.ckpt");
  const std::string world_path = arguments.String("--world", "the world file to evaluate in");
  const long long episodes = arguments.Integer("--episodes", 20);
  if (episodes < 1 || episodes > 100000) {
    throw InputError("asl eval: --episodes must be in [1, 100000]");
  }
  const bool stochastic = arguments.Switch("--stochastic");
  const bool average = arguments.Switch("--ema");
  const uint64_t seed = static_cast<uint64_t>(arguments.Integer("--seed", 1000));
  const std::optional<std::string> csv_path = arguments.Optional("--csv");

  std::unique_ptr<rl::Policy> policy = rl::Policy::Load(
      policy_path, average ? rl::PolicyWeights::kAverage : rl::PolicyWeights::kTrained);
  rl::PolicyEnvSource env_source = rl::PolicyEnvSource::kCheckpoint;
  rl::ExplorationEnvOptions env_options =
      PolicyEnvWithFlags(arguments, *policy, policy_path, env_source);
  arguments.Finish();
  env_options.simulator.seed = seed;
  env_options.camera.seed = seed;

  const sim::WorldSpec world = sim::LoadWorld(world_path);
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  rl::ExplorationEnv env(world, robot, env_options);
  if (!(env.observation_spec() == policy->env_spec())) {
    throw InputError("asl eval: " + policy_path.string() + " expects " +
                     rl::ToString(policy->env_spec()) + ", this environment gives " +
                     rl::ToString(env.observation_spec()) +
                     " (check --depth, --state, --range-sectors and --camera against how it was "
                     "trained)");
  }

  rl::EvaluationOptions evaluation;
  evaluation.episodes = static_cast<int>(episodes);
  evaluation.stochastic = stochastic;
  evaluation.seed = seed;
  const rl::EvaluationResult evaluated = rl::EvaluatePolicy(*policy, env, evaluation);
  const std::vector<rl::EvaluatedEpisode>& results = evaluated.episodes;

  // Table 2: the returns of the episodes without a collision, and their average
  std::vector<double> noncollision;
  for (const rl::EvaluatedEpisode& r : results) {
    if (!r.collision) noncollision.push_back(r.episode_return);
  }
  const double mean_noncollision =
      noncollision.empty() ? std::nan("")
                           : std::accumulate(noncollision.begin(), noncollision.end(), 0.0) /
                                 static_cast<double>(noncollision.size());
  const double mean_return = evaluated.mean_return;
  // means over all episodes; turning and simple rotations tell a policy that circles (it
  // avoids collisions and earns less) from one that drives on
  double mean_speed = 0.0, mean_abs_omega = 0.0, mean_simple_rotations = 0.0,
         mean_visited_area = 0.0, mean_beyond_clip = 0.0;
  std::array<double, 2> mean_action{};
  for (const rl::EvaluatedEpisode& r : results) {
    const double share = 1.0 / static_cast<double>(results.size());
    mean_speed += r.mean_v_mps * share;
    mean_abs_omega += r.mean_abs_omega_radps * share;
    mean_simple_rotations += r.simple_rotations * share;
    mean_visited_area += r.visited_area_m2 * share;
    mean_action[0] += r.mean_action[0] * share;
    mean_action[1] += r.mean_action[1] * share;
    mean_beyond_clip += r.beyond_clip_fraction * share;
  }
  // the actions before the env's clip: only a policy of continuous actions has them
  const bool continuous = policy->num_discrete_actions() == 0;
  // the paper reports five random non-collision episodes: pick them with the seed
  std::vector<double> five = noncollision;
  std::mt19937_64 pick(seed);
  std::shuffle(five.begin(), five.end(), pick);
  if (five.size() > 5) five.resize(5);

  if (csv_path) {
    std::ostringstream csv;
    csv << "episode,return,length,collision,mean_v_mps,mean_abs_omega_radps,simple_rotations,"
           "visited_area_m2,collision_step,collided_with,collision_bearing_deg,mean_action_0,"
           "mean_action_1,beyond_clip_fraction\n";
    for (size_t i = 0; i < results.size(); ++i) {
      const rl::EvaluatedEpisode& r = results[i];
      csv << i << ',' << r.episode_return << ',' << r.length << ',' << (r.collision ? 1 : 0) << ','
          << r.mean_v_mps << ',' << r.mean_abs_omega_radps << ',' << r.simple_rotations << ','
          << r.visited_area_m2 << ',';
      if (r.collision) {
        // names come from the world file: quote them, doubling any quote
        std::string quoted;
        for (const char c : r.collided_with)
          quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
        csv << r.collision_step << ",\"" << quoted << "\",";
        if (std::isfinite(r.collision_bearing_deg)) csv << r.collision_bearing_deg;
      } else {
        csv << ",,";
      }
      if (continuous) {
        csv << ',' << r.mean_action[0] << ',' << r.mean_action[1] << ',' << r.beyond_clip_fraction;
      } else {
        csv << ",,,";
      }
      csv << '\n';
    }
    WriteFileAtomically(*csv_path, csv.str());
  }

  const auto number_or_null = [](double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
  };
  nlohmann::json per_episode = nlohmann::json::array();
  for (const rl::EvaluatedEpisode& r : results) {
    nlohmann::json episode = {{"return", r.episode_return},
                              {"length", r.length},
                              {"collision", r.collision},
                              {"mean_speed_mps", r.mean_v_mps},
                              {"mean_abs_omega_radps", r.mean_abs_omega_radps},
                              {"simple_rotations", r.simple_rotations},
                              {"visited_area_m2", r.visited_area_m2}};
    if (continuous) {
      episode["mean_action"] = r.mean_action;
      episode["beyond_clip_fraction"] = r.beyond_clip_fraction;
    }
    if (r.collision) {
      episode["collision_step"] = r.collision_step;
      episode["collided_with"] = r.collided_with;
      episode["collision_bearing_deg"] = number_or_null(r.collision_bearing_deg);
    }
    per_episode.push_back(std::move(episode));
  }
  const double collision_rate = evaluated.collision_rate;
  // what the collisions were with, most frequent first (names sort ties)
  std::map<std::string, int> hit_counts;
  for (const rl::EvaluatedEpisode& r : results) {
    if (r.collision) ++hit_counts[r.collided_with.empty() ? "unknown" : r.collided_with];
  }
  std::vector<std::pair<std::string, int>> hits(hit_counts.begin(), hit_counts.end());
  std::stable_sort(hits.begin(), hits.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  nlohmann::json collisions_by_what = nlohmann::json::object();
  for (const auto& [what, count] : hits) collisions_by_what[what] = count;
  if (json_output) {
    const rl::TrainingProgress& trained = policy->progress();
    nlohmann::json summary = {
        {"policy", policy_path.string()},
        {"policy_trained", {{"updates", trained.updates}, {"env_steps", trained.env_steps}}},
        {"world", world_path},
        {"env", rl::EnvOptionsToJson(env_options)},  // what the policy saw and earned
        {"env_source", rl::ToString(env_source)},
        {"stochastic", stochastic},
        {"weights", rl::ToString(policy->weights())},
        {"episodes", per_episode},
        {"episode_count", results.size()},
        {"collision_rate", collision_rate},
        {"mean_return", mean_return},
        {"mean_noncollision_return", number_or_null(mean_noncollision)},
        {"noncollision_returns", noncollision},
        {"five_noncollision_returns", five},
        {"mean_speed_mps", mean_speed},
        {"mean_abs_omega_radps", mean_abs_omega},
        {"mean_simple_rotations", mean_simple_rotations},
        {"mean_visited_area_m2", mean_visited_area},
        {"collisions_by_what", collisions_by_what}};
    if (continuous) {
      summary["mean_action"] = mean_action;
      summary["beyond_clip_fraction"] = mean_beyond_clip;
    }
    PrintJson(summary);
  } else {
    std::printf(
        "%lld episodes in %s (%s actions): collision rate %.0f%%, mean return %.2f, "
        "mean non-collision return %.2f, mean speed %.2f m/s, turning %.2f rad/s, %.2f simple "
        "rotations and %.1f m2 of ground covered per episode\n",
        episodes, world_path.c_str(), stochastic ? "sampled" : "mean", 100.0 * collision_rate,
        mean_return, mean_noncollision, mean_speed, mean_abs_omega, mean_simple_rotations,
        mean_visited_area);
    if (continuous) {
      std::printf(
          "mean action before the clip to [-1, 1]: a0 %.2f, a1 %.2f; beyond it in %.0f%% "
          "of steps\n",
          mean_action[0], mean_action[1], 100.0 * mean_beyond_clip);
    }
    if (!hits.empty()) {
      std::string line = "collisions with:";
      for (size_t i = 0; i < hits.size(); ++i) {
        line += (i == 0 ? " " : ", ") + hits[i].first + " " + std::to_string(hits[i].second);
      }
      std::printf("%s\n", line.c_str());
    }
  }
  return 0;
}

const bool registered = RegisterCommand({
    .name = "eval",
    .summary = "evaluate a policy: returns, collisions, speed (the paper's Table 2)",
    .usage = std::string("  --policy CKPT            the checkpoint to evaluate\n"
                         "  --world W                the world file\n"
                         "  --episodes E             episodes (default 20)\n"
                         "  --stochastic             sample actions (default: mean actions)\n"
                         "  --ema                    act with the moving average of the weights\n"
                         "                           (trained with --ema-decay)\n"
                         "  --seed S                 seed of the episodes (default 1000)\n"
                         "  --csv FILE               also write one row per episode\n") +
             kEnvFlagsUsage + "  --json                   print the result as JSON\n",
    .run = RunEval,
});

}  // namespace
}  // namespace asl::cli
