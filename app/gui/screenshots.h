#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

/// @file
/// Screenshots of the main window and of each panel, for the README and the user guide.
/// Works offscreen (QT_QPA_PLATFORM=offscreen): widgets are drawn with QWidget::grab().

namespace asl::app {

class MainWindow;

/// How screenshots are taken.
struct ScreenshotOptions {
  QSize window_size{1280, 800};  ///< the main window's size (px)
};

/// Selects something that shows the editor's handles and a full properties panel: the first
/// moving obstacle, else the first obstacle, else nothing.
void SelectShowcaseItem(MainWindow& window);

/// Shows and lays out `window`, then writes `main_window.png`, `editor.png` (the central
/// view) and `panel_<id>.png` for each visible panel into `folder` (created if needed).
/// Returns the files written. @throws InputError naming the file when one cannot be written.
QStringList WriteScreenshots(MainWindow& window, const QString& folder,
                             const ScreenshotOptions& options = {});

}  // namespace asl::app
