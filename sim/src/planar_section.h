#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sim/types.h"
#include "sim/world_spec.h"

/// @file
/// The world cut by a horizontal plane: walls and boxes become rectangles, cylinders circles,
/// meshes the segments where their triangles cross the plane. Shared by the lidar (exact ray
/// casting) and the ground truth (occupancy and clearance). Private to sim/.

namespace asl::sim::internal {

/// One element of a cross-section, in its own frame, placed by a planar pose.
struct SectionElement {
  enum class Type { kRect, kCircle, kSegments };
  Type type = Type::kRect;
  int obstacle_index = -1;                               ///< spec obstacle, or -1 for a wall
  Eigen::Vector2d half_extent_m{0.0, 0.0};               ///< rect: half sizes along local x, y
  double radius_m = 0.0;                                 ///< circle
  std::vector<std::array<Eigen::Vector2d, 2>> segments;  ///< mesh slice, local frame
  Eigen::Vector2d bound_center_local{0.0, 0.0};          ///< bounding circle, local frame
  double bound_radius_m = 0.0;
  // placement
  Eigen::Vector2d position_m{0.0, 0.0};
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;

  void SetPose(const Pose2& pose);
  Eigen::Vector2d ToLocal(const Eigen::Vector2d& p_W) const;
  Eigen::Vector2d DirectionToLocal(const Eigen::Vector2d& d_W) const;
  Eigen::Vector2d BoundCenterWorld() const;
  /// Distance along the unit ray (local origin, direction) to the element, or +inf; 0 when the
  /// origin is inside a rect or circle.
  double Intersect(const Eigen::Vector2d& origin_W, const Eigen::Vector2d& direction_W) const;
  /// Distance from a world point to the element (0 inside).
  double Distance(const Eigen::Vector2d& p_W) const;
  /// Whether the element overlaps the axis-aligned square centred at `center_W`.
  bool OverlapsSquare(const Eigen::Vector2d& center_W, double half_m) const;
};

/// Which parts of the world a section holds.
struct SectionOptions {
  /// Heights of the cutting planes above the floor (m). An element is the union of its cuts:
  /// a primitive is present when any height is within its vertical extent, a mesh contributes
  /// the segments of every cut.
  std::vector<double> heights_m{0.3};
  bool include_moving_obstacles = true;
};

/// A world's cross-section.
struct PlanarSection {
  std::vector<SectionElement> elements;
  std::vector<int> obstacle_element;  ///< element of each spec obstacle, -1 when absent

  /// Places obstacle elements at their poses (one per spec obstacle).
  void SetObstaclePoses(std::span<const Pose2> poses);
  /// The nearest hit along a unit direction within max_range_m, or +inf.
  double CastRay(const Eigen::Vector2d& origin_W, const Eigen::Vector2d& direction_W,
                 double max_range_m) const;
  /// Distance from a point to the nearest element (0 inside one); +inf with no elements.
  double Distance(const Eigen::Vector2d& p_W) const;
};

/// Cuts the world; obstacles are placed at their poses at time 0.
/// @throws InputError when a mesh file cannot be read.
PlanarSection BuildSection(const WorldSpec& world, const SectionOptions& options);

}  // namespace asl::sim::internal
