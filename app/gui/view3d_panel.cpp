#include "app/gui/view3d_panel.h"

#include <QCheckBox>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace asl::app {
namespace {

constexpr double kRadiansPerPixel = 0.01;  // orbit speed
constexpr double kMaxElevationRad = 1.5;

}  // namespace

View3dPanel::View3dPanel(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  follow_ = new QCheckBox(tr("Follow robot"), this);
  follow_->setObjectName("follow_robot");
  follow_->move(6, 4);
  follow_->setAutoFillBackground(true);
  connect(follow_, &QCheckBox::toggled, this, [this](bool on) {
    view_.follow_robot = on;
    emit ViewChanged(view_);
  });
}

void View3dPanel::SetImage(const sim::RgbdImage& image) {
  if (image.width <= 0 || image.height <= 0) return;
  image_ = QImage(image.width, image.height, QImage::Format_RGB888);
  for (int v = 0; v < image.height; ++v) {
    std::copy_n(image.rgb.data() + 3 * static_cast<size_t>(v) * image.width, 3 * image.width,
                image_.scanLine(v));
  }
  update();
}

void View3dPanel::Clear() {
  image_ = QImage();
  update();
}

void View3dPanel::ResetView(const ViewerView& view) {
  view_ = view;
  const bool blocked = follow_->blockSignals(true);
  follow_->setChecked(view.follow_robot);
  follow_->blockSignals(blocked);
}

void View3dPanel::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(40, 40, 48));
  if (image_.isNull()) {
    painter.setPen(Qt::white);
    painter.drawText(rect(), Qt::AlignCenter, tr("3D view: Run ▸ Run Active SLAM or Teleop"));
    return;
  }
  const double scale =
      std::min(width() / double(image_.width()), height() / double(image_.height()));
  const QRectF target((width() - scale * image_.width()) / 2,
                      (height() - scale * image_.height()) / 2, scale * image_.width(),
                      scale * image_.height());
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(target, image_);
}

void View3dPanel::mousePressEvent(QMouseEvent* event) { last_mouse_ = event->position().toPoint(); }

void View3dPanel::mouseMoveEvent(QMouseEvent* event) {
  const QPoint position = event->position().toPoint();
  const QPoint delta = position - last_mouse_;
  last_mouse_ = position;
  if (view_.follow_robot) return;
  sim::OrbitView& orbit = view_.orbit;
  if (event->buttons() & Qt::LeftButton) {
    orbit.azimuth_rad -= kRadiansPerPixel * delta.x();
    orbit.elevation_rad = std::clamp(orbit.elevation_rad + kRadiansPerPixel * delta.y(),
                                     -kMaxElevationRad, kMaxElevationRad);
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // pan in the ground plane, along the view's right and forward directions
    const double metres_per_pixel = orbit.distance_m / std::max(height(), 1) * 1.0;
    const double right_x = -std::sin(orbit.azimuth_rad), right_y = std::cos(orbit.azimuth_rad);
    const double forward_x = -std::cos(orbit.azimuth_rad), forward_y = -std::sin(orbit.azimuth_rad);
    orbit.target_m.x() += metres_per_pixel * (-delta.x() * right_x + delta.y() * forward_x);
    orbit.target_m.y() += metres_per_pixel * (-delta.x() * right_y + delta.y() * forward_y);
  } else {
    return;
  }
  emit ViewChanged(view_);
}

void View3dPanel::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (view_.follow_robot) {
    view_.follow.distance_m =
        std::clamp(view_.follow.distance_m * std::pow(0.9, notches), 0.5, 20.0);
  } else {
    view_.orbit.distance_m =
        std::clamp(view_.orbit.distance_m * std::pow(0.9, notches), 0.5, 100.0);
  }
  emit ViewChanged(view_);
}

}  // namespace asl::app
