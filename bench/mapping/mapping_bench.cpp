// Micro-benchmarks of the SLAM's inner loops on the synthetic room of the tests:
// the scan score (one pose), the hill-climbing match, registering a scan, and copying a
// particle's map with shared patches versus a deep copy (the baseline the sharing replaces).
#include <cmath>

#include <benchmark/benchmark.h>

#include "mapping/occupancy_grid.h"
#include "mapping/scan_matcher.h"

#include "synthetic_room.h"

namespace asl::mapping {
namespace {

const std::vector<testing::Segment>& Room() {
  static const std::vector<testing::Segment> room = testing::MakeRoom();
  return room;
}

void Register(OccupancyGrid& grid, const LaserScan& scan, const Pose2& pose) {
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (r >= scan.range_max_m) continue;
    const double a = pose.theta + scan.angle_min_rad + double(i) * scan.angle_increment_rad;
    grid.IntegrateBeam({pose.x, pose.y}, {pose.x + r * std::cos(a), pose.y + r * std::sin(a)},
                       true);
  }
}

OccupancyGrid RoomMap() {
  OccupancyGrid grid(0.05);
  for (const Pose2& pose : {Pose2{2.0, 1.0, 0.3}, Pose2{5.0, 3.5, 1.6}, Pose2{8.5, 6.0, -2.5},
                            Pose2{1.5, 4.0, -0.8}, Pose2{6.0, 6.5, 3.0}}) {
    Register(grid, testing::Raycast(Room(), pose), pose);
  }
  return grid;
}

void BM_ScanScore(benchmark::State& state) {
  const OccupancyGrid grid = RoomMap();
  const Pose2 truth{4.6, 2.8, 0.9};
  const ScanMatcherOptions options;
  const PreparedScan scan = PrepareScan(testing::Raycast(Room(), truth), {}, 80.0, options, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(ScanScore(grid, truth, scan, options));
  state.SetItemsProcessed(state.iterations() * int64_t(scan.hit_x.size()));  // beams
}
BENCHMARK(BM_ScanScore);

void BM_OptimizePose(benchmark::State& state) {
  const OccupancyGrid grid = RoomMap();
  const Pose2 truth{4.6, 2.8, 0.9};
  const ScanMatcherOptions options;
  const PreparedScan scan = PrepareScan(testing::Raycast(Room(), truth), {}, 80.0, options, 0.05);
  int evaluations = 0;
  for (auto _ : state) {
    const MatchResult m =
        OptimizePose(grid, {truth.x + 0.05, truth.y - 0.03, truth.theta + 0.03}, scan, options);
    evaluations += m.evaluations;
    benchmark::DoNotOptimize(m);
  }
  state.counters["evaluations"] = double(evaluations) / double(state.iterations());
}
BENCHMARK(BM_OptimizePose);

void BM_RegisterScan(benchmark::State& state) {
  OccupancyGrid grid = RoomMap();
  const Pose2 pose{4.6, 2.8, 0.9};
  const LaserScan scan = testing::Raycast(Room(), pose);
  for (auto _ : state) Register(grid, scan, pose);
}
BENCHMARK(BM_RegisterScan);

// copying a particle's map: the shared-patch copy (a table of pointers) ...
void BM_CopySharedMap(benchmark::State& state) {
  const OccupancyGrid parent = RoomMap();
  for (auto _ : state) {
    OccupancyGrid child = parent;
    benchmark::DoNotOptimize(child);
  }
}
BENCHMARK(BM_CopySharedMap);

// ... against the baseline it replaces, a deep copy of every cell
void BM_CopyDeepMap(benchmark::State& state) {
  const OccupancyGrid parent = RoomMap();
  const std::array<int, 4> b = parent.AllocatedCellBounds();
  for (auto _ : state) {
    std::vector<GridCell> copy;
    copy.reserve(size_t(b[2] - b[0] + 1) * size_t(b[3] - b[1] + 1));
    for (int y = b[1]; y <= b[3]; ++y) {
      for (int x = b[0]; x <= b[2]; ++x) copy.push_back(parent.Cell(x, y));
    }
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyDeepMap);

}  // namespace
}  // namespace asl::mapping

BENCHMARK_MAIN();
