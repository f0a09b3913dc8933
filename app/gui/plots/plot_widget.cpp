#include "app/gui/plots/plot_widget.h"

#include <QElapsedTimer>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::app {
namespace {

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `ticks` intervals over `span`.
double NiceStep(double span, int ticks) {
  const double raw = span / std::max(ticks, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
  return nice * magnitude;
}

}  // namespace

PlotWidget::PlotWidget(const QString& title, const QString& x_label, const QString& y_label,
                       QWidget* parent)
    : QWidget(parent), title_(title), x_label_(x_label), y_label_(y_label) {
  setAttribute(Qt::WA_OpaquePaintEvent);
}

int PlotWidget::AddSeries(const QString& name, const QColor& color) {
  series_.push_back({name, color, {}});
  dirty_ = true;
  return static_cast<int>(series_.size()) - 1;
}

void PlotWidget::Append(int index, double x, double y) {
  std::vector<QPointF>& points = series_.at(static_cast<size_t>(index)).points;
  points.emplace_back(x, y);
  // drop the oldest in chunks (an eighth of the window) so that appending stays O(1) amortised
  if (max_points_ > 0 && points.size() > max_points_ + max_points_ / 8) {
    points.erase(points.begin(), points.end() - static_cast<std::ptrdiff_t>(max_points_));
  }
  dirty_ = true;
}

void PlotWidget::SetPoints(int index, std::vector<QPointF> points) {
  series_.at(static_cast<size_t>(index)).points = std::move(points);
  dirty_ = true;
}

void PlotWidget::SetSeriesName(int index, const QString& name) {
  series_.at(static_cast<size_t>(index)).name = name;
  dirty_ = true;
}

void PlotWidget::SetMaxPoints(size_t max_points) {
  max_points_ = max_points;
  if (max_points_ == 0) return;
  for (PlotSeries& s : series_) {
    if (s.points.size() > max_points_) {
      s.points.erase(s.points.begin(), s.points.end() - static_cast<std::ptrdiff_t>(max_points_));
    }
  }
  dirty_ = true;
}

void PlotWidget::ClearPoints() {
  for (PlotSeries& s : series_) s.points.clear();
  dirty_ = true;
}

bool PlotWidget::Refresh() {
  if (!dirty_) return false;
  dirty_ = false;
  ++refresh_count_;
  update();
  return true;
}

void PlotWidget::paintEvent(QPaintEvent*) {
  ++paint_count_;
  QElapsedTimer clock;
  clock.start();
  Paint();
  paint_seconds_ += clock.nsecsElapsed() * 1e-9;
}

void PlotWidget::Paint() {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics metrics(font());
  const int line = metrics.height();
  const QRectF area(QPointF(8 + 5 * metrics.averageCharWidth() + line, line + 6),
                    QPointF(width() - 10, height() - 2 * line - 6));
  painter.setPen(palette().text().color());
  painter.drawText(QRectF(0, 2, width(), line), Qt::AlignHCenter, title_);
  painter.drawText(QRectF(area.left(), height() - line - 2, area.width(), line), Qt::AlignHCenter,
                   x_label_);
  painter.save();
  painter.translate(2, area.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-area.height() / 2, 0, area.height(), line), Qt::AlignHCenter, y_label_);
  painter.restore();
  if (area.width() < 10 || area.height() < 10) return;

  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : series_) {
    for (const QPointF& p : s.points) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }
  if (!std::isfinite(x0)) {
    x0 = 0.0;
    x1 = 1.0;
    y0 = 0.0;
    y1 = 1.0;
  }
  if (x1 - x0 < 1e-9) x1 = x0 + 1.0;
  if (y1 - y0 < 1e-9) {
    y0 -= 0.5;
    y1 += 0.5;
  }
  const double y_margin = 0.05 * (y1 - y0);
  y0 -= y_margin;
  y1 += y_margin;
  const auto to_screen = [&](double x, double y) {
    return QPointF(area.left() + (x - x0) / (x1 - x0) * area.width(),
                   area.bottom() - (y - y0) / (y1 - y0) * area.height());
  };

  // grid and tick labels
  const QColor grid = palette().mid().color();
  painter.setPen(QPen(grid, 0.5));
  const double x_step = NiceStep(x1 - x0, 6);
  for (double x = std::ceil(x0 / x_step) * x_step; x <= x1 + 1e-9; x += x_step) {
    const QPointF p = to_screen(x, y0);
    painter.setPen(QPen(grid, 0.5));
    painter.drawLine(QPointF(p.x(), area.top()), QPointF(p.x(), area.bottom()));
    painter.setPen(palette().text().color());
    // centred under its grid line, but kept inside the widget (the last one at the right edge)
    const QString label = QString::number(x, 'g', 4);
    const double label_width = metrics.horizontalAdvance(label) + 2.0;
    const double label_left =
        std::clamp(p.x() - label_width / 2.0, 0.0, std::max(0.0, width() - label_width - 1.0));
    painter.drawText(QRectF(label_left, area.bottom() + 1, label_width, line), Qt::AlignHCenter,
                     label);
  }
  const double y_step = NiceStep(y1 - y0, 4);
  for (double y = std::ceil(y0 / y_step) * y_step; y <= y1 + 1e-9; y += y_step) {
    const QPointF p = to_screen(x0, y);
    painter.setPen(QPen(grid, 0.5));
    painter.drawLine(QPointF(area.left(), p.y()), QPointF(area.right(), p.y()));
    painter.setPen(palette().text().color());
    painter.drawText(QRectF(0, p.y() - line / 2.0, area.left() - 3, line),
                     Qt::AlignRight | Qt::AlignVCenter, QString::number(y, 'g', 3));
  }
  painter.setPen(palette().text().color());
  painter.drawRect(area);

  // lines (decimated to about two points per pixel column) and legend
  painter.setClipRect(area);
  for (const PlotSeries& s : series_) {
    if (s.points.empty()) continue;
    const size_t stride =
        std::max<size_t>(1, s.points.size() / static_cast<size_t>(2 * area.width()));
    QPainterPath path(to_screen(s.points.front().x(), s.points.front().y()));
    for (size_t i = stride; i < s.points.size(); i += stride) {
      path.lineTo(to_screen(s.points[i].x(), s.points[i].y()));
    }
    path.lineTo(to_screen(s.points.back().x(), s.points.back().y()));
    painter.setPen(QPen(s.color, 1.5));
    painter.drawPath(path);
  }
  painter.setClipping(false);
  // legend entries left to right, wrapping onto a new row when the next would not fit
  double legend_x = area.left() + 6;
  double legend_top = area.top();
  for (const PlotSeries& s : series_) {
    const double entry_width = 30 + metrics.horizontalAdvance(s.name);
    if (legend_x > area.left() + 6 && legend_x + entry_width - 12 > area.right()) {
      legend_x = area.left() + 6;
      legend_top += line;
    }
    painter.setPen(QPen(s.color, 2));
    painter.drawLine(QPointF(legend_x, legend_top + line / 2.0 + 2),
                     QPointF(legend_x + 14, legend_top + line / 2.0 + 2));
    painter.setPen(palette().text().color());
    painter.drawText(QPointF(legend_x + 18, legend_top + line), s.name);
    legend_x += entry_width;
  }
}

void PlotWidget::ExportPng(const QString& path) const {
  QPixmap pixmap(size().expandedTo(sizeHint()));
  const_cast<PlotWidget*>(this)->render(&pixmap);
  if (!pixmap.save(path, "PNG")) {
    throw InputError(path.toStdString() +
                     ": cannot write the plot image (check the folder exists and is writable)");
  }
}

void PlotWidget::ExportCsv(const QString& path) const {
  std::ostringstream out;
  out.precision(9);
  out << "series,x,y\n";
  for (const PlotSeries& s : series_) {
    for (const QPointF& p : s.points) {
      out << s.name.toStdString() << ',' << p.x() << ',' << p.y() << '\n';
    }
  }
  WriteFileAtomically(path.toStdString(), out.str());
}

}  // namespace asl::app
