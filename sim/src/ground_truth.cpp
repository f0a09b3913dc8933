#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "common/error.h"

#include "planar_section.h"

namespace asl::sim {

bool GroundTruthGrid::IsOccupied(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2i c = CellOf(p_m);
  return Contains(c.x(), c.y()) && occupied[Index(c.x(), c.y())] != 0;
}

bool GroundTruthGrid::IsReachable(const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2i c = CellOf(p_m);
  return Contains(c.x(), c.y()) && reachable[Index(c.x(), c.y())] != 0;
}

size_t GroundTruthGrid::OccupiedCount() const {
  return std::count(occupied.begin(), occupied.end(), uint8_t{1});
}

size_t GroundTruthGrid::ReachableCount() const {
  return std::count(reachable.begin(), reachable.end(), uint8_t{1});
}

double GroundTruthGrid::ReachableArea_m2() const {
  return static_cast<double>(ReachableCount()) * resolution_m * resolution_m;
}

GroundTruthGrid ComputeGroundTruth(const WorldSpec& world, const GroundTruthOptions& options) {
  ThrowUnless(std::isfinite(options.resolution_m) && options.resolution_m >= 0.005 &&
                  options.resolution_m <= 1.0,
              "GroundTruthOptions: resolution_m must be in [0.005, 1] m (usually 0.05)");
  ThrowUnless(std::isfinite(options.scan_height_m) && options.scan_height_m >= 0.0 &&
                  std::isfinite(options.robot_radius_m) && options.robot_radius_m >= 0.0 &&
                  std::isfinite(options.robot_height_m) && options.robot_height_m > 0.0,
              "GroundTruthOptions: scan_height_m, robot_radius_m >= 0 and robot_height_m > 0");

  GroundTruthGrid grid;
  grid.resolution_m = options.resolution_m;
  grid.origin_m = world.bounds.min_m;
  const Eigen::Vector2d extent = world.bounds.max_m - world.bounds.min_m;
  grid.width = std::max(1, static_cast<int>(std::ceil(extent.x() / options.resolution_m - 1e-9)));
  grid.height = std::max(1, static_cast<int>(std::ceil(extent.y() / options.resolution_m - 1e-9)));
  ThrowUnless(static_cast<double>(grid.width) * grid.height <= 64e6,
              world.name +
                  ": the ground-truth grid would exceed 64 M cells; use a coarser "
                  "resolution_m");
  const size_t cells = static_cast<size_t>(grid.width) * grid.height;
  grid.occupied.assign(cells, 0);
  grid.reachable.assign(cells, 0);
  grid.clearance_m.assign(cells, std::numeric_limits<float>::infinity());

  // occupancy: every element of the cut at scan height marks the cells it overlaps
  const internal::PlanarSection scan_cut =
      internal::BuildSection(world, {.heights_m = {options.scan_height_m},
                                     .include_moving_obstacles = options.include_moving_obstacles});
  const double half = 0.5 * options.resolution_m;
  for (const internal::SectionElement& e : scan_cut.elements) {
    const Eigen::Vector2d center = e.BoundCenterWorld();
    const Eigen::Vector2i lo = grid.CellOf(center.array() - e.bound_radius_m);
    const Eigen::Vector2i hi = grid.CellOf(center.array() + e.bound_radius_m);
    for (int iy = std::max(0, lo.y()); iy <= std::min(grid.height - 1, hi.y()); ++iy) {
      for (int ix = std::max(0, lo.x()); ix <= std::min(grid.width - 1, hi.x()); ++ix) {
        if (e.OverlapsSquare(grid.CellCenter(ix, iy), half)) grid.occupied[grid.Index(ix, iy)] = 1;
      }
    }
  }

  // clearance: exact distance from each cell centre to the footprint (everything the robot's
  // body can touch, cut at several heights up to its top)
  std::vector<double> heights;
  for (double h = 0.01; h < options.robot_height_m; h += 0.05) heights.push_back(h);
  heights.push_back(options.robot_height_m);
  const internal::PlanarSection footprint = internal::BuildSection(
      world, {.heights_m = heights, .include_moving_obstacles = options.include_moving_obstacles});
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      grid.clearance_m[grid.Index(ix, iy)] =
          static_cast<float>(footprint.Distance(grid.CellCenter(ix, iy)));
    }
  }
  const auto free_for_robot = [&](int ix, int iy) {
    // the disc must also stay inside the world's bounds
    const Eigen::Vector2d c = grid.CellCenter(ix, iy);
    const double r = options.robot_radius_m;
    const bool inside = c.x() - r >= world.bounds.min_m.x() &&
                        c.x() + r <= world.bounds.max_m.x() &&
                        c.y() - r >= world.bounds.min_m.y() && c.y() + r <= world.bounds.max_m.y();
    return inside && grid.clearance_m[grid.Index(ix, iy)] > r;
  };

  // the spawn: given, the world's fixed start, or the free cell nearest the spawn region's centre
  Eigen::Vector2i start(-1, -1);
  if (options.spawn_m || world.robot_start.pose) {
    const Eigen::Vector2d p =
        options.spawn_m ? *options.spawn_m
                        : Eigen::Vector2d(world.robot_start.pose->x, world.robot_start.pose->y);
    const Eigen::Vector2i c = grid.CellOf(p);
    ThrowUnless(grid.Contains(c.x(), c.y()) && free_for_robot(c.x(), c.y()),
                world.name + ": the ground truth's spawn (" + std::to_string(p.x()) + ", " +
                    std::to_string(p.y()) + ") is not free for a robot of radius " +
                    std::to_string(options.robot_radius_m) + " m; move the robot's start");
    start = c;
    grid.spawn_m = p;
  } else {
    const Eigen::Vector2d center =
        0.5 * (world.robot_start.region_min_m + world.robot_start.region_max_m);
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector2i lo = grid.CellOf(world.robot_start.region_min_m);
    const Eigen::Vector2i hi = grid.CellOf(world.robot_start.region_max_m);
    for (int iy = std::max(0, lo.y()); iy <= std::min(grid.height - 1, hi.y()); ++iy) {
      for (int ix = std::max(0, lo.x()); ix <= std::min(grid.width - 1, hi.x()); ++ix) {
        const double d = (grid.CellCenter(ix, iy) - center).squaredNorm();
        if (d < best && free_for_robot(ix, iy)) {
          best = d;
          start = {ix, iy};
        }
      }
    }
    ThrowUnless(start.x() >= 0, world.name +
                                    ": no cell of the robot's spawn region is free for a robot "
                                    "of radius " +
                                    std::to_string(options.robot_radius_m) +
                                    " m; enlarge robot_start.region or move obstacles");
    grid.spawn_m = grid.CellCenter(start.x(), start.y());
  }

  // reachability: 4-connected flood fill from the spawn
  std::vector<Eigen::Vector2i> stack{start};
  grid.reachable[grid.Index(start.x(), start.y())] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    static constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& step : kSteps) {
      const int ix = c.x() + step[0];
      const int iy = c.y() + step[1];
      if (!grid.Contains(ix, iy) || grid.reachable[grid.Index(ix, iy)]) continue;
      if (!free_for_robot(ix, iy)) continue;
      grid.reachable[grid.Index(ix, iy)] = 1;
      stack.emplace_back(ix, iy);
    }
  }
  return grid;
}

}  // namespace asl::sim
