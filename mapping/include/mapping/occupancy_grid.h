#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mapping/pose2.h"

/// @file
/// The per-particle occupancy grid of the SLAM: GMapping's counting cells (hits, visits and the
/// mean of the beam endpoints that fell in the cell), stored in square patches that copies of
/// the grid share until one of them writes (copy-on-write). Copying a grid copies only the
/// patch table, so 30–100 particles cost one map plus what each changed since they diverged.

namespace asl::mapping {

/// One cell: GMapping's PointAccumulator, packed into 8 bytes.
struct GridCell {
  uint16_t hits = 0;    ///< beams that ended in this cell
  uint16_t visits = 0;  ///< beams that ended in or passed through this cell
  int16_t mean_x = 0;   ///< mean endpoint offset from the cell centre, in 1/kMeanScale cells
  int16_t mean_y = 0;   ///< same, y

  static constexpr float kMeanScale = 60000.0f;

  /// hits / visits in [0, 1], or -1 for a cell no beam has reached.
  float Occupancy() const { return visits == 0 ? -1.0f : float(hits) / float(visits); }
};

/// A value snapshot of a map for display or export, safe to hand to another thread.
struct MapSnapshot {
  int width = 0;                       ///< cells along x
  int height = 0;                      ///< cells along y
  double resolution_m = 0.05;          ///< cell side (m)
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< world position of the lower-left corner of cell (0,0)
  /// (width·height), row-major, row 0 at the lowest y: hits/visits in [0,1], -1 unknown
  std::vector<float> occupancy;
  std::vector<Pose2> trajectory;      ///< best particle's X_WR, one per scan given to the filter
  std::vector<Pose2> particle_poses;  ///< current X_WR of every particle
  int scans = 0;                      ///< scans given to the filter so far
  int processed_scans = 0;            ///< scans that updated the filter so far
};

/// An unbounded occupancy grid with copy-on-write patches. Not thread-safe; copies share
/// patches and must stay on one thread (the filter's), which is why the GUI gets MapSnapshot.
class OccupancyGrid {
 public:
  static constexpr int kPatchBits = 4;
  static constexpr int kPatchSize = 1 << kPatchBits;  ///< cells per patch side
  static constexpr int kPatchMask = kPatchSize - 1;

  /// @param resolution_m cell side (m), > 0, usually 0.05.
  explicit OccupancyGrid(double resolution_m = 0.05);

  double resolution_m() const { return resolution_m_; }

  /// The integer cell containing the world point (m).
  Eigen::Vector2i WorldToCell(double x_m, double y_m) const {
    return {int(std::floor(x_m * inverse_resolution_)), int(std::floor(y_m * inverse_resolution_))};
  }
  /// The world position of the centre of a cell (m).
  Eigen::Vector2d CellCenter(int ix, int iy) const {
    return {(ix + 0.5) * resolution_m_, (iy + 0.5) * resolution_m_};
  }

  /// The cell at (ix, iy); an empty (unknown) cell anywhere nothing was written.
  const GridCell& Cell(int ix, int iy) const {
    const unsigned px = unsigned((ix >> kPatchBits) - patch_x0_);
    const unsigned py = unsigned((iy >> kPatchBits) - patch_y0_);
    if (px >= unsigned(patches_x_) || py >= unsigned(patches_y_)) return kUnknownCell;
    const Patch* patch = patches_[size_t(py) * patches_x_ + px].get();
    if (patch == nullptr) return kUnknownCell;
    return patch->cells[((iy & kPatchMask) << kPatchBits) | (ix & kPatchMask)];
  }

  /// The kPatchSize² cells (row-major) of the patch at absolute patch coordinates (px, py),
  /// i.e. cells [px·kPatchSize, (px+1)·kPatchSize) along x; null when nothing was written there.
  const GridCell* PatchCells(int px, int py) const {
    const unsigned ux = unsigned(px - patch_x0_), uy = unsigned(py - patch_y0_);
    if (ux >= unsigned(patches_x_) || uy >= unsigned(patches_y_)) return nullptr;
    const Patch* patch = patches_[size_t(uy) * patches_x_ + ux].get();
    return patch == nullptr ? nullptr : patch->cells.data();
  }

  /// World position of the mean endpoint of a cell (its centre if it has no hits) (m).
  Eigen::Vector2d CellMean(int ix, int iy) const;

  /// One beam from the world point `from` to `to` (m): every cell on the way gets a visit;
  /// when `hit`, the last cell also gets a hit at `to`. Grows the grid as needed.
  void IntegrateBeam(const Eigen::Vector2d& from, const Eigen::Vector2d& to, bool hit);

  /// Marks one cell as passed through (a visit without a hit).
  void AddMiss(int ix, int iy);
  /// Marks one cell as hit at world point p (m).
  void AddHit(int ix, int iy, const Eigen::Vector2d& p);

  /// Smallest cell rectangle holding every allocated patch: {min_x, min_y, max_x, max_y}
  /// (inclusive); empty (min > max) when nothing was written.
  std::array<int, 4> AllocatedCellBounds() const;

  /// The grid part of a snapshot (occupancy, size, origin), cropped to the written cells.
  MapSnapshot Snapshot() const;

  /// Patches this grid holds, and how many of them it shares with another copy.
  int PatchCount() const;
  int SharedPatchCount() const;
  /// Bytes of patch memory referenced by this grid (shared patches counted in full).
  size_t PatchBytes() const { return size_t(PatchCount()) * sizeof(Patch); }
  /// Bytes of one patch.
  static constexpr size_t kPatchBytes = sizeof(GridCell) * kPatchSize * kPatchSize;
  /// Appends the address of every patch this grid holds (to count distinct shared patches).
  void AppendPatchAddresses(std::vector<const void*>& addresses) const;

 private:
  struct Patch {
    std::array<GridCell, kPatchSize * kPatchSize> cells{};
  };

  /// The writable patch holding the cell, allocated or un-shared (copied) if needed.
  Patch& WritablePatch(int ix, int iy);
  /// Grows the patch table so that patch (px, py) (absolute patch coordinates) is inside.
  void GrowToInclude(int px, int py);

  static const GridCell kUnknownCell;

  double resolution_m_ = 0.05;
  double inverse_resolution_ = 20.0;
  int patch_x0_ = 0;   ///< absolute patch coordinate of table column 0
  int patch_y0_ = 0;   ///< absolute patch coordinate of table row 0
  int patches_x_ = 0;  ///< table columns
  int patches_y_ = 0;  ///< table rows
  /// Shared on purpose: copies of the grid (particles) share unchanged patches; a patch is
  /// copied by the first copy that writes to it while another still holds it.
  std::vector<std::shared_ptr<Patch>> patches_;
};

}  // namespace asl::mapping
