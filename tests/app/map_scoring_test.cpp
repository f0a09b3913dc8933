#include "app/core/map_scoring.h"

#include <gtest/gtest.h>

namespace asl::app {
namespace {

// A 2 × 2 m room of 0.1 m cells: walls one cell thick on the border, all inside free and
// reachable.
sim::GroundTruthGrid SmallRoom() {
  sim::GroundTruthGrid truth;
  truth.resolution_m = 0.1;
  truth.width = truth.height = 20;
  truth.occupied.assign(400, 0);
  truth.reachable.assign(400, 0);
  truth.clearance_m.assign(400, 1.0f);
  for (int iy = 0; iy < 20; ++iy) {
    for (int ix = 0; ix < 20; ++ix) {
      const bool border = ix == 0 || iy == 0 || ix == 19 || iy == 19;
      truth.occupied[truth.Index(ix, iy)] = border;
      truth.reachable[truth.Index(ix, iy)] = ix >= 3 && iy >= 3 && ix <= 16 && iy <= 16;
    }
  }
  truth.spawn_m = {1.0, 1.0};
  return truth;
}

// The map a perfect SLAM would draw of it, shifted by (dx, dy) cells.
mapping::TrinaryMap PerfectMap(const sim::GroundTruthGrid& truth, int dx = 0, int dy = 0) {
  mapping::TrinaryMap map;
  map.width = truth.width;
  map.height = truth.height;
  map.resolution_m = truth.resolution_m;
  map.origin = {dx * truth.resolution_m, dy * truth.resolution_m, 0.0};
  map.cells.resize(truth.occupied.size());
  for (size_t i = 0; i < truth.occupied.size(); ++i) map.cells[i] = truth.occupied[i] ? 100 : 0;
  return map;
}

TEST(MapScoringTest, ReferenceFreeSpaceIsTheInsideOfTheRoom) {
  const sim::GroundTruthGrid truth = SmallRoom();
  const std::vector<uint8_t> free = ReferenceFreeSpace(truth);
  int count = 0;
  for (uint8_t f : free) count += f;
  EXPECT_EQ(count, 18 * 18);
}

TEST(MapScoringTest, APerfectMapScoresOne) {
  const sim::GroundTruthGrid truth = SmallRoom();
  const MapScore score = ScoreMap(PerfectMap(truth), truth, ReferenceFreeSpace(truth));
  EXPECT_DOUBLE_EQ(score.iou, 1.0);
  EXPECT_DOUBLE_EQ(score.occupied_precision, 1.0);
  EXPECT_DOUBLE_EQ(score.occupied_recall, 1.0);
  EXPECT_DOUBLE_EQ(score.coverage, 1.0);
  EXPECT_NEAR(score.explored_m2, 18 * 18 * 0.01, 1e-9);
  EXPECT_NEAR(score.reachable_m2, 14 * 14 * 0.01, 1e-9);
}

TEST(MapScoringTest, AnEmptyMapScoresZero) {
  const sim::GroundTruthGrid truth = SmallRoom();
  mapping::TrinaryMap map = PerfectMap(truth);
  std::fill(map.cells.begin(), map.cells.end(), int8_t{-1});
  const MapScore score = ScoreMap(map, truth, ReferenceFreeSpace(truth));
  EXPECT_EQ(score.iou, 0.0);
  EXPECT_EQ(score.coverage, 0.0);
  EXPECT_EQ(score.explored_m2, 0.0);
}

TEST(MapScoringTest, AShiftedMapLosesIouButKeepsSurfacesWithinOneCell) {
  const sim::GroundTruthGrid truth = SmallRoom();
  const MapScore shifted = ScoreMap(PerfectMap(truth, 1, 0), truth, ReferenceFreeSpace(truth));
  // the shifted free square overlaps 17 of 18 columns: IoU = 17·18 / (19·18)
  EXPECT_NEAR(shifted.iou, 17.0 / 19.0, 1e-9);
  EXPECT_GT(shifted.occupied_precision, 0.9);
  const MapScore far = ScoreMap(PerfectMap(truth, 3, 0), truth, ReferenceFreeSpace(truth));
  EXPECT_LT(far.iou, shifted.iou);
  EXPECT_LT(far.occupied_precision, 0.8);
}

}  // namespace
}  // namespace asl::app
