#pragma once

#include <filesystem>
#include <string>

#include "app/cli/cli.h"
#include "rl/exploration_env.h"
#include "rl/exploration_run.h"
#include "rl/policy.h"

/// @file
/// The flags shared by `asl train`, `asl finetune`, `asl eval` and `asl explore` that set up
/// the exploration environment.

namespace asl::cli {

/// Reads --drive planar|wheeled, --depth, --state, --range-sectors N, --range-max M,
/// --range-history K, --camera WxH, --camera-fov H[xV], --max-steps, --spin-window,
/// --spin-extent, --spin-reward, --collision-reward and --new-ground-reward into `options`
/// (each flag only when given, so defaults or a stored run's values stay otherwise).
void ReadEnvFlags(Arguments& arguments, rl::ExplorationEnvOptions& options);

/// The usage text of ReadEnvFlags.
extern const char* const kEnvFlagsUsage;

/// The env `policy` (read from `policy_path`) was trained in, as rl::EnvOptionsForPolicy finds
/// it, with ReadEnvFlags' flags on top; `source` gets where it was found. When the file records
/// no env and has no run.json beside it, a note on stderr says so and names the flags to give:
/// such a policy runs in the default env, and one trained with another camera field of view
/// would otherwise act on images it never saw without anyone noticing.
rl::ExplorationEnvOptions PolicyEnvWithFlags(Arguments& arguments, const rl::Policy& policy,
                                             const std::filesystem::path& policy_path,
                                             rl::PolicyEnvSource& source);

}  // namespace asl::cli
