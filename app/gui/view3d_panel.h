#pragma once

#include <QImage>
#include <QPoint>
#include <QWidget>
#include <functional>

#include "app/core/active_slam_worker.h"

class QCheckBox;

/// @file
/// The 3D view: the world and the Turtlebot2 (from its URDF) drawn by the simulator's
/// rasterizer on the session's worker thread (no OpenGL, works offscreen). Left drag orbits,
/// right or middle drag pans, the wheel zooms; "Follow robot" switches to a chase view.

namespace asl::app {

/// Shows the 3D view's images and turns mouse input into a ViewerView. GUI thread only.
class View3dPanel : public QWidget {
  Q_OBJECT

 public:
  explicit View3dPanel(QWidget* parent = nullptr);

  /// Shows a new rendered image and repaints.
  void SetImage(const sim::RgbdImage& image);
  void Clear();
  const QImage& image() const { return image_; }
  const ViewerView& view() const { return view_; }
  /// Replaces the view (e.g. the world's overview when a session starts) without emitting.
  void ResetView(const ViewerView& view);

  QSize sizeHint() const override { return {480, 360}; }

 signals:
  /// The user moved the view.
  void ViewChanged(const asl::app::ViewerView& view);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  QImage image_;
  ViewerView view_;
  QPoint last_mouse_;
  QCheckBox* follow_ = nullptr;
};

}  // namespace asl::app
