#include "app/cli/exploration_flags.h"

#include "rl/exploration_run.h"

namespace asl::cli {

const char* const kEnvFlagsUsage =
    "  --drive planar|wheeled   drive model (default planar: fast; wheeled: btMultiBody)\n"
    "  --depth                  RGB-D observations (4 channels) instead of RGB\n"
    "  --state                  add the last (v, omega) to the observation\n"
    "  --camera WxH             policy camera resolution (default 80x60)\n"
    "  --max-steps N            MAX_T, steps per episode (default 500)\n";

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
  const long long max_steps = arguments.Integer("--max-steps", options.max_steps);
  if (max_steps < 1 || max_steps > 100000) {
    throw InputError("asl " + arguments.command() + ": --max-steps must be in [1, 100000]");
  }
  options.max_steps = static_cast<int>(max_steps);
}

}  // namespace asl::cli
