#include "app/gui/screenshots.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QPixmap>

#include "app/gui/main_window.h"
#include "app/gui/world_document.h"
#include "app/gui/world_scene.h"
#include "app/gui/world_view.h"
#include "common/error.h"

namespace asl::app {
namespace {

void Save(const QPixmap& pixmap, const QString& path, QStringList& written) {
  if (pixmap.isNull() || !pixmap.save(path, "PNG")) {
    throw InputError(path.toStdString() +
                     ": cannot write the screenshot (check the folder is "
                     "writable and the disk is not full)");
  }
  written << path;
}

}  // namespace

void SelectShowcaseItem(MainWindow& window) {
  const sim::WorldSpec& spec = window.document()->spec();
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    if (spec.obstacles[i].motion) {
      window.scene()->SelectRefs({{ItemKind::kObstacle, static_cast<int>(i)}});
      return;
    }
  }
  if (!spec.obstacles.empty()) window.scene()->SelectRefs({{ItemKind::kObstacle, 0}});
}

QStringList WriteScreenshots(MainWindow& window, const QString& folder,
                             const ScreenshotOptions& options) {
  if (!QDir().mkpath(folder)) {
    throw InputError(folder.toStdString() + ": cannot create the screenshot folder");
  }
  window.resize(options.window_size);
  window.show();
  // let layouts settle (docks, status bar) before fitting the world into the view
  for (int i = 0; i < 3; ++i) QApplication::processEvents();
  window.view()->FitWorld();
  QApplication::processEvents();

  const QDir dir(folder);
  QStringList written;
  Save(window.grab(), dir.filePath("main_window.png"), written);
  Save(window.view()->grab(), dir.filePath("editor.png"), written);
  for (QDockWidget* dock : window.panels()) {
    if (!dock->isVisible()) continue;
    dock->raise();  // a tabbed panel shows its own content
    QApplication::processEvents();
    const QString id = dock->objectName().mid(QStringLiteral("panel_").size());
    // a panel squeezed by the default layout is shown at least at its preferred size
    QWidget* content = dock->widget();
    const QSize docked = content->size();
    const QSize wanted = docked.expandedTo(content->sizeHint());
    if (wanted != docked) {
      content->resize(wanted);
      Save(content->grab(), dir.filePath(QStringLiteral("panel_%1.png").arg(id)), written);
      content->resize(docked);
    } else {
      Save(dock->grab(), dir.filePath(QStringLiteral("panel_%1.png").arg(id)), written);
    }
  }
  return written;
}

}  // namespace asl::app
