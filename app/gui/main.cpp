// asl-studio: the desktop application of Active SLAM Studio.
#include <QApplication>

#include "app/gui/main_window.h"

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName("Active SLAM Studio");
  QApplication::setOrganizationName("Active SLAM Studio");
  asl::app::MainWindow window;
  window.show();
  return QApplication::exec();
}
