#pragma once

#include "app/cli/cli.h"
#include "rl/exploration_env.h"

/// @file
/// The flags shared by `asl train`, `asl finetune`, `asl eval` and `asl explore` that set up
/// the exploration environment.

namespace asl::cli {

/// Reads --drive planar|wheeled, --depth, --state, --camera WxH, --camera-fov H[xV],
/// --max-steps, --spin-window, --spin-extent, --spin-reward, --collision-reward and
/// --new-ground-reward into `options` (each flag only when given, so defaults or a stored run's
/// values stay otherwise).
void ReadEnvFlags(Arguments& arguments, rl::ExplorationEnvOptions& options);

/// The usage text of ReadEnvFlags.
extern const char* const kEnvFlagsUsage;

}  // namespace asl::cli
