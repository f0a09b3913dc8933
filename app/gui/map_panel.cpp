#include "app/gui/map_panel.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace asl::app {

MapPanel::MapPanel(QWidget* parent) : QWidget(parent) { setAttribute(Qt::WA_OpaquePaintEvent); }

void MapPanel::SetMap(const mapping::MapSnapshot& map,
                      const std::vector<sim::Pose2>& true_trajectory,
                      const std::optional<Eigen::Vector2d>& waypoint_m) {
  map_ = map;
  true_trajectory_ = true_trajectory;
  waypoint_m_ = waypoint_m;
  image_ = QImage(std::max(map_.width, 1), std::max(map_.height, 1), QImage::Format_Grayscale8);
  image_.fill(128);
  for (int row = 0; row < map_.height; ++row) {
    // image row 0 is the top: the highest y
    uchar* line = image_.scanLine(map_.height - 1 - row);
    const float* cells = map_.occupancy.data() + static_cast<size_t>(row) * map_.width;
    for (int col = 0; col < map_.width; ++col) {
      const float p = cells[col];
      line[col] = p < 0.0f ? 128 : static_cast<uchar>(std::lround(255.0f * (1.0f - p)));
    }
  }
  update();
}

void MapPanel::Clear() {
  map_ = {};
  true_trajectory_.clear();
  waypoint_m_.reset();
  image_ = QImage();
  update();
}

void MapPanel::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(128, 128, 128));
  if (map_.width <= 0 || map_.height <= 0) {
    painter.setPen(Qt::white);
    painter.drawText(rect(), Qt::AlignCenter, tr("No map yet: Run ▸ Run Active SLAM or Teleop"));
    return;
  }
  const double scale = std::min(width() / double(map_.width), height() / double(map_.height));
  const QRectF target((width() - scale * map_.width) / 2.0, (height() - scale * map_.height) / 2.0,
                      scale * map_.width, scale * map_.height);
  painter.drawImage(target, image_);
  painter.setRenderHint(QPainter::Antialiasing);
  // world (m) to widget pixels
  const auto to_screen = [&](double x_m, double y_m) {
    return QPointF(target.left() + (x_m - map_.origin_m.x()) / map_.resolution_m * scale,
                   target.bottom() - (y_m - map_.origin_m.y()) / map_.resolution_m * scale);
  };
  const auto draw_path = [&](const auto& poses, const QColor& color) {
    if (poses.size() < 2) return;
    QPainterPath path(to_screen(poses.front().x, poses.front().y));
    for (const auto& pose : poses) path.lineTo(to_screen(pose.x, pose.y));
    painter.setPen(QPen(color, 1.5));
    painter.drawPath(path);
  };
  draw_path(true_trajectory_, QColor(40, 90, 230));
  draw_path(map_.trajectory, QColor(220, 30, 30));
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(20, 170, 60));
  for (const mapping::Pose2& particle : map_.particle_poses) {
    painter.drawEllipse(to_screen(particle.x, particle.y), 1.5, 1.5);
  }
  if (!map_.trajectory.empty()) {
    const mapping::Pose2& robot = map_.trajectory.back();
    const QPointF centre = to_screen(robot.x, robot.y);
    const double radius_px = std::max(4.0, 0.18 / map_.resolution_m * scale);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(220, 30, 30), 2));
    painter.drawEllipse(centre, radius_px, radius_px);
    painter.drawLine(centre, centre + QPointF(radius_px * std::cos(robot.theta),
                                              -radius_px * std::sin(robot.theta)));
    if (waypoint_m_) {
      const QPointF goal = to_screen(waypoint_m_->x(), waypoint_m_->y());
      painter.setPen(QPen(QColor(245, 140, 20), 1.5, Qt::DashLine));
      painter.drawLine(centre, goal);
      painter.setPen(QPen(QColor(245, 140, 20), 2));
      painter.drawEllipse(goal, 3.0, 3.0);
    }
  }
}

}  // namespace asl::app
