#pragma once

#include <QColor>
#include <QPointF>
#include <cmath>

#include <Eigen/Core>

#include "sim/types.h"

/// @file
/// The editor's one coordinate convention. Scene units are metres; the scene's y axis points
/// down (Qt), the world's points up (REP-103), so a world point (x, y) is the scene point
/// (x, -y) and a world yaw theta (counter-clockwise) is a scene rotation of -theta in degrees
/// (Qt rotates clockwise on screen).

namespace asl::app {

/// The scene point of a world point (m).
inline QPointF ToScene(const Eigen::Vector2d& p_W) { return {p_W.x(), -p_W.y()}; }
/// The scene point of a world point given as x, y (m).
inline QPointF ToScene(double x_m, double y_m) { return {x_m, -y_m}; }
/// The world point of a scene point (m).
inline Eigen::Vector2d ToWorld(const QPointF& p_scene) { return {p_scene.x(), -p_scene.y()}; }
/// The scene rotation (degrees, clockwise on screen) of a world yaw (rad, counter-clockwise).
inline double ToSceneRotationDeg(double theta_rad) { return -theta_rad * 180.0 / M_PI; }

/// `value` rounded to the nearest multiple of `step` (> 0).
inline double SnapTo(double value, double step) { return std::round(value / step) * step; }

/// A world point rounded to the grid when `step_m` > 0, unchanged otherwise.
inline Eigen::Vector2d SnapPoint(const Eigen::Vector2d& p_W, double step_m) {
  if (step_m <= 0.0) return p_W;
  return {SnapTo(p_W.x(), step_m), SnapTo(p_W.y(), step_m)};
}

/// The Qt colour of a linear RGB colour (channels in [0, 1]).
inline QColor ToQColor(const sim::Color& color) {
  return QColor::fromRgbF(color.r, color.g, color.b);
}

/// Our colour of a Qt colour.
inline sim::Color FromQColor(const QColor& color) {
  return {static_cast<float>(color.redF()), static_cast<float>(color.greenF()),
          static_cast<float>(color.blueF())};
}

}  // namespace asl::app
