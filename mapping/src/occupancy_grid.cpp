#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>
#include <unordered_set>

#include "common/assert.h"
#include "common/error.h"

namespace asl::mapping {

const GridCell OccupancyGrid::kUnknownCell{};

OccupancyGrid::OccupancyGrid(double resolution_m)
    : resolution_m_(resolution_m), inverse_resolution_(1.0 / resolution_m) {
  ThrowUnless(std::isfinite(resolution_m) && resolution_m > 0.0,
              "OccupancyGrid: resolution_m must be a positive number of metres (got " +
                  std::to_string(resolution_m) + ")");
}

Eigen::Vector2d OccupancyGrid::CellMean(int ix, int iy) const {
  const GridCell& cell = Cell(ix, iy);
  Eigen::Vector2d p = CellCenter(ix, iy);
  if (cell.hits == 0) return p;
  const double scale = resolution_m_ / GridCell::kMeanScale;
  return {p.x() + cell.mean_x * scale, p.y() + cell.mean_y * scale};
}

void OccupancyGrid::GrowToInclude(int px, int py) {
  if (patches_x_ == 0) {
    // first write: a table of 8×8 patches around it
    patch_x0_ = px - 4;
    patch_y0_ = py - 4;
    patches_x_ = 8;
    patches_y_ = 8;
    patches_.assign(size_t(patches_x_) * patches_y_, nullptr);
    return;
  }
  // grow by at least half of the current size in the direction needed, so growing is rare
  int x0 = patch_x0_, y0 = patch_y0_, x1 = patch_x0_ + patches_x_, y1 = patch_y0_ + patches_y_;
  if (px < x0) x0 = std::min(px, x0 - patches_x_ / 2 - 1);
  if (px >= x1) x1 = std::max(px + 1, x1 + patches_x_ / 2 + 1);
  if (py < y0) y0 = std::min(py, y0 - patches_y_ / 2 - 1);
  if (py >= y1) y1 = std::max(py + 1, y1 + patches_y_ / 2 + 1);
  std::vector<std::shared_ptr<Patch>> grown(size_t(x1 - x0) * (y1 - y0));
  for (int row = 0; row < patches_y_; ++row) {
    for (int col = 0; col < patches_x_; ++col) {
      grown[size_t(row + patch_y0_ - y0) * (x1 - x0) + (col + patch_x0_ - x0)] =
          std::move(patches_[size_t(row) * patches_x_ + col]);
    }
  }
  patches_ = std::move(grown);
  patch_x0_ = x0;
  patch_y0_ = y0;
  patches_x_ = x1 - x0;
  patches_y_ = y1 - y0;
}

OccupancyGrid::Patch& OccupancyGrid::WritablePatch(int ix, int iy) {
  const int px = ix >> kPatchBits, py = iy >> kPatchBits;
  if (px < patch_x0_ || px >= patch_x0_ + patches_x_ || py < patch_y0_ ||
      py >= patch_y0_ + patches_y_) {
    GrowToInclude(px, py);
  }
  std::shared_ptr<Patch>& slot = patches_[size_t(py - patch_y0_) * patches_x_ + (px - patch_x0_)];
  if (!slot) {
    slot = std::make_shared<Patch>();
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<Patch>(*slot);  // copy on write
  }
  return *slot;
}

namespace {

void Miss(GridCell& cell) {
  if (cell.visits == std::numeric_limits<uint16_t>::max()) {
    // keep the ratio when the counter saturates
    cell.visits /= 2;
    cell.hits /= 2;
  }
  ++cell.visits;
}

void Hit(GridCell& cell, float offset_x, float offset_y) {
  Miss(cell);
  ++cell.hits;
  // running mean of the endpoints, as an offset from the cell centre in 1/kMeanScale cells
  const float inv_n = 1.0f / float(cell.hits);
  const float mx = cell.mean_x + (offset_x * GridCell::kMeanScale - cell.mean_x) * inv_n;
  const float my = cell.mean_y + (offset_y * GridCell::kMeanScale - cell.mean_y) * inv_n;
  const float limit = 0.5f * GridCell::kMeanScale;
  cell.mean_x = int16_t(std::lround(std::clamp(mx, -limit, limit)));
  cell.mean_y = int16_t(std::lround(std::clamp(my, -limit, limit)));
}

}  // namespace

void OccupancyGrid::AddMiss(int ix, int iy) {
  Miss(WritablePatch(ix, iy).cells[((iy & kPatchMask) << kPatchBits) | (ix & kPatchMask)]);
}

void OccupancyGrid::AddHit(int ix, int iy, const Eigen::Vector2d& p) {
  const Eigen::Vector2d center = CellCenter(ix, iy);
  Hit(WritablePatch(ix, iy).cells[((iy & kPatchMask) << kPatchBits) | (ix & kPatchMask)],
      float((p.x() - center.x()) * inverse_resolution_),
      float((p.y() - center.y()) * inverse_resolution_));
}

void OccupancyGrid::IntegrateBeam(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                  bool hit) {
  const Eigen::Vector2i a = WorldToCell(from.x(), from.y());
  const Eigen::Vector2i b = WorldToCell(to.x(), to.y());
  // make sure both ends are inside the table once, so the walk below never regrows it
  WritablePatch(a.x(), a.y());
  WritablePatch(b.x(), b.y());

  // Bresenham from a to b; every cell but the last is passed through
  int x = a.x(), y = a.y();
  const int dx = std::abs(b.x() - x), dy = -std::abs(b.y() - y);
  const int sx = x < b.x() ? 1 : -1, sy = y < b.y() ? 1 : -1;
  int error = dx + dy;
  Patch* patch = nullptr;
  int patch_px = std::numeric_limits<int>::min(), patch_py = 0;
  while (x != b.x() || y != b.y()) {
    const int px = x >> kPatchBits, py = y >> kPatchBits;
    if (px != patch_px || py != patch_py) {
      patch = &WritablePatch(x, y);
      patch_px = px;
      patch_py = py;
    }
    Miss(patch->cells[((y & kPatchMask) << kPatchBits) | (x & kPatchMask)]);
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y += sy;
    }
  }
  if (hit) {
    AddHit(b.x(), b.y(), to);
  } else {
    AddMiss(b.x(), b.y());
  }
}

std::array<int, 4> OccupancyGrid::AllocatedCellBounds() const {
  int min_px = std::numeric_limits<int>::max(), min_py = min_px;
  int max_px = std::numeric_limits<int>::min(), max_py = max_px;
  for (int row = 0; row < patches_y_; ++row) {
    for (int col = 0; col < patches_x_; ++col) {
      if (!patches_[size_t(row) * patches_x_ + col]) continue;
      min_px = std::min(min_px, col + patch_x0_);
      max_px = std::max(max_px, col + patch_x0_);
      min_py = std::min(min_py, row + patch_y0_);
      max_py = std::max(max_py, row + patch_y0_);
    }
  }
  if (min_px > max_px) return {0, 0, -1, -1};
  return {min_px * kPatchSize, min_py * kPatchSize, (max_px + 1) * kPatchSize - 1,
          (max_py + 1) * kPatchSize - 1};
}

MapSnapshot OccupancyGrid::Snapshot() const {
  MapSnapshot snapshot;
  snapshot.resolution_m = resolution_m_;
  const std::array<int, 4> bounds = AllocatedCellBounds();
  if (bounds[0] > bounds[2]) return snapshot;
  // crop to the cells that were actually visited
  int min_x = bounds[2], min_y = bounds[3], max_x = bounds[0], max_y = bounds[1];
  for (int iy = bounds[1]; iy <= bounds[3]; ++iy) {
    for (int ix = bounds[0]; ix <= bounds[2]; ++ix) {
      if (Cell(ix, iy).visits == 0) continue;
      min_x = std::min(min_x, ix);
      max_x = std::max(max_x, ix);
      min_y = std::min(min_y, iy);
      max_y = std::max(max_y, iy);
    }
  }
  if (min_x > max_x) return snapshot;
  snapshot.width = max_x - min_x + 1;
  snapshot.height = max_y - min_y + 1;
  snapshot.origin_m = {min_x * resolution_m_, min_y * resolution_m_};
  snapshot.occupancy.resize(size_t(snapshot.width) * snapshot.height);
  for (int row = 0; row < snapshot.height; ++row) {
    for (int col = 0; col < snapshot.width; ++col) {
      snapshot.occupancy[size_t(row) * snapshot.width + col] =
          Cell(min_x + col, min_y + row).Occupancy();
    }
  }
  return snapshot;
}

int OccupancyGrid::PatchCount() const {
  int count = 0;
  for (const auto& patch : patches_) count += patch != nullptr;
  return count;
}

void OccupancyGrid::AppendPatchAddresses(std::vector<const void*>& addresses) const {
  for (const auto& patch : patches_) {
    if (patch) addresses.push_back(patch.get());
  }
}

int OccupancyGrid::SharedPatchCount() const {
  int count = 0;
  for (const auto& patch : patches_) count += patch != nullptr && patch.use_count() > 1;
  return count;
}

}  // namespace asl::mapping
