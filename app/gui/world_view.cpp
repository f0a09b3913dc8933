#include "app/gui/world_view.h"

#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "app/gui/scene_geometry.h"
#include "app/gui/world_scene.h"

namespace asl::app {
namespace {
constexpr double kMinPixelsPerM = 8.0;
constexpr double kMaxPixelsPerM = 800.0;
}  // namespace

WorldView::WorldView(WorldScene* scene, QWidget* parent)
    : QGraphicsView(scene, parent), world_scene_(scene) {
  setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setMouseTracking(true);
  setRubberBandSelectionMode(Qt::ContainsItemShape);  // a band selects what it encloses
  setFocusPolicy(Qt::StrongFocus);
  scale(60.0, 60.0);
  connect(scene, &WorldScene::toolChanged, this, &WorldView::UpdateDragMode);
  UpdateDragMode();
}

void WorldView::UpdateDragMode() {
  const bool selecting = world_scene_->tool() == EditorTool::kSelect;
  setDragMode(selecting ? QGraphicsView::RubberBandDrag : QGraphicsView::NoDrag);
  viewport()->setCursor(selecting ? Qt::ArrowCursor : Qt::CrossCursor);
}

void WorldView::ZoomBy(double factor) {
  const double current = pixels_per_m();
  const double target = std::clamp(current * factor, kMinPixelsPerM, kMaxPixelsPerM);
  scale(target / current, target / current);
  emit zoomChanged(pixels_per_m());
}

void WorldView::ZoomIn() { ZoomBy(1.25); }

void WorldView::ZoomOut() { ZoomBy(1.0 / 1.25); }

void WorldView::FitWorld() {
  fitInView(world_scene_->WorldRect().adjusted(-0.3, -0.3, 0.3, 0.3), Qt::KeepAspectRatio);
  // fitInView may scale x and y slightly differently; keep metres square
  const double s =
      std::clamp(std::min(transform().m11(), transform().m22()), kMinPixelsPerM, kMaxPixelsPerM);
  setTransform(QTransform::fromScale(s, s));
  centerOn(world_scene_->WorldRect().center());
  emit zoomChanged(pixels_per_m());
}

void WorldView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps != 0.0) ZoomBy(std::pow(1.15, steps));
  event->accept();
}

void WorldView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    pan_last_ = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  QGraphicsView::mousePressEvent(event);
}

void WorldView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p_scene = mapToScene(event->position().toPoint());
  const Eigen::Vector2d p_W = ToWorld(p_scene);
  emit cursorMoved(p_W.x(), p_W.y());
  if (panning_) {
    const QPoint delta = event->position().toPoint() - pan_last_;
    pan_last_ = event->position().toPoint();
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    event->accept();
    return;
  }
  QGraphicsView::mouseMoveEvent(event);
}

void WorldView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::MiddleButton && panning_) {
    panning_ = false;
    UpdateDragMode();
    event->accept();
    return;
  }
  QGraphicsView::mouseReleaseEvent(event);
}

}  // namespace asl::app
