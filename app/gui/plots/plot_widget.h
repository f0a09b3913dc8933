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
  /// Appends a point to series `index` (the oldest are dropped beyond max_points()).
  void Append(int index, double x, double y);
  /// Replaces the points of series `index` in bulk (x non-decreasing).
  void SetPoints(int index, std::vector<QPointF> points);
  /// Renames series `index` (legend and CSV column).
  void SetSeriesName(int index, const QString& name);
  /// Keeps only the newest `max_points` points of each series (a scrolling window, e.g. the
  /// last 600 steps of a live trace); 0 keeps everything (the default).
  void SetMaxPoints(size_t max_points);
  size_t max_points() const { return max_points_; }
  /// Removes every point (the series stay).
  void ClearPoints();
  const std::vector<PlotSeries>& series() const { return series_; }
  /// Repaints if points were appended since the last repaint. Returns true when it did.
  bool Refresh();
  /// How many times Refresh() requested a repaint because points had changed.
  int refresh_count() const { return refresh_count_; }
  /// How many times the widget actually painted itself (paintEvent; the benchmark's rate).
  int paint_count() const { return paint_count_; }
  /// Wall-clock time spent in paintEvent so far (s): what the repaints cost the GUI thread.
  double paint_seconds() const { return paint_seconds_; }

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
  void Paint();

  QString title_;
  QString x_label_;
  QString y_label_;
  std::vector<PlotSeries> series_;
  size_t max_points_ = 0;
  bool dirty_ = false;
  int refresh_count_ = 0;
  int paint_count_ = 0;
  double paint_seconds_ = 0.0;
};

}  // namespace asl::app
