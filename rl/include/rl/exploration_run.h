#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rl/exploration_env.h"
#include "rl/options.h"
#include "rl/policy.h"

/// @file
/// A training run of the exploration task as one value: which world, how the env is set up,
/// and the trainer's options. Written to `<run>/run.json` when a run starts, so that a resume,
/// an evaluation or the GUI rebuilds exactly the same environments. The CLI and the GUI both
/// go through it.

namespace asl::rl {

struct ExplorationRun {
  std::string world_path;     ///< the world file, as given (relative to the working folder)
  ExplorationEnvOptions env;  ///< the env (the simulator's seed is the trainer's seed)
  TrainerOptions trainer;
  static constexpr const char* kFileName = "run.json";
};

/// The range a run accepts for the camera's horizontal and vertical fields of view (degrees):
/// wide enough for fisheye-like experiments, narrow enough that the pinhole model still holds.
inline constexpr double kMinCameraFovDeg = 10.0;
inline constexpr double kMaxCameraFovDeg = 170.0;

/// "planar" / "wheeled". @throws InputError listing the valid names.
sim::DriveModel ParseDriveModel(const std::string& name);
std::string ToString(sim::DriveModel model);

/// The env options a run file stores: drive model, control period, camera resolution, fields
/// of view and noise, depth and state, MAX_T, reward constants. (Everything else keeps its
/// default.)
nlohmann::json EnvOptionsToJson(const ExplorationEnvOptions& options);
/// Strict inverse: unknown keys are errors. @throws InputError "<source>: <path>: ...".
ExplorationEnvOptions EnvOptionsFromJson(const nlohmann::json& json, const std::string& source);

/// Writes `<run_dir>/run.json` atomically. @throws InputError when the folder is not writable.
void SaveExplorationRun(const std::filesystem::path& run_dir, const ExplorationRun& run);
/// Reads `<run_dir>/run.json`. @throws InputError naming the file and the field.
ExplorationRun LoadExplorationRun(const std::filesystem::path& run_dir);

/// Where EnvOptionsForPolicy found a policy's env.
enum class PolicyEnvSource {
  kCheckpoint,  ///< the checkpoint's own record
  kRunJson,     ///< the run.json beside an older checkpoint without a record
  /// neither: the default env with the depth, state and camera size the policy's observations
  /// imply; a camera field of view or reward it was trained with is not known
  kObservationLayout,
};
/// "checkpoint", "run.json", "observation layout".
const char* ToString(PolicyEnvSource source);
/// Which env a policy runs in, for a user: "the env its checkpoint records", "the env of the
/// run.json beside it", or "the default env with the observations it expects (RGB-D 80x60 with
/// state, camera 57x43 degrees): the file records no env of its own and has no run.json beside
/// it", `options` being what EnvOptionsForPolicy gave with `source`.
std::string DescribePolicyEnv(PolicyEnvSource source, const ExplorationEnvOptions& options);

/// The env options a policy was trained with: the checkpoint's own record (Checkpoint::env,
/// which training checkpoints and exported policies carry), else, for an older file without
/// one, the run.json beside `checkpoint`, else what the policy's observation layout implies
/// (depth, state, camera size). `source`, when given, gets which of the three it was.
ExplorationEnvOptions EnvOptionsForPolicy(const Policy& policy,
                                          const std::filesystem::path& checkpoint,
                                          PolicyEnvSource* source = nullptr);

/// Sets the observation options of `options` to a network input's layout: depth from
/// `channels` (4: RGB-D), the camera's size, and a state of `state_size` values. A state the
/// options already give is kept as it is; otherwise (v, ω) come first (include_state for any
/// state) and the lidar's range sectors are the rest.
void ApplyObservationLayout(int channels, int height, int width, int state_size,
                            ExplorationEnvOptions& options);

/// Makes `run` a fine-tuning of `source_checkpoint` (transfer learning, as `asl finetune` and
/// Run ▸ Fine-tune do it): the source's network and observation options, its env as it was
/// trained (the checkpoint's own record, or for an older file the run.json beside it), the env's
/// depth, state and camera size from the checkpoint's input, and the checkpoint named as the
/// transfer source. The world, budget, run folder and threads of `run` are kept.
/// @throws InputError for a bad checkpoint or run.json.
void PrepareFineTune(const std::filesystem::path& source_checkpoint, ExplorationRun& run);

}  // namespace asl::rl
