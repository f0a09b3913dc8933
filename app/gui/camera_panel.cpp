#include "app/gui/camera_panel.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace asl::app {
namespace {

constexpr float kDepthRangeM = 8.0f;  // depth drawn from 0 (white) to this (black)

}  // namespace

CameraPanel::CameraPanel(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void CameraPanel::SetSensors(const sim::RgbdImage& image, const sim::LaserScan& scan) {
  scan_ = scan;
  if (image.width > 0 && image.height > 0) {
    rgb_ = QImage(image.width, image.height, QImage::Format_RGB888);
    for (int v = 0; v < image.height; ++v) {
      std::copy_n(image.rgb.data() + 3 * static_cast<size_t>(v) * image.width, 3 * image.width,
                  rgb_.scanLine(v));
    }
    depth_ = QImage(image.width, image.height, QImage::Format_Grayscale8);
    const bool has_depth = image.depth_m.size() == static_cast<size_t>(image.width) * image.height;
    for (int v = 0; v < image.height; ++v) {
      uchar* line = depth_.scanLine(v);
      for (int u = 0; u < image.width; ++u) {
        const float d = has_depth ? image.Depth(u, v) : 0.0f;
        line[u] =
            (d > 0.0f && std::isfinite(d))
                ? static_cast<uchar>(255.0f * (1.0f - std::min(d, kDepthRangeM) / kDepthRangeM))
                : 0;
      }
    }
  }
  update();
}

void CameraPanel::Clear() {
  rgb_ = QImage();
  depth_ = QImage();
  scan_ = {};
  update();
}

void CameraPanel::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QFontMetrics metrics(font());
  const int caption = metrics.height() + 2;
  const double cell_w = width() / 3.0;
  const QRectF cells[3] = {QRectF(0, caption, cell_w, height() - caption),
                           QRectF(cell_w, caption, cell_w, height() - caption),
                           QRectF(2 * cell_w, caption, cell_w, height() - caption)};
  const QString titles[3] = {
      rgb_.isNull() ? tr("camera") : tr("camera %1×%2").arg(rgb_.width()).arg(rgb_.height()),
      tr("depth (0–%1 m)").arg(double(kDepthRangeM)), tr("lidar")};
  painter.setPen(palette().text().color());
  for (int i = 0; i < 3; ++i) {
    painter.drawText(QRectF(cells[i].left(), 0, cell_w, caption), Qt::AlignHCenter, titles[i]);
  }
  const auto draw_scaled = [&](const QImage& image, const QRectF& cell) {
    if (image.isNull()) return;
    const double scale =
        std::min((cell.width() - 6) / image.width(), cell.height() / image.height());
    const QRectF target(cell.center().x() - scale * image.width() / 2, cell.top(),
                        scale * image.width(), scale * image.height());
    painter.drawImage(target, image);  // nearest-neighbour: the pixels the policy sees
  };
  draw_scaled(rgb_, cells[0]);
  draw_scaled(depth_, cells[1]);

  // the scan in the lidar frame, x forward (up on screen), scaled to the longest range
  const QRectF lidar = cells[2].adjusted(4, 0, -4, 0);
  const double side = std::min(lidar.width(), lidar.height());
  const QRectF square(lidar.center().x() - side / 2, lidar.top(), side, side);
  painter.fillRect(square, QColor(24, 24, 32));
  if (!scan_.ranges_m.empty() && scan_.range_max_m > 0.0f) {
    painter.setRenderHint(QPainter::Antialiasing);
    const QPointF centre = square.center();
    const double px_per_m = side / 2.0 / scan_.range_max_m;
    painter.setPen(QPen(QColor(255, 170, 40), 2));
    for (int i = 0; i < static_cast<int>(scan_.ranges_m.size()); ++i) {
      const float r = scan_.ranges_m[static_cast<size_t>(i)];
      if (!(r >= scan_.range_min_m && r <= scan_.range_max_m)) continue;
      const double angle = scan_.Angle(i);
      painter.drawPoint(centre +
                        QPointF(-std::sin(angle) * r * px_per_m, -std::cos(angle) * r * px_per_m));
    }
    painter.setPen(QPen(QColor(80, 200, 255), 2));
    painter.drawEllipse(centre, 3.0, 3.0);
    painter.drawLine(centre, centre + QPointF(0, -10));
  }
}

}  // namespace asl::app
