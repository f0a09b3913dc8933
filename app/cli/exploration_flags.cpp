#include "app/cli/exploration_flags.h"

#include <cmath>
#include <cstdio>

#include "rl/exploration_run.h"

namespace asl::cli {

const char* const kEnvFlagsUsage =
    "  --drive planar|wheeled   drive model (default planar: fast; wheeled: btMultiBody)\n"
    "  --depth                  RGB-D observations (4 channels) instead of RGB\n"
    "  --state                  add the last (v, omega) to the observation\n"
    "  --range-sectors N        add the lidar's nearest range in each of N sectors around the\n"
    "                           robot to the observation (beyond the paper; e.g. 16)\n"
    "  --range-max M            those ranges are scaled by and clipped to M m (default 2)\n"
    "  --range-history K        those sectors of the last K scans, newest first (default 1)\n"
    "  --camera WxH             policy camera resolution (default 80x60)\n"
    "  --camera-fov H[xV]       camera field of view in degrees, horizontal [x vertical]\n"
    "                           (default the Kinect's 57x43; H alone keeps V)\n"
    "  --max-steps N            MAX_T, steps per episode (default 500)\n"
    "  --spin-window S          simple rotation: the window of the detector (s, default 10)\n"
    "  --spin-extent M          simple rotation: the robot stayed within M m (default 1)\n"
    "  --spin-reward R          r_s, given each time the detector fires (default -0.5)\n"
    "  --collision-reward R     r_c, given on the collision that ends an episode (default -10;\n"
    "                           at most 0)\n"
    "  --new-ground-reward B    training shaping beyond eq. (2): B per step that enters a\n"
    "                           0.5 m square not visited in the episode (default 0: off;\n"
    "                           returns in episodes.csv and asl eval leave it out)\n";

void ReadEnvFlags(Arguments& arguments, rl::ExplorationEnvOptions& options) {
  if (const auto drive = arguments.Optional("--drive")) {
    try {
      options.simulator.drive_model = rl::ParseDriveModel(*drive);
    } catch (const InputError& error) {
      throw InputError("asl " + arguments.command() + ": --drive: " + error.what());
    }
  }
  if (arguments.Switch("--depth")) options.use_depth = true;
  if (arguments.Switch("--state")) options.include_state = true;
  const long long sectors = arguments.Integer("--range-sectors", options.range_sectors);
  if (sectors < 0 || sectors > rl::kMaxRangeSectors) {
    throw InputError("asl " + arguments.command() + ": --range-sectors must be in [0, " +
                     std::to_string(rl::kMaxRangeSectors) + "] (0: none; e.g. 16)");
  }
  options.range_sectors = static_cast<int>(sectors);
  options.range_max_m = arguments.Number("--range-max", options.range_max_m);
  if (!(options.range_max_m >= 0.5 && options.range_max_m <= 12.0)) {
    throw InputError("asl " + arguments.command() + ": --range-max must be in [0.5, 12] m");
  }
  const long long history = arguments.Integer("--range-history", options.range_history);
  if (history < 1 || history > rl::kMaxRangeHistory) {
    throw InputError("asl " + arguments.command() + ": --range-history must be in [1, " +
                     std::to_string(rl::kMaxRangeHistory) + "] scans");
  }
  options.range_history = static_cast<int>(history);
  if (options.range_history > 1 && options.range_sectors == 0) {
    throw InputError("asl " + arguments.command() +
                     ": --range-history keeps scans of the range sectors; give --range-sectors N "
                     "too (e.g. 16)");
  }
  if (const auto camera = arguments.Optional("--camera")) {
    int width = 0, height = 0;
    char separator = 0;
    if (std::sscanf(camera->c_str(), "%d%c%d", &width, &separator, &height) != 3 ||
        separator != 'x' || width < 8 || height < 8 || width > 1280 || height > 960) {
      throw InputError("asl " + arguments.command() + ": --camera must be WxH, e.g. 80x60 (got '" +
                       *camera + "')");
    }
    options.camera.width = width;
    options.camera.height = height;
  }
  if (const auto fov = arguments.Optional("--camera-fov")) {
    double horizontal = 0.0, vertical = options.camera.vertical_fov_deg;
    char separator = 0, rest = 0;
    const int read =
        std::sscanf(fov->c_str(), "%lf%c%lf%c", &horizontal, &separator, &vertical, &rest);
    const bool well_formed = read == 1 || (read == 3 && separator == 'x');
    if (!well_formed ||
        !(horizontal >= rl::kMinCameraFovDeg && horizontal <= rl::kMaxCameraFovDeg) ||
        !(vertical >= rl::kMinCameraFovDeg && vertical <= rl::kMaxCameraFovDeg)) {
      throw InputError("asl " + arguments.command() +
                       ": --camera-fov must be H or HxV in degrees, each in [10, 170], e.g. 87 or "
                       "87x58 (got '" +
                       *fov + "')");
    }
    options.camera.horizontal_fov_deg = horizontal;
    options.camera.vertical_fov_deg = vertical;
  }
  const long long max_steps = arguments.Integer("--max-steps", options.max_steps);
  if (max_steps < 1 || max_steps > 100000) {
    throw InputError("asl " + arguments.command() + ": --max-steps must be in [1, 100000]");
  }
  options.max_steps = static_cast<int>(max_steps);
  rl::SpinDetectorOptions& spin = options.reward.spin;
  spin.window_s = arguments.Number("--spin-window", spin.window_s);
  if (!(spin.window_s > 0.0 && spin.window_s <= 3600.0)) {
    throw InputError("asl " + arguments.command() + ": --spin-window must be in (0, 3600] s");
  }
  spin.max_extent_m = arguments.Number("--spin-extent", spin.max_extent_m);
  if (!(spin.max_extent_m > 0.0 && spin.max_extent_m <= 1000.0)) {
    throw InputError("asl " + arguments.command() + ": --spin-extent must be in (0, 1000] m");
  }
  options.reward.spin_reward = arguments.Number("--spin-reward", options.reward.spin_reward);
  if (!std::isfinite(options.reward.spin_reward)) {
    throw InputError("asl " + arguments.command() + ": --spin-reward must be a finite number");
  }
  options.reward.collision_reward =
      arguments.Number("--collision-reward", options.reward.collision_reward);
  if (!(std::isfinite(options.reward.collision_reward) && options.reward.collision_reward <= 0.0)) {
    throw InputError("asl " + arguments.command() +
                     ": --collision-reward must be a number <= 0 (a penalty; the paper's is -10)");
  }
  options.reward.new_ground_reward =
      arguments.Number("--new-ground-reward", options.reward.new_ground_reward);
  if (!std::isfinite(options.reward.new_ground_reward)) {
    throw InputError("asl " + arguments.command() +
                     ": --new-ground-reward must be a finite number (e.g. 0.05)");
  }
}

rl::ExplorationEnvOptions PolicyEnvWithFlags(Arguments& arguments, const rl::Policy& policy,
                                             const std::filesystem::path& policy_path,
                                             rl::PolicyEnvSource& source) {
  rl::ExplorationEnvOptions options = rl::EnvOptionsForPolicy(policy, policy_path, &source);
  // the note names the env before the flags (what the policy gets unless the flags say
  // otherwise); printed once they are read, so that a malformed flag's error comes alone
  const std::string guessed = rl::DescribePolicyEnv(source, options);
  ReadEnvFlags(arguments, options);
  if (source == rl::PolicyEnvSource::kObservationLayout) {
    std::fprintf(stderr,
                 "asl %s: note: %s runs in %s; if it was trained in another (a wider camera, "
                 "other rewards), give that env's flags (e.g. --camera-fov 87) or put its run's "
                 "run.json beside it\n",
                 arguments.command().c_str(), policy_path.string().c_str(), guessed.c_str());
  }
  return options;
}

}  // namespace asl::cli
