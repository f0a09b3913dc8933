#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/network.h"
#include "rl/options.h"

/// @file
/// Checkpoint files (torch-free). One file holds the network weights, the optimiser state, the
/// full TrainerOptions, the observation layout, the RNG states and the progress of a run.
///
/// Format: a text line "ASL-RL-CHECKPOINT 1", a line "<header bytes> <payload bytes>
/// <header crc32> <payload crc32>", a JSON header (options, progress, rng, transfer report, tensor
/// index) and a payload of little-endian float32 tensor data. Written atomically (temp file +
/// rename), so a crash never leaves a half-written checkpoint; the CRC-32s catch a damaged file.

namespace asl::rl {

/// A named float tensor, row-major.
struct NamedTensor {
  std::string name;            ///< e.g. "net.conv1.weight", "adam.m.net.conv1.weight"
  std::vector<int64_t> shape;  ///< dimensions
  std::vector<float> values;   ///< product(shape) entries
};

/// The prefix of the moving average's tensors (PpoOptions::ema_decay): "ema.net.conv1.weight"
/// is the average of "net.conv1.weight".
inline const std::string kAverageTensorPrefix = "ema.";

/// How far a run got (at the last completed update).
struct TrainingProgress {
  int64_t updates = 0;     ///< completed PPO updates
  int64_t env_steps = 0;   ///< environment steps summed over envs
  int64_t episodes = 0;    ///< finished episodes
  double elapsed_s = 0.0;  ///< wall-clock training time so far
};

/// What a transfer copied: tensors of the target network whose name and shape matched a tensor
/// of the source checkpoint were copied, all others kept their fresh initialisation. A source
/// with fewer stacked frames than the target gives its first convolution's weights to the
/// target's newest frames (the older frames' weights start at zero), so the fine-tuned network
/// starts out computing what the source did; that tensor is counted as copied and also listed
/// in inflated_names.
struct TransferReport {
  int copied = 0;   ///< tensors copied from the source (inflated ones included)
  int skipped = 0;  ///< target tensors left as initialised
  std::vector<std::string> copied_names;
  std::vector<std::string> skipped_names;   ///< with the reason, e.g. "net.actor.0.weight (shape)"
  std::vector<std::string> inflated_names;  ///< copied onto the newest of more stacked frames
};

/// The whole content of a checkpoint file.
struct Checkpoint {
  TrainerOptions options;
  NetworkInput input;    ///< what the network was built for (after frame stacking)
  int env_channels = 3;  ///< channels of one Env frame (input.channels / frame_stack)
  TrainingProgress progress;
  std::string trainer_rng;            ///< std::mt19937_64 state as text (operator<<)
  std::vector<std::string> env_rngs;  ///< one per env, the episode-seed generators
  std::vector<NamedTensor> tensors;   ///< "net.*" weights and "adam.*" optimiser state
  /// What the run's transfer copied when it started (all zero when it did not fine-tune), kept
  /// so that a resumed fine-tuning still reports it. Older files without it read as zero.
  TransferReport transfer;
  /// The environment the policy acts in, as its run folder's run.json stores it (rl/
  /// exploration_run.h, EnvOptionsToJson; the trainer writes its env's Env::recorded_options),
  /// so that a checkpoint or policy file away from its run folder still sees through the
  /// camera it was trained with. Null when the file does not say (files written before
  /// training checkpoints recorded it, or an env that records nothing).
  nlohmann::json env;
};

/// Writes `checkpoint` atomically to `path`.
/// @throws InputError naming the path when the folder is missing or not writable.
void SaveCheckpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

/// Reads a checkpoint.
/// @throws InputError "<path>: ..." when the file is missing, not a checkpoint, truncated,
/// fails its checksum, or its header is malformed.
Checkpoint LoadCheckpoint(const std::filesystem::path& path);

/// The image frames of a transfer's source and target networks (see TransferReport).
struct TransferFrames {
  int channels_per_frame = 0;  ///< channels of one Env frame, the same for both; 0: unknown
  int source_frames = 1;       ///< observation.frame_stack of the source checkpoint
  int target_frames = 1;       ///< observation.frame_stack of the network being trained
};

}  // namespace asl::rl
