#pragma once

#include <QImage>
#include <QWidget>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "mapping/occupancy_grid.h"
#include "sim/types.h"

/// @file
/// The occupancy map panel: the SLAM's map as it grows (free white, occupied black, unknown
/// grey), the estimated trajectory (red), the true trajectory (blue), the particles (green),
/// the robot, and the waypoint the frontier guidance steers to (orange), fitted into the panel
/// with north up.

namespace asl::app {

/// Draws the latest map snapshot. GUI thread only.
class MapPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MapPanel(QWidget* parent = nullptr);

  /// Shows a new map with the true trajectory (world frame, m) and, when there is one, the
  /// frontier guidance's waypoint (map frame, m), and repaints.
  void SetMap(const mapping::MapSnapshot& map, const std::vector<sim::Pose2>& true_trajectory,
              const std::optional<Eigen::Vector2d>& waypoint_m = std::nullopt);
  /// Forgets the map (a new run starts).
  void Clear();
  const mapping::MapSnapshot& map() const { return map_; }
  /// The map as drawn (one pixel per cell, y up), without trajectories.
  const QImage& map_image() const { return image_; }

  QSize sizeHint() const override { return {360, 360}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  mapping::MapSnapshot map_;
  std::vector<sim::Pose2> true_trajectory_;
  std::optional<Eigen::Vector2d> waypoint_m_;
  QImage image_;
};

}  // namespace asl::app
