// asl bench render: the sensors' cost on one core, with the physics step measured in the same
// run as the baseline. A trajectory is driven first (random seeded commands, planar model);
// each sensor is then timed over the recorded states, so its figure holds no physics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "app/cli/cli.h"
#include "rl/exploration_env.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"
#include "sim/simulator.h"
#include "sim/world_io.h"

namespace {

// CPU time of this thread (s): what one core spends, whatever else the machine runs.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// One measurement: microseconds per call, in thread CPU time and in wall time.
struct Timing {
  double cpu_us = 0.0;
  double wall_us = 0.0;
};

// Runs `body(i)` for i in [0, count) `repeats` times after one warm-up pass.
Timing Measure(int count, int repeats, const std::function<void(int)>& body) {
  for (int i = 0; i < std::min(count, 50); ++i) body(i);
  const double cpu0 = ThreadCpuSeconds();
  const double wall0 = WallSeconds();
  for (int r = 0; r < repeats; ++r) {
    for (int i = 0; i < count; ++i) body(i);
  }
  const double calls = double(count) * repeats;
  return {1e6 * (ThreadCpuSeconds() - cpu0) / calls, 1e6 * (WallSeconds() - wall0) / calls};
}

// A recorded instant of the trajectory.
struct Sample {
  asl::sim::Pose2 X_WR;
  Eigen::Isometry3d X_WB;
  std::vector<asl::sim::Pose2> obstacles;
  double time_s = 0.0;
};

int RunBenchRenderCommand(asl::cli::Arguments& args) {
  const std::filesystem::path default_world = asl::sim::DefaultAssetsDir() / "worlds/simple.json";
  const std::filesystem::path world_path =
      args.String("--world", default_world.string(), "a world file (JSON)");
  const long long frames = args.Integer("--frames", 400);
  const long long repeats = args.Integer("--repeats", 5);
  const long long seed = args.Integer("--seed", 1);
  const bool json = args.Switch("--json");
  args.Finish();
  asl::ThrowUnless(frames >= 10 && frames <= 100000,
                   "asl bench render: --frames must be in [10, 100000]");
  asl::ThrowUnless(repeats >= 1 && repeats <= 1000,
                   "asl bench render: --repeats must be in [1, 1000]");
  asl::ThrowUnless(seed >= 0, "asl bench render: --seed must be >= 0");

  const asl::sim::WorldSpec world = asl::sim::LoadWorld(world_path);
  const asl::sim::RobotModel robot = asl::sim::LoadRobotModel(asl::sim::DefaultTurtlebotUrdf());
  asl::sim::SimulatorOptions sim_options;
  sim_options.drive_model = asl::sim::DriveModel::kPlanar;
  sim_options.seed = uint64_t(seed);
  asl::sim::Simulator simulator(world, robot, sim_options);
  std::mt19937_64 rng{static_cast<uint64_t>(seed)};
  std::uniform_real_distribution<double> v(sim_options.v_min_mps, sim_options.v_max_mps);
  std::uniform_real_distribution<double> omega(-sim_options.omega_max_radps,
                                               sim_options.omega_max_radps);
  const auto random_command = [&] { return asl::sim::VelocityCommand{v(rng), omega(rng)}; };
  int resets = 0;
  const auto step = [&] {
    const asl::sim::StepResult result = simulator.Step(random_command());
    if (result.collision || result.failure) {
      simulator.Reset(rng());
      ++resets;
    }
  };

  // record a trajectory
  std::vector<Sample> samples;
  samples.reserve(size_t(frames));
  for (long long i = 0; i < frames; ++i) {
    step();
    samples.push_back({simulator.robot_pose(), simulator.robot_pose_3d(),
                       simulator.obstacle_poses(), simulator.time_s()});
  }

  // sensors over the recorded states
  asl::sim::RenderScene scene(world);
  const auto kinect = [&](int width, int height) {
    asl::sim::KinectCamera camera(robot, asl::sim::KinectOptions{.width = width, .height = height});
    return Measure(int(frames), int(repeats), [&](int i) {
      scene.SetObstaclePoses(samples[i].obstacles);
      camera.Capture(scene, samples[i].X_WB);
    });
  };
  const Timing camera_80 = kinect(80, 60);
  const Timing camera_320 = kinect(320, 240);
  const Timing camera_640 = kinect(640, 480);
  asl::sim::Lidar lidar(world, robot, asl::sim::LidarOptions{.seed = uint64_t(seed)});
  asl::sim::LaserScan scan;
  const Timing lidar_360 = Measure(int(frames), int(repeats), [&](int i) {
    lidar.Scan(samples[i].X_WR, samples[i].obstacles, samples[i].time_s, scan);
  });
  asl::sim::KinectCamera fake_laser_camera(robot,
                                           asl::sim::KinectOptions{.width = 640, .height = 480});
  scene.SetObstaclePoses(samples[0].obstacles);
  const asl::sim::RgbdImage depth_image = fake_laser_camera.Capture(scene, samples[0].X_WB);
  const Timing fake_laser = Measure(int(frames), int(repeats), [&](int) {
    scan = asl::sim::DepthImageToLaserScan(depth_image, fake_laser_camera.intrinsics());
  });

  // the baseline: a planar control step (0.2 s) alone, then a full environment step
  simulator.Reset(uint64_t(seed));
  const Timing physics = Measure(int(frames), int(repeats), [&](int) { step(); });
  simulator.Reset(uint64_t(seed));
  asl::sim::KinectCamera env_camera(robot, asl::sim::KinectOptions{});
  const Timing env_step = Measure(int(frames), int(repeats), [&](int) {
    step();
    scene.SetObstaclePoses(simulator.obstacle_poses());
    env_camera.Capture(scene, simulator.robot_pose_3d());
  });

  // the same step observing 16 range sectors too (ExplorationEnvOptions::range_sectors): a
  // scan of 4 beams per sector besides the frame
  simulator.Reset(uint64_t(seed));
  asl::sim::Lidar sector_lidar(
      world, robot,
      asl::sim::LidarOptions{.num_beams = 16 * asl::rl::kBeamsPerRangeSector,
                             .max_range_m = 2.0,
                             .seed = uint64_t(seed)});
  const Timing env_step_sectors = Measure(int(frames), int(repeats), [&](int) {
    step();
    scene.SetObstaclePoses(simulator.obstacle_poses());
    env_camera.Capture(scene, simulator.robot_pose_3d());
    sector_lidar.Scan(simulator.robot_pose(), simulator.obstacle_poses(), simulator.time_s(), scan);
  });

  const double env_steps_per_s = 1e6 / env_step.cpu_us;
  const bool pass = camera_80.cpu_us <= 60.0 && camera_320.cpu_us <= 600.0 &&
                    lidar_360.cpu_us <= 1000.0 && env_steps_per_s >= 3000.0;
  if (json) {
    asl::cli::PrintJson(
        {{"world", world_path.string()},
         {"frames", frames},
         {"repeats", repeats},
         {"seed", seed},
         {"clock", "thread_cpu"},
         {"triangles", scene.TriangleCount(asl::sim::RenderObjectKind::kWall) +
                           scene.TriangleCount(asl::sim::RenderObjectKind::kObstacle) +
                           scene.TriangleCount(asl::sim::RenderObjectKind::kFloor)},
         {"camera_80x60_us", camera_80.cpu_us},
         {"camera_320x240_us", camera_320.cpu_us},
         {"camera_640x480_us", camera_640.cpu_us},
         {"lidar_360_us", lidar_360.cpu_us},
         {"fake_laser_640x480_us", fake_laser.cpu_us},
         {"physics_step_us", physics.cpu_us},
         {"env_step_us", env_step.cpu_us},
         {"env_steps_per_s", env_steps_per_s},
         {"env_step_16_sectors_us", env_step_sectors.cpu_us},
         {"env_step_16_sectors_over_env_step", env_step_sectors.cpu_us / env_step.cpu_us},
         {"camera_80x60_over_physics", camera_80.cpu_us / physics.cpu_us},
         {"wall",
          {{"camera_80x60_us", camera_80.wall_us},
           {"camera_320x240_us", camera_320.wall_us},
           {"camera_640x480_us", camera_640.wall_us},
           {"lidar_360_us", lidar_360.wall_us},
           {"physics_step_us", physics.wall_us},
           {"env_steps_per_s", 1e6 / env_step.wall_us}}},
         {"resets", resets},
         {"targets_met", pass}});
  } else {
    std::printf("%s, %lld recorded states x %lld repeats, thread CPU time (wall in brackets)\n",
                world_path.c_str(), frames, repeats);
    const auto row = [](const char* name, const Timing& t, const char* target) {
      std::printf("  %-26s %9.1f us  (%9.1f)   %s\n", name, t.cpu_us, t.wall_us, target);
    };
    row("camera 80x60 RGB-D", camera_80, "target <= 60 us");
    row("camera 320x240 RGB-D", camera_320, "target <= 600 us");
    row("camera 640x480 RGB-D", camera_640, "");
    row("lidar 360 beams", lidar_360, "target <= 1000 us");
    row("fake laser from 640x480", fake_laser, "");
    row("physics step (planar 0.2s)", physics, "baseline");
    row("env step (+80x60 frame)", env_step, "");
    row("env step + 16 range sectors", env_step_sectors, "");
    std::printf("  env steps per second        %9.0f           target >= 3000\n", env_steps_per_s);
    std::printf("  80x60 frame = %.2f physics steps; targets %s\n",
                camera_80.cpu_us / physics.cpu_us, pass ? "met" : "NOT met");
  }
  return 0;
}

const bool registered = asl::cli::RegisterCommand({
    .name = "bench render",
    .summary = "time the cameras, the lidar and a full environment step against the physics step",
    .usage =
        "asl bench render [--world W] [--frames N] [--repeats R] [--seed S] [--json]\n"
        "  Drives the planar Turtlebot2 with seeded random commands for N control steps\n"
        "  (default 400, assets/worlds/simple.json), then times on this thread: the Kinect at\n"
        "  80x60, 320x240 and 640x480, the 360-beam lidar and the fake laser over the recorded\n"
        "  states, the physics step alone (the baseline) and a full environment step (physics\n"
        "  + obstacle update + one 80x60 frame), and that step with 16 lidar range sectors\n"
        "  (a 64-beam scan) besides. Figures are thread CPU time per call (one\n"
        "  core, unaffected by other processes' scheduling); wall-clock figures are in 'wall'.",
    .run = RunBenchRenderCommand,
});

}  // namespace
