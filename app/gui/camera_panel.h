#pragma once

#include <QImage>
#include <QWidget>

#include "sim/lidar.h"
#include "sim/rasterizer.h"

/// @file
/// The live sensor panel: the robot camera's RGB and depth images (at the policy's
/// resolution, scaled up with square pixels kept visible) and the lidar scan as a top view
/// around the robot.

namespace asl::app {

/// The camera image (RGB, depth) and the lidar scan. GUI thread only.
class CameraPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CameraPanel(QWidget* parent = nullptr);

  /// Shows a new camera image and scan, and repaints.
  void SetSensors(const sim::RgbdImage& image, const sim::LaserScan& scan);
  void Clear();
  /// The last image as drawn, at the camera's resolution.
  const QImage& rgb_image() const { return rgb_; }
  /// The last depth image as drawn (near bright, far dark; invalid black).
  const QImage& depth_image() const { return depth_; }
  const sim::LaserScan& scan() const { return scan_; }

  QSize sizeHint() const override { return {480, 200}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage rgb_;
  QImage depth_;
  sim::LaserScan scan_;
};

}  // namespace asl::app
