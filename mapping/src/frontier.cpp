#include "mapping/frontier.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>

#include "common/error.h"

namespace asl::mapping {
namespace {

constexpr int8_t kUnknown = -1;
constexpr int8_t kFree = 0;

// The 8 neighbours and the length of each step (in cells).
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kStep[8] = {1, 1, 1, 1, M_SQRT2, M_SQRT2, M_SQRT2, M_SQRT2};

void CheckOptions(const FrontierOptions& o) {
  const auto check = [](bool ok, const std::string& field, const std::string& rule) {
    if (!ok) throw InputError("frontier options: " + field + ": " + rule);
  };
  check(std::isfinite(o.clearance_m) && o.clearance_m >= 0, "clearance_m", "must be >= 0 (m)");
  check(o.min_frontier_cells >= 1, "min_frontier_cells", "must be >= 1");
  check(std::isfinite(o.lookahead_m) && o.lookahead_m > 0, "lookahead_m", "must be > 0 (m)");
  check(std::isfinite(o.max_start_search_m) && o.max_start_search_m >= 0, "max_start_search_m",
        "must be >= 0 (m)");
  check(std::isfinite(o.exclusion_radius_m) && o.exclusion_radius_m >= 0, "exclusion_radius_m",
        "must be >= 0 (m)");
}

}  // namespace

FrontierGuidance GuideToFrontier(const TrinaryMap& map, const Eigen::Vector2d& robot_m,
                                 const FrontierOptions& options,
                                 const std::vector<Eigen::Vector2d>& excluded_m) {
  CheckOptions(options);
  FrontierGuidance guidance;
  const int w = map.width, h = map.height;
  if (w <= 0 || h <= 0 || map.cells.size() != size_t(w) * size_t(h)) return guidance;
  const auto index = [w](int x, int y) { return size_t(y) * size_t(w) + size_t(x); };
  const auto inside = [w, h](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
  const double res = map.resolution_m;

  // traversable: free and at least clearance_m from every occupied cell (a disk around each)
  std::vector<uint8_t> traversable(map.cells.size(), 0);
  for (size_t i = 0; i < map.cells.size(); ++i) traversable[i] = map.cells[i] == kFree;
  const int r = int(std::ceil(options.clearance_m / res));
  const double r2 = (options.clearance_m / res) * (options.clearance_m / res);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (map.cells[index(x, y)] == kUnknown || map.cells[index(x, y)] == kFree) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r2 || !inside(x + dx, y + dy)) continue;
          traversable[index(x + dx, y + dy)] = 0;
        }
      }
    }
  }

  // frontier cells: traversable with an unknown 4-neighbour (the map's edge counts as unknown),
  // and not near an excluded point
  const double exclusion2 = options.exclusion_radius_m * options.exclusion_radius_m;
  const auto is_excluded = [&](int x, int y) {
    const Eigen::Vector2d c(map.origin.x + (x + 0.5) * res, map.origin.y + (y + 0.5) * res);
    for (const Eigen::Vector2d& e : excluded_m) {
      if ((c - e).squaredNorm() <= exclusion2) return true;
    }
    return false;
  };
  std::vector<uint8_t> frontier(map.cells.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!traversable[index(x, y)] || is_excluded(x, y)) continue;
      for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (!inside(nx, ny) || map.cells[index(nx, ny)] == kUnknown) {
          frontier[index(x, y)] = 1;
          break;
        }
      }
    }
  }

  // keep the clusters (8-connected) of at least min_frontier_cells
  std::vector<int> sources;
  {
    std::vector<uint8_t> seen(map.cells.size(), 0);
    std::vector<int> cluster, stack;
    for (int start = 0; start < w * h; ++start) {
      if (!frontier[size_t(start)] || seen[size_t(start)]) continue;
      cluster.clear();
      stack.assign(1, start);
      seen[size_t(start)] = 1;
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        cluster.push_back(c);
        for (int k = 0; k < 8; ++k) {
          const int nx = c % w + kDx[k], ny = c / w + kDy[k];
          if (!inside(nx, ny) || !frontier[index(nx, ny)] || seen[index(nx, ny)]) continue;
          seen[index(nx, ny)] = 1;
          stack.push_back(int(index(nx, ny)));
        }
      }
      if (int(cluster.size()) < options.min_frontier_cells) continue;
      ++guidance.clusters;
      guidance.frontier_cells += int(cluster.size());
      sources.insert(sources.end(), cluster.begin(), cluster.end());
    }
  }
  if (sources.empty()) return guidance;

  // path lengths to the nearest frontier over traversable cells (multi-source Dijkstra, m)
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> distance(map.cells.size(), kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (const int s : sources) {
    distance[size_t(s)] = 0.0;
    open.emplace(0.0, s);
  }
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > distance[size_t(c)]) continue;
    for (int k = 0; k < 8; ++k) {
      const int nx = c % w + kDx[k], ny = c / w + kDy[k];
      if (!inside(nx, ny) || !traversable[index(nx, ny)]) continue;
      // no corner cutting: a diagonal step needs both side cells traversable
      if (k >= 4 && (!traversable[index(c % w + kDx[k], c / w)] ||
                     !traversable[index(c % w, c / w + kDy[k])])) {
        continue;
      }
      const double nd = d + kStep[k] * res;
      if (nd < distance[index(nx, ny)]) {
        distance[index(nx, ny)] = nd;
        open.emplace(nd, int(index(nx, ny)));
      }
    }
  }

  // the start: the robot's cell, or the reachable cell nearest to it within max_start_search_m
  const int rx = int(std::floor((robot_m.x() - map.origin.x) / res));
  const int ry = int(std::floor((robot_m.y() - map.origin.y) / res));
  int start = -1;
  {
    const int search = int(std::ceil(options.max_start_search_m / res));
    double best = kInf;
    for (int dy = -search; dy <= search; ++dy) {
      for (int dx = -search; dx <= search; ++dx) {
        const int x = rx + dx, y = ry + dy;
        if (!inside(x, y) || !std::isfinite(distance[index(x, y)])) continue;
        const double d2 = double(dx) * dx + double(dy) * dy;
        if (d2 > double(search) * search) continue;
        if (d2 < best) {
          best = d2;
          start = int(index(x, y));
        }
      }
    }
  }
  if (start < 0) return guidance;

  // walk down the distance field: the waypoint lookahead_m along, the goal at its end
  guidance.found = true;
  guidance.path_length_m = distance[size_t(start)];
  const auto descend = [&](int cell, double length_m) {
    double walked = 0.0;
    while (distance[size_t(cell)] > 0.0 && walked < length_m) {
      int next = cell;
      double next_d = distance[size_t(cell)];
      double step = 0.0;
      for (int k = 0; k < 8; ++k) {
        const int nx = cell % w + kDx[k], ny = cell / w + kDy[k];
        if (!inside(nx, ny) || distance[index(nx, ny)] >= next_d) continue;
        next = int(index(nx, ny));
        next_d = distance[size_t(next)];
        step = kStep[k] * res;
      }
      if (next == cell) break;
      cell = next;
      walked += step;
    }
    return cell;
  };
  const auto centre = [&](int cell) {
    return Eigen::Vector2d(map.origin.x + (cell % w + 0.5) * res,
                           map.origin.y + (cell / w + 0.5) * res);
  };
  const int waypoint = descend(start, options.lookahead_m);
  guidance.waypoint_m = centre(waypoint);
  guidance.goal_m = centre(descend(waypoint, kInf));
  return guidance;
}

FrontierProgress::FrontierProgress(const FrontierProgressOptions& options) : options_(options) {
  const auto check = [](bool ok, const std::string& field, const std::string& rule) {
    if (!ok) throw InputError("frontier progress options: " + field + ": " + rule);
  };
  check(std::isfinite(options.timeout_s) && options.timeout_s > 0, "timeout_s", "must be > 0 (s)");
  check(std::isfinite(options.min_progress_m) && options.min_progress_m >= 0, "min_progress_m",
        "must be >= 0 (m)");
  check(std::isfinite(options.same_goal_m) && options.same_goal_m >= 0, "same_goal_m",
        "must be >= 0 (m)");
}

bool FrontierProgress::Stalled(const FrontierGuidance& plan, double now_s) {
  if (!plan.found) {
    tracking_ = false;
    return false;
  }
  if (!tracking_ || (plan.goal_m - goal_m_).norm() > options_.same_goal_m) {
    tracking_ = true;
    goal_m_ = plan.goal_m;
    best_path_length_m_ = plan.path_length_m;
    best_since_s_ = now_s;
    return false;
  }
  if (plan.path_length_m <= best_path_length_m_ - options_.min_progress_m) {
    best_path_length_m_ = plan.path_length_m;
    best_since_s_ = now_s;
    return false;
  }
  if (now_s - best_since_s_ < options_.timeout_s) return false;
  tracking_ = false;
  return true;
}

}  // namespace asl::mapping
