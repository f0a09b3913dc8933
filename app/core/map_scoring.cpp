#include "app/core/map_scoring.h"

#include <cmath>
#include <deque>

namespace asl::app {
namespace {

// The map's class at a world point: -1 unknown (also outside the map), 0 free, 100 occupied.
// The origin's rotation is ignored: our maps are axis-aligned (origin yaw 0).
int8_t MapClassAt(const mapping::TrinaryMap& map, const Eigen::Vector2d& p_m) {
  const int ix = static_cast<int>(std::floor((p_m.x() - map.origin.x) / map.resolution_m));
  const int iy = static_cast<int>(std::floor((p_m.y() - map.origin.y) / map.resolution_m));
  if (ix < 0 || iy < 0 || ix >= map.width || iy >= map.height) return -1;
  return map.cells[static_cast<size_t>(iy) * map.width + ix];
}

}  // namespace

std::vector<uint8_t> ReferenceFreeSpace(const sim::GroundTruthGrid& truth) {
  std::vector<uint8_t> free(truth.occupied.size(), 0);
  const Eigen::Vector2i start = truth.CellOf(truth.spawn_m);
  if (!truth.Contains(start.x(), start.y()) || truth.occupied[truth.Index(start.x(), start.y())]) {
    return free;
  }
  // flood fill through cells that are not occupied at scan height
  std::deque<Eigen::Vector2i> queue{start};
  free[truth.Index(start.x(), start.y())] = 1;
  const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    for (int k = 0; k < 4; ++k) {
      const int nx = c.x() + dx[k], ny = c.y() + dy[k];
      if (!truth.Contains(nx, ny)) continue;
      const size_t i = truth.Index(nx, ny);
      if (free[i] || truth.occupied[i]) continue;
      free[i] = 1;
      queue.push_back({nx, ny});
    }
  }
  return free;
}

MapScore ScoreMap(const mapping::TrinaryMap& map, const sim::GroundTruthGrid& truth,
                  const std::vector<uint8_t>& reference_free) {
  const int w = truth.width, h = truth.height;
  std::vector<int8_t> classes(static_cast<size_t>(w) * h);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      classes[truth.Index(ix, iy)] = MapClassAt(map, truth.CellCenter(ix, iy));
    }
  }
  // the visible surfaces O: occupied cells next to the reference free space
  std::vector<uint8_t> surface(classes.size(), 0);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const size_t i = truth.Index(ix, iy);
      if (!truth.occupied[i]) continue;
      for (int ny = iy - 1; ny <= iy + 1 && !surface[i]; ++ny) {
        for (int nx = ix - 1; nx <= ix + 1; ++nx) {
          if (truth.Contains(nx, ny) && reference_free[truth.Index(nx, ny)]) {
            surface[i] = 1;
            break;
          }
        }
      }
    }
  }
  // whether any cell within one cell of (ix, iy) satisfies `test`
  const auto near = [&](int ix, int iy, auto test) {
    for (int ny = iy - 1; ny <= iy + 1; ++ny) {
      for (int nx = ix - 1; nx <= ix + 1; ++nx) {
        if (truth.Contains(nx, ny) && test(truth.Index(nx, ny))) return true;
      }
    }
    return false;
  };

  size_t free_both = 0, free_either = 0, occupied_map = 0, occupied_correct = 0;
  size_t surfaces = 0, surfaces_found = 0, reachable = 0, reachable_known = 0, explored = 0;
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const size_t i = truth.Index(ix, iy);
      const bool map_free = classes[i] == 0;
      const bool ref_free = reference_free[i] != 0;
      free_both += map_free && ref_free;
      free_either += map_free || ref_free;
      explored += map_free && ref_free;
      if (classes[i] == 100) {
        ++occupied_map;
        occupied_correct += near(ix, iy, [&](size_t j) { return surface[j] != 0; });
      }
      if (surface[i]) {
        ++surfaces;
        surfaces_found += near(ix, iy, [&](size_t j) { return classes[j] == 100; });
      }
      if (truth.reachable[i]) {
        ++reachable;
        reachable_known += classes[i] != -1;
      }
    }
  }
  const double cell_area = truth.resolution_m * truth.resolution_m;
  MapScore score;
  score.iou = free_either ? static_cast<double>(free_both) / free_either : 0.0;
  score.occupied_precision =
      occupied_map ? static_cast<double>(occupied_correct) / occupied_map : 0.0;
  score.occupied_recall = surfaces ? static_cast<double>(surfaces_found) / surfaces : 0.0;
  score.coverage = reachable ? static_cast<double>(reachable_known) / reachable : 0.0;
  score.explored_m2 = explored * cell_area;
  score.reachable_m2 = reachable * cell_area;
  return score;
}

}  // namespace asl::app
