// Micro-benchmarks of sim::Simulator on the shipped worlds: one control step (0.2 s, 48 physics
// steps) of each drive model under a random policy, the physics-only baseline, and Reset.
//   build/<preset>/bench/sim/sim_bench --benchmark_filter=Step
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "sim/robot_model.h"
#include "sim/simulator.h"
#include "sim/world_io.h"

namespace asl::sim {
namespace {

const char* const kWorlds[] = {"simple", "complex", "unknown"};

const WorldSpec& World(int index) {
  static const WorldSpec worlds[] = {LoadWorld(DefaultAssetsDir() / "worlds" / "simple.json"),
                                     LoadWorld(DefaultAssetsDir() / "worlds" / "complex.json"),
                                     LoadWorld(DefaultAssetsDir() / "worlds" / "unknown.json")};
  return worlds[index];
}

const RobotModel& Robot() {
  static const RobotModel robot = LoadRobotModel(DefaultTurtlebotUrdf());
  return robot;
}

void SimulatorStep(benchmark::State& state, DriveModel model) {
  SimulatorOptions options;
  options.drive_model = model;
  Simulator simulator(World(static_cast<int>(state.range(0))), Robot(), options);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> v(options.v_min_mps, options.v_max_mps);
  std::uniform_real_distribution<double> omega(-options.omega_max_radps, options.omega_max_radps);
  uint64_t episode = 1;
  int64_t collisions = 0;
  for (auto _ : state) {
    const StepResult result = simulator.Step({v(rng), omega(rng)});
    if (result.collision || result.failure) {
      ++collisions;
      simulator.Reset(++episode);
    }
  }
  state.SetLabel(kWorlds[state.range(0)]);
  state.counters["collisions"] = static_cast<double>(collisions);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlanarStep(benchmark::State& state) { SimulatorStep(state, DriveModel::kPlanar); }
void BM_WheeledStep(benchmark::State& state) { SimulatorStep(state, DriveModel::kWheeled); }

void BM_PhysicsOnlyStep(benchmark::State& state) {
  PhysicsOnlyWorld physics(World(static_cast<int>(state.range(0))), Robot(), SimulatorOptions{});
  for (auto _ : state) physics.Step();
  state.SetLabel(kWorlds[state.range(0)]);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Reset(benchmark::State& state) {
  SimulatorOptions options;
  options.drive_model = state.range(1) == 0 ? DriveModel::kPlanar : DriveModel::kWheeled;
  Simulator simulator(World(static_cast<int>(state.range(0))), Robot(), options);
  uint64_t seed = 1;
  for (auto _ : state) simulator.Reset(++seed);
  state.SetLabel(std::string(kWorlds[state.range(0)]) +
                 (state.range(1) == 0 ? " planar" : " wheeled"));
}

BENCHMARK(BM_PlanarStep)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WheeledStep)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PhysicsOnlyStep)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reset)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace asl::sim

BENCHMARK_MAIN();
