#include "app/gui/scene_items.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QPen>
#include <QStyleOptionGraphicsItem>
#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "app/gui/scene_geometry.h"
#include "common/assert.h"

namespace asl::app {
namespace {

constexpr double kRobotRadius_m = 0.177;  // Turtlebot2 base (Kobuki) radius
constexpr double kRegionPickWidth_m = 0.16;
const QColor kSelectionColor(42, 130, 218);

Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double theta_rad) {
  return Eigen::Rotation2Dd(theta_rad) * v;
}

Eigen::Vector2d CentreOf(const sim::Obstacle& obstacle) {
  const sim::Pose2 pose = sim::ObstaclePoseAt(obstacle, 0.0);
  return {pose.x, pose.y};
}

// The obstacle's size along its heading from the centre to its rim (m).
double ReachOf(const sim::Obstacle& obstacle) {
  switch (obstacle.shape.type) {
    case sim::ShapeType::kBox:
      return 0.5 * obstacle.shape.box_size_m.x();
    case sim::ShapeType::kCylinder:
      return obstacle.shape.radius_m;
    case sim::ShapeType::kMesh:
      break;
  }
  return 0.25;
}

QPolygonF RotatedRect(const Eigen::Vector2d& centre, double theta_rad, double size_x_m,
                      double size_y_m) {
  QPolygonF polygon;
  const double hx = 0.5 * size_x_m, hy = 0.5 * size_y_m;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                                        Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)}) {
    polygon << ToScene(centre + Rotate(corner, theta_rad));
  }
  polygon << polygon.front();
  return polygon;
}

QPainterPath Circle(const Eigen::Vector2d& centre, double radius_m) {
  QPainterPath path;
  path.addEllipse(ToScene(centre), radius_m, radius_m);
  return path;
}

}  // namespace

ElementItem::ElementItem(ItemRef ref, const ItemValue& value) : ref_(ref), value_(value) {
  setFlag(QGraphicsItem::ItemIsSelectable, ref.index >= 0);
  switch (ref.kind) {
    case ItemKind::kRobotStart:
      setZValue(4.0);
      break;
    case ItemKind::kWall:
      setZValue(2.0);
      break;
    case ItemKind::kObstacle:
      setZValue(3.0);
      break;
  }
  Rebuild();
}

void ElementItem::SetValue(const ItemValue& value) {
  ASL_ASSERT(value.index() == value_.index());
  prepareGeometryChange();
  value_ = value;
  Rebuild();
  update();
}

void ElementItem::Rebuild() {
  body_ = QPainterPath();
  detail_ = QPainterPath();
  if (const auto* wall = std::get_if<sim::Wall>(&value_)) {
    const Eigen::Vector2d d = wall->end_m - wall->start_m;
    body_.addPolygon(RotatedRect(0.5 * (wall->start_m + wall->end_m), std::atan2(d.y(), d.x()),
                                 d.norm(), wall->thickness_m));
  } else if (const auto* obstacle = std::get_if<sim::Obstacle>(&value_)) {
    const Eigen::Vector2d c = CentreOf(*obstacle);
    const double theta = obstacle->pose.theta;
    switch (obstacle->shape.type) {
      case sim::ShapeType::kBox:
        body_.addPolygon(
            RotatedRect(c, theta, obstacle->shape.box_size_m.x(), obstacle->shape.box_size_m.y()));
        break;
      case sim::ShapeType::kCylinder:
        body_ = Circle(c, obstacle->shape.radius_m);
        break;
      case sim::ShapeType::kMesh:
        body_.addPolygon(RotatedRect(c, theta, 0.5, 0.5));
        break;
    }
    // heading mark: centre to rim
    detail_.moveTo(ToScene(c));
    detail_.lineTo(ToScene(c + Rotate({ReachOf(*obstacle), 0.0}, theta)));
    if (obstacle->motion && !obstacle->motion->waypoints_m.empty()) {
      const auto& points = obstacle->motion->waypoints_m;
      detail_.moveTo(ToScene(points.front()));
      for (size_t i = 1; i < points.size(); ++i) detail_.lineTo(ToScene(points[i]));
      if (obstacle->motion->mode == sim::PathMode::kLoop) detail_.lineTo(ToScene(points.front()));
    }
  } else {
    const auto& start = std::get<sim::RobotStart>(value_);
    if (start.pose) {
      const Eigen::Vector2d p(start.pose->x, start.pose->y);
      body_ = Circle(p, kRobotRadius_m);
      detail_.moveTo(ToScene(p));
      detail_.lineTo(ToScene(p + Rotate({1.6 * kRobotRadius_m, 0.0}, start.pose->theta)));
    } else {
      QPainterPath outline;
      outline.addRect(
          QRectF(ToScene(start.region_min_m), ToScene(start.region_max_m)).normalized());
      detail_ = outline;
      QPainterPathStroker stroker;
      stroker.setWidth(kRegionPickWidth_m);
      body_ = stroker.createStroke(outline);
      // a robot glyph in the middle, which can also be picked
      body_.addPath(Circle(0.5 * (start.region_min_m + start.region_max_m), kRobotRadius_m));
      body_.setFillRule(Qt::WindingFill);
    }
  }
  pick_ = body_;
  if (const auto* obstacle = std::get_if<sim::Obstacle>(&value_); obstacle && obstacle->motion) {
    QPainterPathStroker stroker;
    stroker.setWidth(kRegionPickWidth_m);
    pick_.addPath(stroker.createStroke(detail_));
    pick_.setFillRule(Qt::WindingFill);
  }
  bounds_ = pick_.boundingRect().united(detail_.boundingRect()).adjusted(-0.1, -0.1, 0.1, 0.1);
}

QRectF ElementItem::boundingRect() const { return bounds_; }

QPainterPath ElementItem::shape() const { return pick_; }

void ElementItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/,
                        QWidget* /*widget*/) {
  painter->setRenderHint(QPainter::Antialiasing);
  const bool selected = isSelected();
  const bool preview = ref_.index < 0;
  QPen outline(selected ? kSelectionColor : QColor(40, 40, 40), selected ? 2.5 : 1.0);
  outline.setCosmetic(true);
  if (preview) outline.setStyle(Qt::DashLine);

  if (const auto* wall = std::get_if<sim::Wall>(&value_)) {
    painter->setPen(outline);
    painter->setBrush(ToQColor(wall->color));
    painter->drawPath(body_);
    return;
  }
  if (const auto* obstacle = std::get_if<sim::Obstacle>(&value_)) {
    // the path first, so the body covers its start
    if (obstacle->motion) {
      QPen path_pen(selected ? kSelectionColor : QColor(90, 90, 90), 1.5, Qt::DashLine);
      path_pen.setCosmetic(true);
      painter->setPen(path_pen);
      painter->setBrush(Qt::NoBrush);
      painter->drawPath(detail_);
      painter->setBrush(path_pen.color());
      for (const Eigen::Vector2d& p : obstacle->motion->waypoints_m) {
        painter->drawEllipse(ToScene(p), 0.04, 0.04);
      }
    }
    QColor fill = ToQColor(obstacle->color);
    if (preview) fill.setAlphaF(0.6);
    painter->setPen(outline);
    painter->setBrush(fill);
    if (obstacle->shape.type == sim::ShapeType::kMesh) painter->setBrush(Qt::DiagCrossPattern);
    painter->drawPath(body_);
    // heading mark in a colour that reads on dark and light fills
    QPen mark(fill.lightnessF() < 0.5 ? Qt::white : Qt::black, 1.0);
    mark.setCosmetic(true);
    painter->setPen(mark);
    const Eigen::Vector2d c = CentreOf(*obstacle);
    painter->drawLine(ToScene(c),
                      ToScene(c + Rotate({ReachOf(*obstacle), 0.0}, obstacle->pose.theta)));
    return;
  }
  const auto& start = std::get<sim::RobotStart>(value_);
  const QColor robot_color(46, 160, 67);
  if (start.pose) {
    painter->setPen(outline);
    QColor fill = robot_color;
    fill.setAlphaF(0.85);
    painter->setBrush(fill);
    painter->drawPath(body_);
    QPen arrow(Qt::white, 2.0);
    arrow.setCosmetic(true);
    painter->setPen(arrow);
    painter->drawPath(detail_);
    return;
  }
  QPen border(selected ? kSelectionColor : robot_color, selected ? 2.5 : 1.5, Qt::DashLine);
  border.setCosmetic(true);
  painter->setPen(border);
  QColor fill = robot_color;
  fill.setAlphaF(0.08);
  painter->setBrush(fill);
  painter->drawPath(detail_);
  painter->setPen(outline);
  fill.setAlphaF(0.5);
  painter->setBrush(fill);
  painter->drawEllipse(ToScene(0.5 * (start.region_min_m + start.region_max_m)), kRobotRadius_m,
                       kRobotRadius_m);
}

HandleItem::HandleItem(HandleRole role, int index, const QPointF& position_scene)
    : QGraphicsRectItem(-4.5, -4.5, 9.0, 9.0), role_(role), index_(index) {
  setFlag(QGraphicsItem::ItemIgnoresTransformations);
  setPos(position_scene);
  setZValue(10.0);
  const bool round = role == HandleRole::kRotate || role == HandleRole::kWaypoint;
  setBrush(round ? QColor(255, 200, 60) : QColor(255, 255, 255));
  QPen pen(kSelectionColor, 1.5);
  pen.setCosmetic(true);
  setPen(pen);
  setCursor(role == HandleRole::kRotate ? Qt::CrossCursor : Qt::SizeAllCursor);
}

std::vector<HandleSpec> HandlesOf(const ItemValue& value) {
  std::vector<HandleSpec> handles;
  if (const auto* wall = std::get_if<sim::Wall>(&value)) {
    handles.push_back({HandleRole::kWallStart, 0, wall->start_m});
    handles.push_back({HandleRole::kWallEnd, 0, wall->end_m});
  } else if (const auto* obstacle = std::get_if<sim::Obstacle>(&value)) {
    const Eigen::Vector2d c = CentreOf(*obstacle);
    const double theta = obstacle->pose.theta;
    if (obstacle->shape.type == sim::ShapeType::kBox) {
      handles.push_back({HandleRole::kBoxCorner, 0,
                         c + Rotate(0.5 * obstacle->shape.box_size_m.head<2>(), theta)});
    } else if (obstacle->shape.type == sim::ShapeType::kCylinder) {
      handles.push_back(
          {HandleRole::kRadius, 0, c + Rotate({0.0, obstacle->shape.radius_m}, theta)});
    }
    handles.push_back({HandleRole::kRotate, 0, c + Rotate({ReachOf(*obstacle) + 0.3, 0.0}, theta)});
    if (obstacle->motion) {
      for (size_t i = 0; i < obstacle->motion->waypoints_m.size(); ++i) {
        handles.push_back(
            {HandleRole::kWaypoint, static_cast<int>(i), obstacle->motion->waypoints_m[i]});
      }
    }
  } else {
    const auto& start = std::get<sim::RobotStart>(value);
    if (start.pose) {
      handles.push_back({HandleRole::kRotate, 0,
                         Eigen::Vector2d(start.pose->x, start.pose->y) +
                             Rotate({kRobotRadius_m + 0.3, 0.0}, start.pose->theta)});
    } else {
      handles.push_back({HandleRole::kRegionMin, 0, start.region_min_m});
      handles.push_back({HandleRole::kRegionMax, 0, start.region_max_m});
    }
  }
  return handles;
}

ItemValue DragHandle(const ItemValue& value, HandleRole role, int index, const Eigen::Vector2d& p_W,
                     const HandleDragOptions& options) {
  const double grid = options.grid_step_m;
  const Eigen::Vector2d snapped = SnapPoint(p_W, grid);
  const auto snap_size = [&](double size_m) {
    const double s = grid > 0.0 ? SnapTo(size_m, grid) : size_m;
    return std::max(options.min_size_m, s);
  };
  const auto yaw_towards = [&](const Eigen::Vector2d& from) {
    const Eigen::Vector2d d = p_W - from;
    if (d.norm() < 1e-9) return std::optional<double>();
    double theta = std::atan2(d.y(), d.x());
    if (options.rotation_step_rad > 0.0) theta = SnapTo(theta, options.rotation_step_rad);
    return std::optional<double>(sim::WrapAngle(theta));
  };

  if (auto wall = std::get_if<sim::Wall>(&value)) {
    sim::Wall result = *wall;
    Eigen::Vector2d& moved = role == HandleRole::kWallStart ? result.start_m : result.end_m;
    const Eigen::Vector2d& fixed = role == HandleRole::kWallStart ? result.end_m : result.start_m;
    if ((snapped - fixed).norm() >= options.min_size_m) moved = snapped;
    return result;
  }
  if (auto obstacle = std::get_if<sim::Obstacle>(&value)) {
    sim::Obstacle result = *obstacle;
    const Eigen::Vector2d c = CentreOf(*obstacle);
    const Eigen::Vector2d local = Rotate(p_W - c, -obstacle->pose.theta);
    switch (role) {
      case HandleRole::kBoxCorner:
        result.shape.box_size_m.x() = snap_size(2.0 * std::abs(local.x()));
        result.shape.box_size_m.y() = snap_size(2.0 * std::abs(local.y()));
        break;
      case HandleRole::kRadius:
        result.shape.radius_m =
            grid > 0.0 ? std::max(options.min_size_m, SnapTo((p_W - c).norm(), 0.5 * grid))
                       : std::max(options.min_size_m, (p_W - c).norm());
        break;
      case HandleRole::kRotate:
        if (const auto theta = yaw_towards(c)) result.pose.theta = *theta;
        break;
      case HandleRole::kWaypoint:
        if (result.motion && index >= 0 &&
            index < static_cast<int>(result.motion->waypoints_m.size())) {
          result.motion->waypoints_m[index] = snapped;
        }
        break;
      default:
        break;
    }
    return result;
  }
  sim::RobotStart result = std::get<sim::RobotStart>(value);
  switch (role) {
    case HandleRole::kRotate:
      if (result.pose) {
        if (const auto theta = yaw_towards({result.pose->x, result.pose->y})) {
          result.pose->theta = *theta;
        }
      }
      break;
    case HandleRole::kRegionMin:
      result.region_min_m.x() = std::min(snapped.x(), result.region_max_m.x() - options.min_size_m);
      result.region_min_m.y() = std::min(snapped.y(), result.region_max_m.y() - options.min_size_m);
      break;
    case HandleRole::kRegionMax:
      result.region_max_m.x() = std::max(snapped.x(), result.region_min_m.x() + options.min_size_m);
      result.region_max_m.y() = std::max(snapped.y(), result.region_min_m.y() + options.min_size_m);
      break;
    default:
      break;
  }
  return result;
}

std::optional<std::pair<int, Eigen::Vector2d>> WaypointInsertion(const sim::Obstacle& obstacle,
                                                                 const Eigen::Vector2d& p_W,
                                                                 double tolerance_m) {
  if (!obstacle.motion) return std::nullopt;
  const auto& points = obstacle.motion->waypoints_m;
  const size_t segments =
      obstacle.motion->mode == sim::PathMode::kLoop ? points.size() : points.size() - 1;
  std::optional<std::pair<int, Eigen::Vector2d>> best;
  double best_distance = tolerance_m;
  for (size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    const double length2 = (b - a).squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p_W - a).dot(b - a) / length2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * (b - a);
    const double distance = (p_W - q).norm();
    if (distance <= best_distance) {
      best_distance = distance;
      best = std::make_pair(static_cast<int>(i + 1), q);
    }
  }
  return best;
}

ItemValue Translated(const ItemValue& value, const Eigen::Vector2d& delta_W) {
  if (auto wall = std::get_if<sim::Wall>(&value)) {
    sim::Wall result = *wall;
    result.start_m += delta_W;
    result.end_m += delta_W;
    return result;
  }
  if (auto obstacle = std::get_if<sim::Obstacle>(&value)) {
    sim::Obstacle result = *obstacle;
    if (result.motion) {
      // a moving obstacle's x, y are not its own: its path decides
      for (Eigen::Vector2d& p : result.motion->waypoints_m) p += delta_W;
    } else {
      result.pose.x += delta_W.x();
      result.pose.y += delta_W.y();
    }
    return result;
  }
  sim::RobotStart result = std::get<sim::RobotStart>(value);
  if (result.pose) {
    result.pose->x += delta_W.x();
    result.pose->y += delta_W.y();
  } else {
    result.region_min_m += delta_W;
    result.region_max_m += delta_W;
  }
  return result;
}

Eigen::Vector2d AnchorOf(const ItemValue& value) {
  if (auto wall = std::get_if<sim::Wall>(&value)) return wall->start_m;
  if (auto obstacle = std::get_if<sim::Obstacle>(&value)) {
    if (obstacle->motion && !obstacle->motion->waypoints_m.empty()) {
      return obstacle->motion->waypoints_m.front();
    }
    return {obstacle->pose.x, obstacle->pose.y};
  }
  const auto& start = std::get<sim::RobotStart>(value);
  if (start.pose) return {start.pose->x, start.pose->y};
  return start.region_min_m;
}

}  // namespace asl::app
