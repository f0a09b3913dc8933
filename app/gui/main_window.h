#pragma once

#include <QMainWindow>

namespace asl::app {

/// The main window of Active SLAM Studio.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace asl::app
