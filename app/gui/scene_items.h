#pragma once

#include <QGraphicsItem>
#include <QGraphicsRectItem>
#include <QPainterPath>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "app/gui/world_document.h"

/// @file
/// Graphics items of the world editor. Each element item draws one element of the world from
/// a value (`SetValue`), in scene coordinates (metres, y down: app/gui/scene_geometry.h), and
/// sits at the scene origin untransformed; edits preview by setting a new value and commit by
/// pushing a command, after which the document's value is set back. Handles are small
/// fixed-size squares the scene drags to resize, rotate, move ends and waypoints.

namespace asl::app {

/// Base of the items that mirror one element of the world.
class ElementItem : public QGraphicsItem {
 public:
  /// Item type ids for qgraphicsitem_cast-style checks.
  enum { kElementType = QGraphicsItem::UserType + 1, kHandleType = QGraphicsItem::UserType + 2 };

  ElementItem(ItemRef ref, const ItemValue& value);
  int type() const override { return kElementType; }

  /// The element this item shows; index -1 for a placement preview.
  const ItemRef& ref() const { return ref_; }
  /// The value shown (the document's, or a preview during a drag).
  const ItemValue& value() const { return value_; }
  /// Shows `value` (same kind as `ref`).
  void SetValue(const ItemValue& value);

  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  void Rebuild();

  ItemRef ref_;
  ItemValue value_;
  QPainterPath body_;    // the footprint (scene coordinates)
  QPainterPath pick_;    // what a click hits: the footprint and a band along a motion path
  QPainterPath detail_;  // heading marks, motion path, spawn region outline
  QRectF bounds_;
};

/// What dragging a handle changes.
enum class HandleRole {
  kWallStart,  ///< a wall's start point
  kWallEnd,    ///< a wall's end point
  kBoxCorner,  ///< a box's half-extents (symmetric about its centre)
  kRadius,     ///< a cylinder's radius
  kRotate,     ///< an obstacle's or the robot's yaw
  kWaypoint,   ///< one waypoint of a motion path (`index`)
  kRegionMin,  ///< the spawn region's lower corner
  kRegionMax,  ///< the spawn region's upper corner
};

/// A small square that stays 9 px on screen whatever the zoom.
class HandleItem : public QGraphicsRectItem {
 public:
  HandleItem(HandleRole role, int index, const QPointF& position_scene);
  int type() const override { return ElementItem::kHandleType; }
  HandleRole role() const { return role_; }
  /// The waypoint index for kWaypoint, 0 otherwise.
  int index() const { return index_; }

 private:
  HandleRole role_;
  int index_ = 0;
};

/// A handle of an element: where it is (world frame, m) and what it does.
struct HandleSpec {
  HandleRole role = HandleRole::kRotate;
  int index = 0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
};

/// The handles of an element, for its current value.
std::vector<HandleSpec> HandlesOf(const ItemValue& value);

/// Options for turning a handle drag into a new value.
struct HandleDragOptions {
  double grid_step_m = 0.0;        ///< snap points and sizes to this grid (m); 0: no snapping
  double rotation_step_rad = 0.0;  ///< snap yaw to multiples of this (rad); 0: no snapping
  double min_size_m = 0.05;        ///< smallest box extent, radius or wall length (m)
};

/// The value after dragging handle (`role`, `index`) of `value` to `p_W` (world frame, m).
ItemValue DragHandle(const ItemValue& value, HandleRole role, int index, const Eigen::Vector2d& p_W,
                     const HandleDragOptions& options);

/// Where to insert a waypoint on a moving obstacle's path for a double-click at `p_W`: the
/// index it gets and the point on the path nearest `p_W`; nullopt when no segment lies within
/// `tolerance_m`.
std::optional<std::pair<int, Eigen::Vector2d>> WaypointInsertion(const sim::Obstacle& obstacle,
                                                                 const Eigen::Vector2d& p_W,
                                                                 double tolerance_m);

/// The value moved by `delta_W` (m): walls' ends, an obstacle's pose or waypoints, the robot's
/// pose or spawn region.
ItemValue Translated(const ItemValue& value, const Eigen::Vector2d& delta_W);

/// The point that snaps to the grid when the element is moved: a wall's start, an obstacle's
/// centre (the first waypoint if it moves), the robot's pose or the region's lower corner.
Eigen::Vector2d AnchorOf(const ItemValue& value);

}  // namespace asl::app
