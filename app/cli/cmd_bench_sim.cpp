// asl bench sim: control steps per second of sim::Simulator on one core, for both drive models,
// beside a physics-only baseline (the same world's Bullet stepping with no robot logic),
// measured in the same run.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include <time.h>

#include "app/cli/cli.h"
#include "common/error.h"
#include "sim/robot_model.h"
#include "sim/simulator.h"
#include "sim/world_io.h"

namespace {

using Clock = std::chrono::steady_clock;

// A world flag: a path to a .json file, or the name of a shipped world ("simple").
std::filesystem::path ResolveWorld(const std::string& world) {
  const std::filesystem::path path(world);
  if (path.extension() == ".json" || path.has_parent_path()) return path;
  return asl::sim::DefaultAssetsDir() / "worlds" / (world + ".json");
}

// This thread's CPU time (s): with other processes on the cores, steps per CPU second is what
// one core would do alone.
double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

struct Rate {
  long long steps = 0;
  double elapsed_s = 0.0;  ///< wall clock
  double cpu_s = 0.0;      ///< this thread's CPU time
  long long collisions = 0;
  double steps_per_s() const { return elapsed_s > 0.0 ? steps / elapsed_s : 0.0; }
  double steps_per_cpu_s() const { return cpu_s > 0.0 ? steps / cpu_s : 0.0; }
};

// Runs `step` (one control step each call) for about `seconds` of wall-clock time, checking the
// clock every 64 steps.
Rate Measure(double seconds, const std::function<bool()>& step, asl::cli::ProgressBar& progress,
             double progress_offset_s) {
  Rate rate;
  const Clock::time_point start = Clock::now();
  const double cpu_start = ThreadCpuSeconds();
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (step()) ++rate.collisions;
    }
    rate.steps += 64;
    rate.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    rate.cpu_s = ThreadCpuSeconds() - cpu_start;
    progress.Update(progress_offset_s + rate.elapsed_s);
    if (rate.elapsed_s >= seconds) return rate;
  }
}

// The Simulator under a random policy: a new (v, omega) every step, uniform over the action
// ranges; a collision ends the episode (Reset, counted in the time, as in training).
Rate MeasureSimulator(const asl::sim::WorldSpec& world, const asl::sim::RobotModel& robot,
                      asl::sim::SimulatorOptions options, asl::sim::DriveModel model,
                      double seconds, uint64_t seed, asl::cli::ProgressBar& progress,
                      double progress_offset_s) {
  options.drive_model = model;
  options.seed = seed;
  asl::sim::Simulator simulator(world, robot, options);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> v(options.v_min_mps, options.v_max_mps);
  std::uniform_real_distribution<double> omega(-options.omega_max_radps, options.omega_max_radps);
  uint64_t episode = seed;
  return Measure(
      seconds,
      [&] {
        const asl::sim::StepResult result = simulator.Step({v(rng), omega(rng)});
        if (result.collision || result.failure) simulator.Reset(++episode);
        return result.collision;
      },
      progress, progress_offset_s);
}

int RunBenchSimCommand(asl::cli::Arguments& args) {
  const std::string world_flag =
      args.String("--world", "simple", "a world file or the name of a shipped world");
  const double seconds = args.Number("--seconds", 3.0);
  const long long seed = args.Integer("--seed", 1);
  const bool json = args.Switch("--json");
  args.Finish();
  asl::ThrowUnless(seconds > 0.0 && seconds <= 3600.0,
                   "asl bench sim: --seconds must be in (0, 3600] (time per measurement)");
  asl::ThrowUnless(seed >= 0, "asl bench sim: --seed must be >= 0");

  const std::filesystem::path world_path = ResolveWorld(world_flag);
  const asl::sim::WorldSpec world = asl::sim::LoadWorld(world_path);
  const asl::sim::RobotModel robot = asl::sim::LoadRobotModel(asl::sim::DefaultTurtlebotUrdf());
  asl::sim::SimulatorOptions options;
  options.seed = static_cast<uint64_t>(seed);

  asl::cli::ProgressBar progress("bench sim", 3.0 * seconds);
  asl::sim::PhysicsOnlyWorld physics(world, robot, options);
  const Rate physics_only = Measure(
      seconds,
      [&] {
        physics.Step();
        return false;
      },
      progress, 0.0);
  const Rate planar = MeasureSimulator(world, robot, options, asl::sim::DriveModel::kPlanar,
                                       seconds, seed, progress, seconds);
  const Rate wheeled = MeasureSimulator(world, robot, options, asl::sim::DriveModel::kWheeled,
                                        seconds, seed, progress, 2.0 * seconds);
  progress.Finish();

  constexpr double kPlanarTarget = 4000.0;
  constexpr double kWheeledTarget = 1000.0;
  if (json) {
    asl::cli::PrintJson(
        {{"world", world.name},
         {"world_file", world_path.string()},
         {"seconds", seconds},
         {"seed", seed},
         {"control_period_s", options.control_period_s},
         {"physics_step_s", options.physics_step_s},
         {"planar_steps_per_s", planar.steps_per_s()},
         {"wheeled_steps_per_s", wheeled.steps_per_s()},
         {"physics_only_steps_per_s", physics_only.steps_per_s()},
         {"planar_steps_per_cpu_s", planar.steps_per_cpu_s()},
         {"wheeled_steps_per_cpu_s", wheeled.steps_per_cpu_s()},
         {"physics_only_steps_per_cpu_s", physics_only.steps_per_cpu_s()},
         {"cpu_share", (planar.cpu_s + wheeled.cpu_s + physics_only.cpu_s) /
                           (planar.elapsed_s + wheeled.elapsed_s + physics_only.elapsed_s)},
         {"planar_us_per_step", 1e6 / planar.steps_per_s()},
         {"wheeled_us_per_step", 1e6 / wheeled.steps_per_s()},
         {"physics_only_us_per_step", 1e6 / physics_only.steps_per_s()},
         {"wheeled_over_physics_only", physics_only.steps_per_s() / wheeled.steps_per_s()},
         {"planar_steps", planar.steps},
         {"wheeled_steps", wheeled.steps},
         {"physics_only_steps", physics_only.steps},
         {"planar_collisions", planar.collisions},
         {"wheeled_collisions", wheeled.collisions},
         {"planar_target_steps_per_s", kPlanarTarget},
         {"wheeled_target_steps_per_s", kWheeledTarget},
         {"meets_targets",
          planar.steps_per_s() >= kPlanarTarget && wheeled.steps_per_s() >= kWheeledTarget}});
  } else {
    std::printf("world %s, %.1f s per measurement, control step %.3f s = %d physics steps\n",
                world.name.c_str(), seconds, options.control_period_s,
                static_cast<int>(std::lround(options.control_period_s / options.physics_step_s)));
    std::printf("%-14s %12s %12s %14s %10s\n", "", "steps/s", "us/step", "steps/CPU s", "target");
    std::printf("%-14s %12.0f %12.1f %14.0f %10s\n", "physics only", physics_only.steps_per_s(),
                1e6 / physics_only.steps_per_s(), physics_only.steps_per_cpu_s(), "-");
    std::printf("%-14s %12.0f %12.1f %14.0f %10.0f\n", "planar", planar.steps_per_s(),
                1e6 / planar.steps_per_s(), planar.steps_per_cpu_s(), kPlanarTarget);
    std::printf("%-14s %12.0f %12.1f %14.0f %10.0f\n", "wheeled", wheeled.steps_per_s(),
                1e6 / wheeled.steps_per_s(), wheeled.steps_per_cpu_s(), kWheeledTarget);
    std::printf("collisions (episode resets): planar %lld, wheeled %lld\n", planar.collisions,
                wheeled.collisions);
  }
  return 0;
}

const bool registered = asl::cli::RegisterCommand(
    {.name = "bench sim",
     .summary = "simulator control steps per second (planar, wheeled, physics-only baseline)",
     .usage = "--world simple|complex|unknown|FILE.json [--seconds 3] [--seed 1] [--json]",
     .run = RunBenchSimCommand});

}  // namespace
