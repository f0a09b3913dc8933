#include "app/gui/main_window.h"

#include <QLabel>
#include <QStatusBar>

namespace asl::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Active SLAM Studio");
  setCentralWidget(new QLabel("Active SLAM Studio", this));
  statusBar()->showMessage("ready");
  resize(1280, 800);
}

}  // namespace asl::app
