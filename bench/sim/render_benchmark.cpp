// Sensor micro-benchmarks (Google Benchmark): the Kinect at three resolutions, the lidar, the
// fake laser and the ground truth on the shipped worlds. The end-to-end figure, with the
// physics step as the baseline, is `asl bench render`.
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim/camera.h"
#include "sim/ground_truth.h"
#include "sim/lidar.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace {

using asl::sim::Pose2;

const asl::sim::WorldSpec& World(int index) {
  static const std::vector<asl::sim::WorldSpec> worlds = {
      asl::sim::LoadWorld(asl::sim::DefaultAssetsDir() / "worlds/simple.json"),
      asl::sim::LoadWorld(asl::sim::DefaultAssetsDir() / "worlds/complex.json")};
  return worlds.at(index);
}

const asl::sim::RobotModel& Robot() {
  static const asl::sim::RobotModel robot =
      asl::sim::LoadRobotModel(asl::sim::DefaultTurtlebotUrdf());
  return robot;
}

// Seeded robot poses spread over the world's spawn region.
std::vector<Pose2> Poses(const asl::sim::WorldSpec& world) {
  std::mt19937_64 rng(7);
  const auto& start = world.robot_start;
  std::uniform_real_distribution<double> x(start.region_min_m.x(), start.region_max_m.x());
  std::uniform_real_distribution<double> y(start.region_min_m.y(), start.region_max_m.y());
  std::uniform_real_distribution<double> theta(-M_PI, M_PI);
  std::vector<Pose2> poses(256);
  for (Pose2& p : poses) p = {x(rng), y(rng), theta(rng)};
  return poses;
}

// args: world index, width, height
void BM_Kinect(benchmark::State& state) {
  const asl::sim::WorldSpec& world = World(int(state.range(0)));
  asl::sim::RenderScene scene(world);
  asl::sim::KinectCamera camera(Robot(), asl::sim::KinectOptions{.width = int(state.range(1)),
                                                                 .height = int(state.range(2))});
  const std::vector<Pose2> poses = Poses(world);
  size_t i = 0;
  for (auto _ : state) {
    const asl::sim::RgbdImage& image =
        camera.Capture(scene, asl::sim::ToIsometry(poses[i++ % poses.size()]));
    benchmark::DoNotOptimize(image.depth_m.data());
  }
  state.SetLabel(world.name);
}
BENCHMARK(BM_Kinect)
    ->ArgsProduct({{0, 1}, {80}, {60}})
    ->ArgsProduct({{0, 1}, {320}, {240}})
    ->ArgsProduct({{0, 1}, {640}, {480}})
    ->Unit(benchmark::kMicrosecond);

void BM_Lidar(benchmark::State& state) {
  const asl::sim::WorldSpec& world = World(int(state.range(0)));
  asl::sim::Lidar lidar(world, Robot(), asl::sim::LidarOptions{.num_beams = int(state.range(1))});
  std::vector<Pose2> obstacles;
  for (const auto& o : world.obstacles) obstacles.push_back(asl::sim::ObstaclePoseAt(o, 0.0));
  const std::vector<Pose2> poses = Poses(world);
  asl::sim::LaserScan scan;
  size_t i = 0;
  for (auto _ : state) {
    lidar.Scan(poses[i++ % poses.size()], obstacles, 0.0, scan);
    benchmark::DoNotOptimize(scan.ranges_m.data());
  }
  state.SetLabel(world.name);
}
BENCHMARK(BM_Lidar)->ArgsProduct({{0, 1}, {360, 1080}})->Unit(benchmark::kMicrosecond);

void BM_FakeLaser(benchmark::State& state) {
  const asl::sim::WorldSpec& world = World(0);
  asl::sim::RenderScene scene(world);
  asl::sim::KinectCamera camera(Robot(), asl::sim::KinectOptions{.width = 640, .height = 480});
  const asl::sim::RgbdImage image = camera.Capture(scene, asl::sim::ToIsometry(Poses(world)[0]));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        asl::sim::DepthImageToLaserScan(image, camera.intrinsics()).ranges_m.data());
  }
}
BENCHMARK(BM_FakeLaser)->Unit(benchmark::kMicrosecond);

void BM_GroundTruth(benchmark::State& state) {
  const asl::sim::WorldSpec& world = World(int(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(asl::sim::ComputeGroundTruth(world).occupied.data());
  }
  state.SetLabel(world.name);
}
BENCHMARK(BM_GroundTruth)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
