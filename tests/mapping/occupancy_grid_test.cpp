#include "mapping/occupancy_grid.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace asl::mapping {
namespace {

TEST(OccupancyGridTest, BeamsCountVisitsAndHits) {
  OccupancyGrid grid(0.1);
  grid.IntegrateBeam({0.05, 0.05}, {1.05, 0.05}, true);  // cells x = 0..10, y = 0
  for (int ix = 0; ix < 10; ++ix) {
    EXPECT_EQ(grid.Cell(ix, 0).visits, 1) << ix;
    EXPECT_EQ(grid.Cell(ix, 0).hits, 0) << ix;
  }
  EXPECT_EQ(grid.Cell(10, 0).hits, 1);
  EXPECT_FLOAT_EQ(grid.Cell(10, 0).Occupancy(), 1.0f);
  EXPECT_FLOAT_EQ(grid.Cell(3, 0).Occupancy(), 0.0f);
  EXPECT_FLOAT_EQ(grid.Cell(3, 5).Occupancy(), -1.0f);
  // the cell mean is the endpoint, not the cell centre
  const Eigen::Vector2d mean = grid.CellMean(10, 0);
  EXPECT_NEAR(mean.x(), 1.05, 1e-4);
  EXPECT_NEAR(mean.y(), 0.05, 1e-4);
}

TEST(OccupancyGridTest, GrowsInEveryDirectionIncludingNegativeCells) {
  OccupancyGrid grid(0.05);
  grid.AddHit(0, 0, {0.01, 0.01});
  grid.AddHit(-500, 3, {-24.99, 0.16});
  grid.AddHit(700, -900, {35.01, -44.99});
  EXPECT_EQ(grid.Cell(0, 0).hits, 1);
  EXPECT_EQ(grid.Cell(-500, 3).hits, 1);
  EXPECT_EQ(grid.Cell(700, -900).hits, 1);
  EXPECT_EQ(grid.Cell(1, 1).visits, 0);
  const auto bounds = grid.AllocatedCellBounds();
  EXPECT_LE(bounds[0], -500);
  EXPECT_GE(bounds[2], 700);
  EXPECT_LE(bounds[1], -900);
  EXPECT_EQ(grid.PatchCount(), 3);
}

TEST(OccupancyGridTest, CopiesShareUnchangedPatchesAndCopyOnWrite) {
  OccupancyGrid a(0.05);
  for (int i = 0; i < 64; ++i) a.AddHit(i, 0, a.CellCenter(i, 0));  // 4 patches along x
  OccupancyGrid b = a;
  EXPECT_EQ(a.SharedPatchCount(), 4);
  b.AddMiss(1, 0);  // only b's first patch is copied
  EXPECT_EQ(b.Cell(1, 0).visits, 2);
  EXPECT_EQ(a.Cell(1, 0).visits, 1);
  EXPECT_EQ(a.SharedPatchCount(), 3);
  EXPECT_EQ(b.SharedPatchCount(), 3);
  std::vector<const void*> addresses;
  a.AppendPatchAddresses(addresses);
  b.AppendPatchAddresses(addresses);
  std::sort(addresses.begin(), addresses.end());
  EXPECT_EQ(std::unique(addresses.begin(), addresses.end()) - addresses.begin(), 5);
}

TEST(OccupancyGridTest, SnapshotIsCroppedToVisitedCells) {
  OccupancyGrid grid(0.1);
  grid.IntegrateBeam({0.05, 0.05}, {0.55, 0.05}, true);
  const MapSnapshot s = grid.Snapshot();
  EXPECT_EQ(s.width, 6);
  EXPECT_EQ(s.height, 1);
  EXPECT_NEAR(s.origin_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.origin_m.y(), 0.0, 1e-12);
  ASSERT_EQ(s.occupancy.size(), 6u);
  EXPECT_FLOAT_EQ(s.occupancy[0], 0.0f);
  EXPECT_FLOAT_EQ(s.occupancy[5], 1.0f);
}

TEST(OccupancyGridTest, RejectsABadResolution) {
  EXPECT_THROW(OccupancyGrid(0.0), InputError);
  EXPECT_THROW(OccupancyGrid(-1.0), InputError);
}

}  // namespace
}  // namespace asl::mapping
