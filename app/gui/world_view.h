#pragma once

#include <QGraphicsView>

#include <Eigen/Core>

/// @file
/// The editor's view: zoom with the wheel (about the cursor), pan with the middle button,
/// rubber-band selection with the select tool, and the cursor's world position for the
/// status bar.

namespace asl::app {

class WorldScene;

/// A QGraphicsView on a WorldScene. Software-rendered (no OpenGL), so it works offscreen.
class WorldView : public QGraphicsView {
  Q_OBJECT

 public:
  /// `scene` must outlive the view.
  explicit WorldView(WorldScene* scene, QWidget* parent = nullptr);

  /// The current zoom (screen pixels per metre).
  double pixels_per_m() const { return transform().m11(); }

 public slots:
  void ZoomIn();
  void ZoomOut();
  /// Shows the whole world.
  void FitWorld();

 signals:
  /// The cursor moved to `p_W` (world frame, m).
  void cursorMoved(double x_m, double y_m);
  void zoomChanged(double pixels_per_m);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void ZoomBy(double factor);
  void UpdateDragMode();

  WorldScene* world_scene_;
  bool panning_ = false;
  QPoint pan_last_;
};

}  // namespace asl::app
