#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

/// @file
/// The plots boundary of the app: one widget that draws named line series over a shared x
/// axis (time, steps, episodes), with autoscaled axes, a legend, and export as PNG and CSV.
/// Every live plot of the GUI (velocities, rewards, losses) is a PlotWidget.

namespace asl::app {

/// One line of a plot.
struct PlotSeries {
  QString name;                 ///< legend text and CSV column
  QColor color;                 ///< line colour
  std::vector<QPointF> points;  ///< (x, y), x non-decreasing
};

/// A line plot. GUI thread only; repaint is requested by Refresh() (the owner calls it from
/// its frame timer so that many appended points cost one repaint).
class PlotWidget : public QWidget {
  Q_OBJECT

 public:
  /// `x_label` and `y_label` name the axes (with units), e.g. "time (s)", "v (m/s)".
  PlotWidget(const QString& title, const QString& x_label, const QString& y_label,
             QWidget* parent = nullptr);

  /// Adds a series and returns its index.
  int AddSeries(const QString& name, const QColor& color);
  /// Appends a point to series `index`.
  void Append(int index, double x, double y);
  /// Removes every point (the series stay).
  void ClearPoints();
  const std::vector<PlotSeries>& series() const { return series_; }
  /// Repaints if points were appended since the last repaint. Returns true when it did.
  bool Refresh();
  /// How many times the plot was repainted by Refresh() (the benchmark's update rate).
  int refresh_count() const { return refresh_count_; }

  /// Writes the plot as a PNG image. @throws InputError when the file cannot be written.
  void ExportPng(const QString& path) const;
  /// Writes "series,x,y" rows (one per point, a header first) atomically.
  /// @throws InputError when the file cannot be written.
  void ExportCsv(const QString& path) const;

  QSize sizeHint() const override { return {420, 180}; }
  QSize minimumSizeHint() const override { return {200, 100}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString title_;
  QString x_label_;
  QString y_label_;
  std::vector<PlotSeries> series_;
  bool dirty_ = false;
  int refresh_count_ = 0;
};

}  // namespace asl::app
