#pragma once

#include <QWidget>
#include <functional>
#include <optional>

#include "app/gui/world_document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;

/// @file
/// The editor's properties panel: the fields of the selected element (or of the world when
/// nothing is selected). Each change is one undoable command; stepping a spin box repeatedly
/// merges into one undo step. Widgets carry object names ("obstacle_size_x", ...) for tests.

namespace asl::app {

class WorldScene;

/// Shows and edits the selection's properties. `document` and `scene` must outlive it.
class PropertiesPanel : public QWidget {
  Q_OBJECT

 public:
  PropertiesPanel(WorldDocument* document, WorldScene* scene, QWidget* parent = nullptr);

  /// The element shown, if exactly one is selected.
  std::optional<ItemRef> current() const { return current_; }

 private:
  // Fields whose consecutive edits merge into one undo step; the values are merge keys.
  enum Field {
    kNone = 0,
    kWorldBounds = 100,
    kWorldSeed,
    kWallStartX,
    kWallStartY,
    kWallEndX,
    kWallEndY,
    kWallThickness,
    kWallHeight,
    kObstacleX,
    kObstacleY,
    kObstacleYaw,
    kObstacleSizeX,
    kObstacleSizeY,
    kObstacleHeight,
    kObstacleRadius,
    kMotionSpeed,
    kMotionPeriod,
    kMotionPhase,
    kRobotX,
    kRobotY,
    kRobotYaw,
    kRegion,
    kClearance,
  };

  QWidget* BuildWorldPage();
  QWidget* BuildMultiPage();
  QWidget* BuildWallPage();
  QWidget* BuildObstaclePage();
  QWidget* BuildRobotPage();
  void Refresh();
  void LoadWorld();
  void LoadWall(const sim::Wall& wall);
  void LoadObstacle(const sim::Obstacle& obstacle);
  void LoadRobot(const sim::RobotStart& start);

  QDoubleSpinBox* Spin(const QString& name, double min, double max, double step, int decimals,
                       const QString& suffix, std::function<void(double)> apply);
  void EditWall(Field field, const QString& text, const std::function<void(sim::Wall&)>& mutate);
  void EditObstacle(Field field, const QString& text,
                    const std::function<void(sim::Obstacle&)>& mutate);
  void EditRobot(Field field, const QString& text,
                 const std::function<void(sim::RobotStart&)>& mutate);
  void Commit(const ItemValue& before, const ItemValue& after, const QString& text, Field field);
  void PickColor();

  WorldDocument* document_;
  WorldScene* scene_;
  std::optional<ItemRef> current_;
  QStackedWidget* pages_ = nullptr;
  QWidget* world_page_ = nullptr;
  QWidget* multi_page_ = nullptr;
  QWidget* wall_page_ = nullptr;
  QWidget* obstacle_page_ = nullptr;
  QWidget* robot_page_ = nullptr;

  // world
  QLineEdit* world_name_ = nullptr;
  QDoubleSpinBox* bounds_min_x_ = nullptr;
  QDoubleSpinBox* bounds_min_y_ = nullptr;
  QDoubleSpinBox* bounds_max_x_ = nullptr;
  QDoubleSpinBox* bounds_max_y_ = nullptr;
  QSpinBox* world_seed_ = nullptr;
  QLabel* world_summary_ = nullptr;
  // several selected
  QLabel* multi_summary_ = nullptr;
  // wall
  QDoubleSpinBox* wall_start_x_ = nullptr;
  QDoubleSpinBox* wall_start_y_ = nullptr;
  QDoubleSpinBox* wall_end_x_ = nullptr;
  QDoubleSpinBox* wall_end_y_ = nullptr;
  QLabel* wall_length_ = nullptr;
  QDoubleSpinBox* wall_thickness_ = nullptr;
  QDoubleSpinBox* wall_height_ = nullptr;
  QPushButton* wall_color_ = nullptr;
  // obstacle
  QFormLayout* obstacle_form_ = nullptr;
  QLineEdit* obstacle_name_ = nullptr;
  QComboBox* obstacle_kind_ = nullptr;
  QComboBox* obstacle_shape_ = nullptr;
  QLabel* obstacle_mesh_ = nullptr;
  QHBoxLayout* obstacle_position_row_ = nullptr;
  QDoubleSpinBox* obstacle_x_ = nullptr;
  QDoubleSpinBox* obstacle_y_ = nullptr;
  QDoubleSpinBox* obstacle_yaw_ = nullptr;
  QDoubleSpinBox* obstacle_size_x_ = nullptr;
  QDoubleSpinBox* obstacle_size_y_ = nullptr;
  QDoubleSpinBox* obstacle_radius_ = nullptr;
  QDoubleSpinBox* obstacle_height_ = nullptr;
  QPushButton* obstacle_color_ = nullptr;
  QCheckBox* obstacle_moves_ = nullptr;
  QComboBox* motion_mode_ = nullptr;
  QDoubleSpinBox* motion_speed_ = nullptr;
  QDoubleSpinBox* motion_period_ = nullptr;
  QDoubleSpinBox* motion_phase_ = nullptr;
  QLabel* motion_waypoints_ = nullptr;
  QPushButton* add_waypoint_ = nullptr;
  QPushButton* remove_waypoint_ = nullptr;
  QHBoxLayout* waypoint_row_ = nullptr;
  QLabel* motion_hint_ = nullptr;
  // robot start
  QFormLayout* robot_form_ = nullptr;
  QCheckBox* robot_fixed_ = nullptr;
  QDoubleSpinBox* robot_x_ = nullptr;
  QDoubleSpinBox* robot_y_ = nullptr;
  QDoubleSpinBox* robot_yaw_ = nullptr;
  QDoubleSpinBox* region_min_x_ = nullptr;
  QDoubleSpinBox* region_min_y_ = nullptr;
  QDoubleSpinBox* region_max_x_ = nullptr;
  QDoubleSpinBox* region_max_y_ = nullptr;
  QDoubleSpinBox* clearance_ = nullptr;
};

}  // namespace asl::app
