#include "mapping/scan_matcher.h"

#include <cmath>

namespace asl::mapping {

namespace {

// GMapping's fullness threshold: a cell is occupied above 0.1 hits per visit.
bool IsOccupied(const GridCell& cell) { return cell.hits * 10 > cell.visits; }
// ... and "free" below it, unknown cells included (GMapping's unknown value is -1).
bool IsFreeOrUnknown(const GridCell& cell) {
  return cell.visits == 0 || cell.hits * 10 < cell.visits;
}

// exp(-x) for the small x of the score (x = d²/sigma <= ~0.25 inside the kernel): a degree-5
// Taylor polynomial, relative error < 1e-5 there; larger x falls back to std::exp.
inline float ExpNegative(float x) {
  if (x > 0.5f) return std::exp(-x);
  return 1.0f - x * (1.0f - x * (0.5f - x * (1.0f / 6 - x * (1.0f / 24 - x * (1.0f / 120)))));
}

// Floor of a float as an int, without the libm call.
inline int FastFloor(float v) {
  const int i = int(v);
  return i - (v < float(i));
}

// The shared inner loop of the score and the likelihood: squared distance (m²) from each beam
// endpoint to the nearest matching cell mean in the kernel, or a negative value when none.
// Most kernels (with their "free" neighbours) fall inside one patch: that case reads the patch
// directly, the rest goes through OccupancyGrid::Cell.
template <typename PerBeam>
void ForEachBeamMatch(const OccupancyGrid& grid, const Pose2& X_WR, const PreparedScan& scan,
                      const ScanMatcherOptions& options, PerBeam&& per_beam) {
  constexpr int kBits = OccupancyGrid::kPatchBits;
  constexpr int kMask = OccupancyGrid::kPatchMask;
  const float c = float(std::cos(X_WR.theta)), s = float(std::sin(X_WR.theta));
  const float tx = float(X_WR.x), ty = float(X_WR.y);
  const float res = float(grid.resolution_m());
  const float inv_res = 1.0f / res;
  const float mean_scale = res / GridCell::kMeanScale;
  const int k = options.kernel_size;
  const bool check_front = options.require_free_in_front;
  const size_t n = scan.hit_x.size();
  for (size_t i = 0; i < n; ++i) {
    const float hx = tx + c * scan.hit_x[i] - s * scan.hit_y[i];
    const float hy = ty + s * scan.hit_x[i] + c * scan.hit_y[i];
    const float fx = tx + c * scan.free_x[i] - s * scan.free_y[i];
    const float fy = ty + s * scan.free_x[i] + c * scan.free_y[i];
    const int ihx = FastFloor(hx * inv_res), ihy = FastFloor(hy * inv_res);
    const int ofx = FastFloor(fx * inv_res) - ihx, ofy = FastFloor(fy * inv_res) - ihy;
    float best = -1.0f, best_mx = 0.0f, best_my = 0.0f;
    const int x0 = ihx - k - 1, x1 = ihx + k + 1, y0 = ihy - k - 1, y1 = ihy + k + 1;
    const bool one_patch = (x0 >> kBits) == (x1 >> kBits) && (y0 >> kBits) == (y1 >> kBits) &&
                           ofx >= -1 && ofx <= 1 && ofy >= -1 && ofy <= 1;
    // keep the cell whose mean lies nearest the endpoint
    const auto consider = [&](int cx, int cy, const GridCell& cell) {
      const float mx = (float(cx) + 0.5f) * res + float(cell.mean_x) * mean_scale;
      const float my = (float(cy) + 0.5f) * res + float(cell.mean_y) * mean_scale;
      const float d2 = (hx - mx) * (hx - mx) + (hy - my) * (hy - my);
      if (best < 0.0f || d2 < best) {
        best = d2;
        best_mx = mx;
        best_my = my;
      }
    };
    if (one_patch) {
      const GridCell* cells = grid.PatchCells(ihx >> kBits, ihy >> kBits);
      if (cells == nullptr) {
        per_beam(-1.0f, 0.0f, 0.0f);  // nothing known around the endpoint
        continue;
      }
      for (int cy = ihy - k; cy <= ihy + k; ++cy) {
        for (int cx = ihx - k; cx <= ihx + k; ++cx) {
          const GridCell& cell = cells[((cy & kMask) << kBits) | (cx & kMask)];
          if (!IsOccupied(cell)) continue;
          const GridCell& front = cells[(((cy + ofy) & kMask) << kBits) | ((cx + ofx) & kMask)];
          if (check_front && !IsFreeOrUnknown(front)) continue;
          consider(cx, cy, cell);
        }
      }
    } else {
      for (int cy = ihy - k; cy <= ihy + k; ++cy) {
        for (int cx = ihx - k; cx <= ihx + k; ++cx) {
          const GridCell& cell = grid.Cell(cx, cy);
          if (!IsOccupied(cell) ||
              (check_front && !IsFreeOrUnknown(grid.Cell(cx + ofx, cy + ofy)))) {
            continue;
          }
          consider(cx, cy, cell);
        }
      }
    }
    per_beam(best, best_mx, best_my);
  }
}

}  // namespace

PreparedScan PrepareScan(const LaserScan& scan, const Pose2& X_RL, double max_range_m,
                         const ScanMatcherOptions& options, double resolution_m) {
  PreparedScan prepared;
  prepared.X_RL = X_RL;
  const double free_back_m = resolution_m * std::sqrt(2.0);
  unsigned skip = 0;
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    // GMapping's skip counter: every (lskip+1)-th beam
    ++skip;
    skip = skip > unsigned(options.lskip) ? 0 : skip;
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= scan.range_min_m || r >= scan.range_max_m || r > max_range_m ||
        r >= options.max_urange_m || skip != 0) {
      continue;
    }
    const double angle = scan.angle_min_rad + double(i) * scan.angle_increment_rad;
    const Pose2 hit = Compose(X_RL, {r * std::cos(angle), r * std::sin(angle), 0.0});
    const double rf = r - free_back_m;
    const Pose2 free = Compose(X_RL, {rf * std::cos(angle), rf * std::sin(angle), 0.0});
    prepared.hit_x.push_back(float(hit.x));
    prepared.hit_y.push_back(float(hit.y));
    prepared.free_x.push_back(float(free.x));
    prepared.free_y.push_back(float(free.y));
    prepared.range_m.push_back(float(r));
  }
  return prepared;
}

double ScanScore(const OccupancyGrid& grid, const Pose2& X_WR, const PreparedScan& scan,
                 const ScanMatcherOptions& options) {
  float score = 0.0f;
  const float inv_sigma = float(1.0 / options.sigma);
  ForEachBeamMatch(grid, X_WR, scan, options, [&](float d2, float, float) {
    if (d2 >= 0.0f) score += ExpNegative(d2 * inv_sigma);
  });
  return score;
}

ScanLikelihood ScanScoreAndLikelihood(const OccupancyGrid& grid, const Pose2& X_WR,
                                      const PreparedScan& scan, const ScanMatcherOptions& options) {
  ScanLikelihood result;
  const double inv_sigma = 1.0 / options.sigma;
  const double inv_lsigma = 1.0 / options.lsigma;
  const double no_hit = -0.5 * inv_lsigma;
  ForEachBeamMatch(grid, X_WR, scan, options, [&](float d2, float, float) {
    if (d2 >= 0.0f) {
      result.score += ExpNegative(d2 * inv_sigma);
      result.log_likelihood += -d2 * inv_lsigma;
      ++result.matched_beams;
    } else {
      result.log_likelihood += no_hit;
    }
  });
  return result;
}

namespace {

// One round of weighted point-to-point alignment of the endpoints (robot frame) to the cell
// means they matched (world frame): the closed-form 2D Procrustes solution.
Pose2 AlignToCellMeans(const OccupancyGrid& grid, const Pose2& X_WR, const PreparedScan& scan,
                       const ScanMatcherOptions& options) {
  double sw = 0, spx = 0, spy = 0, sqx = 0, sqy = 0;
  std::vector<float> wq;
  wq.reserve(scan.hit_x.size() * 3);
  const float inv_sigma = float(1.0 / options.sigma);
  size_t i = 0;
  ForEachBeamMatch(grid, X_WR, scan, options, [&](float d2, float mx, float my) {
    const float w = d2 >= 0.0f ? ExpNegative(d2 * inv_sigma) : 0.0f;
    wq.push_back(w);
    wq.push_back(mx);
    wq.push_back(my);
    sw += w;
    spx += w * scan.hit_x[i];
    spy += w * scan.hit_y[i];
    sqx += w * mx;
    sqy += w * my;
    ++i;
  });
  if (sw < 3.0) return X_WR;
  const double px = spx / sw, py = spy / sw, qx = sqx / sw, qy = sqy / sw;
  double dot = 0, cross = 0;
  for (size_t j = 0; j < scan.hit_x.size(); ++j) {
    const double w = wq[3 * j];
    if (w == 0.0) continue;
    const double ax = scan.hit_x[j] - px, ay = scan.hit_y[j] - py;
    const double bx = wq[3 * j + 1] - qx, by = wq[3 * j + 2] - qy;
    dot += w * (ax * bx + ay * by);
    cross += w * (ax * by - ay * bx);
  }
  const double theta = std::atan2(cross, dot);
  const double c = std::cos(theta), s = std::sin(theta);
  return {qx - (c * px - s * py), qy - (s * px + c * py), NormalizeAngle(theta)};
}

}  // namespace

MatchResult OptimizePose(const OccupancyGrid& grid, const Pose2& initial, const PreparedScan& scan,
                         const ScanMatcherOptions& options) {
  MatchResult result;
  Pose2 current = initial;
  double current_score = ScanScore(grid, current, scan, options);
  result.evaluations = 1;
  double best_score = -1.0;
  double ldelta = options.lstep_m, adelta = options.astep_rad;
  int refinement = 0;
  // hill climbing over six moves; halve the steps when no move improves
  do {
    if (best_score >= current_score) {
      ++refinement;
      ldelta *= 0.5;
      adelta *= 0.5;
    }
    best_score = current_score;
    Pose2 best_local = current;
    const Pose2 moves[6] = {{ldelta, 0, 0},  {-ldelta, 0, 0}, {0, ldelta, 0},
                            {0, -ldelta, 0}, {0, 0, adelta},  {0, 0, -adelta}};
    for (const Pose2& move : moves) {
      const Pose2 candidate{current.x + move.x, current.y + move.y,
                            NormalizeAngle(current.theta + move.theta)};
      const double score = ScanScore(grid, candidate, scan, options);
      ++result.evaluations;
      if (score > current_score) {
        current_score = score;
        best_local = candidate;
      }
    }
    current = best_local;
  } while (current_score > best_score || refinement < options.iterations);
  // optional sub-cell refinement: iterate the point-to-cell-mean alignment from the climbed
  // pose; the score is nearly flat inside a cell, so accept the result unless it lost matches
  // (score below 98%) or wandered more than a cell from the climbed pose
  if (options.refine_iterations > 0) {
    Pose2 refined = current;
    for (int round = 0; round < options.refine_iterations; ++round) {
      refined = AlignToCellMeans(grid, refined, scan, options);
    }
    const double score = ScanScore(grid, refined, scan, options);
    ++result.evaluations;
    const double cell = grid.resolution_m();
    if (score >= 0.98 * current_score &&
        std::hypot(refined.x - current.x, refined.y - current.y) < cell &&
        std::abs(NormalizeAngle(refined.theta - current.theta)) < options.astep_rad) {
      current = refined;
      current_score = score;
    }
  }
  result.X_WR = current;
  result.score = current_score;
  return result;
}

}  // namespace asl::mapping
