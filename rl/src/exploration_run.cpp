#include "rl/exploration_run.h"

#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_reader.h"
#include "rl/checkpoint.h"

namespace asl::rl {

sim::DriveModel ParseDriveModel(const std::string& name) {
  if (name == "planar") return sim::DriveModel::kPlanar;
  if (name == "wheeled") return sim::DriveModel::kWheeled;
  throw InputError("unknown drive model \"" + name + "\" (use planar or wheeled)");
}

std::string ToString(sim::DriveModel model) {
  return model == sim::DriveModel::kPlanar ? "planar" : "wheeled";
}

nlohmann::json EnvOptionsToJson(const ExplorationEnvOptions& options) {
  const sim::OdometryNoise& noise = options.simulator.odometry_noise;
  return {
      {"drive_model", ToString(options.simulator.drive_model)},
      {"control_period_s", options.simulator.control_period_s},
      {"camera_width", options.camera.width},
      {"camera_height", options.camera.height},
      {"camera_horizontal_fov_deg", options.camera.horizontal_fov_deg},
      {"camera_vertical_fov_deg", options.camera.vertical_fov_deg},
      {"depth_noise_stddev_m", options.camera.depth_noise_stddev_m},
      {"color_noise_stddev", options.camera.color_noise_stddev},
      {"use_depth", options.use_depth},
      {"include_state", options.include_state},
      {"range_sectors", options.range_sectors},
      {"range_max_m", options.range_max_m},
      {"range_history", options.range_history},
      {"max_steps", options.max_steps},
      {"collision_reward", options.reward.collision_reward},
      {"spin_reward", options.reward.spin_reward},
      {"spin_window_s", options.reward.spin.window_s},
      {"spin_min_turn_rad", options.reward.spin.min_turn_rad},
      {"spin_max_extent_m", options.reward.spin.max_extent_m},
      {"new_ground_reward", options.reward.new_ground_reward},
      {"new_ground_cell_m", options.reward.new_ground_cell_m},
      {"odometry_noise",
       {{"translation_per_m", noise.translation_per_m},
        {"translation_per_rad", noise.translation_per_rad},
        {"rotation_per_rad", noise.rotation_per_rad},
        {"rotation_per_m", noise.rotation_per_m}}},
  };
}

ExplorationEnvOptions EnvOptionsFromJson(const nlohmann::json& json, const std::string& source) {
  JsonObject object(json, source, "env");
  ExplorationEnvOptions options;
  try {
    options.simulator.drive_model = ParseDriveModel(object.String("drive_model", "planar"));
  } catch (const InputError& error) {
    object.Fail("drive_model", error.what());
  }
  options.simulator.control_period_s =
      object.Number("control_period_s", options.simulator.control_period_s);
  options.camera.width = static_cast<int>(object.Integer("camera_width", options.camera.width));
  options.camera.height = static_cast<int>(object.Integer("camera_height", options.camera.height));
  // run folders written before the field of view was configurable had the Kinect's
  options.camera.horizontal_fov_deg =
      object.Number("camera_horizontal_fov_deg", options.camera.horizontal_fov_deg);
  options.camera.vertical_fov_deg =
      object.Number("camera_vertical_fov_deg", options.camera.vertical_fov_deg);
  options.camera.depth_noise_stddev_m =
      object.Number("depth_noise_stddev_m", options.camera.depth_noise_stddev_m);
  options.camera.color_noise_stddev =
      object.Number("color_noise_stddev", options.camera.color_noise_stddev);
  options.use_depth = object.Bool("use_depth", options.use_depth);
  options.include_state = object.Bool("include_state", options.include_state);
  // run folders written before the lidar's ranges could join the state had none
  options.range_sectors = static_cast<int>(object.Integer("range_sectors", options.range_sectors));
  options.range_max_m = object.Number("range_max_m", options.range_max_m);
  options.range_history = static_cast<int>(object.Integer("range_history", options.range_history));
  options.max_steps = static_cast<int>(object.Integer("max_steps", options.max_steps));
  options.reward.collision_reward =
      object.Number("collision_reward", options.reward.collision_reward);
  options.reward.spin_reward = object.Number("spin_reward", options.reward.spin_reward);
  SpinDetectorOptions& spin = options.reward.spin;
  spin.window_s = object.Number("spin_window_s", spin.window_s);
  spin.min_turn_rad = object.Number("spin_min_turn_rad", spin.min_turn_rad);
  spin.max_extent_m = object.Number("spin_max_extent_m", spin.max_extent_m);
  options.reward.new_ground_reward =
      object.Number("new_ground_reward", options.reward.new_ground_reward);
  options.reward.new_ground_cell_m =
      object.Number("new_ground_cell_m", options.reward.new_ground_cell_m);
  if (object.Has("odometry_noise")) {
    JsonObject noise = object.Object("odometry_noise");
    sim::OdometryNoise& n = options.simulator.odometry_noise;
    n.translation_per_m = noise.Number("translation_per_m", n.translation_per_m);
    n.translation_per_rad = noise.Number("translation_per_rad", n.translation_per_rad);
    n.rotation_per_rad = noise.Number("rotation_per_rad", n.rotation_per_rad);
    n.rotation_per_m = noise.Number("rotation_per_m", n.rotation_per_m);
    noise.Finish();
  }
  object.Finish();
  if (options.camera.width < 8 || options.camera.height < 8) {
    object.Fail("camera_width", "the camera needs at least 8 x 8 pixels");
  }
  for (const auto& [key, degrees] :
       {std::pair{"camera_horizontal_fov_deg", options.camera.horizontal_fov_deg},
        std::pair{"camera_vertical_fov_deg", options.camera.vertical_fov_deg}}) {
    if (!(degrees >= kMinCameraFovDeg && degrees <= kMaxCameraFovDeg)) {
      object.Fail(key, "must be in [10, 170] degrees (the Kinect's: 57 x 43)");
    }
  }
  if (options.max_steps < 1) object.Fail("max_steps", "must be >= 1");
  if (options.range_sectors < 0 || options.range_sectors > kMaxRangeSectors) {
    object.Fail("range_sectors", "must be in [0, " + std::to_string(kMaxRangeSectors) +
                                     "] (0: no lidar ranges in the state)");
  }
  if (!(options.range_max_m >= 0.5 && options.range_max_m <= 12.0)) {
    object.Fail("range_max_m", "must be in [0.5, 12] m (default 2)");
  }
  if (options.range_history < 1 || options.range_history > kMaxRangeHistory) {
    object.Fail("range_history", "must be in [1, " + std::to_string(kMaxRangeHistory) +
                                     "] scans (default 1: the last one only)");
  }
  if (!(options.reward.collision_reward <= 0.0)) {
    object.Fail("collision_reward", "must be <= 0 (a penalty; the paper's is -10)");
  }
  if (!(spin.window_s > 0.0)) object.Fail("spin_window_s", "must be > 0 (s; default 10)");
  if (!(spin.min_turn_rad > 0.0)) object.Fail("spin_min_turn_rad", "must be > 0 (rad; default 2π)");
  if (!(spin.max_extent_m > 0.0)) object.Fail("spin_max_extent_m", "must be > 0 (m; default 1)");
  if (!(options.reward.new_ground_cell_m > 0.0)) {
    object.Fail("new_ground_cell_m", "must be > 0 (m; default 0.5)");
  }
  return options;
}

void SaveExplorationRun(const std::filesystem::path& run_dir, const ExplorationRun& run) {
  const nlohmann::json json = {{"version", 1},
                               {"world", run.world_path},
                               {"env", EnvOptionsToJson(run.env)},
                               {"trainer", ToJson(run.trainer)}};
  WriteFileAtomically(run_dir / ExplorationRun::kFileName, json.dump(2) + "\n");
}

ExplorationRun LoadExplorationRun(const std::filesystem::path& run_dir) {
  const std::filesystem::path path = run_dir / ExplorationRun::kFileName;
  const std::string source = path.string();
  const nlohmann::json json = ParseJsonText(ReadFile(path), source);
  JsonObject root(json, source, "");
  if (root.Integer("version") != 1)
    root.Fail("version", "unsupported version (this build reads 1)");
  ExplorationRun run;
  run.world_path = root.String("world");
  run.env = EnvOptionsFromJson(root.Get("env").raw(), source);
  run.trainer = TrainerOptionsFromJson(root.Get("trainer").raw(), source);
  root.Finish();
  return run;
}

namespace {

// The env a checkpoint was trained in: the checkpoint's own record (`checkpoint_env`, which
// every training checkpoint and exported policy carries), else, for a file written before
// checkpoints recorded it, the run.json beside it, else nothing. The file's own record comes
// first: a checkpoint copied into another run's folder still acts in its own env.
std::optional<ExplorationEnvOptions> StoredEnvOptions(const std::filesystem::path& checkpoint,
                                                      const nlohmann::json& checkpoint_env) {
  if (!checkpoint_env.is_null()) return EnvOptionsFromJson(checkpoint_env, checkpoint.string());
  const std::filesystem::path run_dir = checkpoint.parent_path();
  if (std::filesystem::exists(run_dir / ExplorationRun::kFileName)) {
    return LoadExplorationRun(run_dir).env;
  }
  return std::nullopt;
}

}  // namespace

const char* ToString(PolicyEnvSource source) {
  switch (source) {
    case PolicyEnvSource::kCheckpoint:
      return "checkpoint";
    case PolicyEnvSource::kRunJson:
      return "run.json";
    case PolicyEnvSource::kObservationLayout:
      return "observation layout";
  }
  return "?";
}

std::string DescribePolicyEnv(PolicyEnvSource source, const ExplorationEnvOptions& options) {
  switch (source) {
    case PolicyEnvSource::kCheckpoint:
      return "the env its checkpoint records";
    case PolicyEnvSource::kRunJson:
      return "the env of the run.json beside it";
    case PolicyEnvSource::kObservationLayout:
      break;
  }
  std::ostringstream text;
  text << "the default env with the observations it expects ("
       << (options.use_depth ? "RGB-D" : "RGB") << ' ' << options.camera.width << 'x'
       << options.camera.height << (options.include_state ? " with state" : "");
  if (options.range_sectors > 0) {
    text << " and " << options.range_sectors << " lidar sectors";
    if (options.range_history > 1) text << " of " << options.range_history << " scans";
  }
  text << ", camera " << options.camera.horizontal_fov_deg << 'x' << options.camera.vertical_fov_deg
       << " degrees): the file records no env of its own and has no run.json beside it";
  return text.str();
}

ExplorationEnvOptions EnvOptionsForPolicy(const Policy& policy,
                                          const std::filesystem::path& checkpoint,
                                          PolicyEnvSource* source) {
  if (std::optional<ExplorationEnvOptions> stored =
          StoredEnvOptions(checkpoint, policy.stored_env())) {
    if (source) {
      *source =
          policy.stored_env().is_null() ? PolicyEnvSource::kRunJson : PolicyEnvSource::kCheckpoint;
    }
    return *stored;
  }
  if (source) *source = PolicyEnvSource::kObservationLayout;
  ExplorationEnvOptions options;
  const ObservationSpec spec = policy.env_spec();
  ApplyObservationLayout(spec.channels, spec.height, spec.width, spec.state_size, options);
  return options;
}

void ApplyObservationLayout(int channels, int height, int width, int state_size,
                            ExplorationEnvOptions& options) {
  options.use_depth = channels == 4;
  options.camera.width = width;
  options.camera.height = height;
  if (StateSize(options) == state_size) return;  // the options already give this state
  // otherwise the layout's own guess: (v, ω) first, any further values the lidar's sectors
  options.include_state = state_size > 0;
  options.range_sectors = std::max(state_size - 2, 0);
  options.range_history = 1;
}

void PrepareFineTune(const std::filesystem::path& source_checkpoint, ExplorationRun& run) {
  const Checkpoint source = LoadCheckpoint(source_checkpoint);
  run.trainer.network = source.options.network;
  run.trainer.observation = source.options.observation;
  if (std::optional<ExplorationEnvOptions> stored =
          StoredEnvOptions(source_checkpoint, source.env)) {
    run.env = *stored;
  }
  ApplyObservationLayout(source.env_channels, source.input.height, source.input.width,
                         source.input.state_size, run.env);
  run.trainer.transfer.source_checkpoint = source_checkpoint.string();
}

}  // namespace asl::rl
