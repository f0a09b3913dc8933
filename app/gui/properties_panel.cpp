#include "app/gui/properties_panel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/edit_commands.h"
#include "app/gui/scene_geometry.h"
#include "app/gui/world_scene.h"

namespace asl::app {
namespace {

constexpr double kMaxCoordinate_m = 100.0;
constexpr double kRadToDeg = 180.0 / M_PI;
const sim::ObstacleKind kKinds[] = {sim::ObstacleKind::kWall,   sim::ObstacleKind::kCabinet,
                                    sim::ObstacleKind::kBin,    sim::ObstacleKind::kBox,
                                    sim::ObstacleKind::kColumn, sim::ObstacleKind::kPedestrian};

void SetSpin(QDoubleSpinBox* spin, double value) {
  const QSignalBlocker blocker(spin);
  spin->setValue(value);
}

void SetSwatch(QPushButton* button, const sim::Color& color) {
  const QColor c = ToQColor(color);
  button->setText(c.name());
  button->setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; }")
                            .arg(c.name(), c.lightnessF() < 0.5 ? "white" : "black"));
}

QLabel* Heading(const QString& text) {
  auto* label = new QLabel(QStringLiteral("<b>%1</b>").arg(text));
  label->setContentsMargins(0, 4, 0, 2);
  return label;
}

// The speed that gives `period_s` on this motion's path.
double SpeedForPeriod(const sim::Motion& motion, double period_s) {
  sim::Motion unit = motion;
  unit.speed_mps = 1.0;
  return sim::MotionPeriod(unit) / period_s;
}

}  // namespace

PropertiesPanel::PropertiesPanel(WorldDocument* document, WorldScene* scene, QWidget* parent)
    : QWidget(parent), document_(document), scene_(scene) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  pages_ = new QStackedWidget(this);
  world_page_ = BuildWorldPage();
  multi_page_ = BuildMultiPage();
  wall_page_ = BuildWallPage();
  obstacle_page_ = BuildObstaclePage();
  robot_page_ = BuildRobotPage();
  for (QWidget* page : {world_page_, multi_page_, wall_page_, obstacle_page_, robot_page_}) {
    pages_->addWidget(page);
  }
  layout->addWidget(pages_);
  layout->addStretch(1);

  connect(scene_, &WorldScene::selectedRefsChanged, this, &PropertiesPanel::Refresh);
  connect(document_, &WorldDocument::itemChanged, this, [this](const ItemRef& ref) {
    if (current_ && *current_ == ref) Refresh();
  });
  connect(document_, &WorldDocument::propertiesChanged, this, &PropertiesPanel::Refresh);
  connect(document_, &WorldDocument::structureChanged, this, &PropertiesPanel::Refresh);
  Refresh();
}

QDoubleSpinBox* PropertiesPanel::Spin(const QString& name, double min, double max, double step,
                                      int decimals, const QString& suffix,
                                      std::function<void(double)> apply) {
  auto* spin = new QDoubleSpinBox;
  spin->setObjectName(name);
  spin->setRange(min, max);
  spin->setSingleStep(step);
  spin->setDecimals(decimals);
  spin->setSuffix(suffix);
  spin->setKeyboardTracking(false);  // one edit per Enter or step, not per keystroke
  spin->setAccelerated(true);
  connect(spin, &QDoubleSpinBox::valueChanged, this, std::move(apply));
  return spin;
}

void PropertiesPanel::Commit(const ItemValue& before, const ItemValue& after, const QString& text,
                             Field field) {
  if (!current_ || before == after) return;
  document_->undo_stack()->push(
      new ChangeItemsCommand(document_, {{*current_, before, after}}, text, field));
}

void PropertiesPanel::EditWall(Field field, const QString& text,
                               const std::function<void(sim::Wall&)>& mutate) {
  if (!current_ || current_->kind != ItemKind::kWall) return;
  const sim::Wall before = std::get<sim::Wall>(document_->Value(*current_));
  sim::Wall after = before;
  mutate(after);
  if ((after.end_m - after.start_m).norm() < 1e-3) {
    Refresh();  // a wall needs two distinct ends: put the field back
    return;
  }
  Commit(before, after, text, field);
}

void PropertiesPanel::EditObstacle(Field field, const QString& text,
                                   const std::function<void(sim::Obstacle&)>& mutate) {
  if (!current_ || current_->kind != ItemKind::kObstacle) return;
  const sim::Obstacle before = std::get<sim::Obstacle>(document_->Value(*current_));
  sim::Obstacle after = before;
  mutate(after);
  Commit(before, after, text, field);
}

void PropertiesPanel::EditRobot(Field field, const QString& text,
                                const std::function<void(sim::RobotStart&)>& mutate) {
  if (!current_ || current_->kind != ItemKind::kRobotStart) return;
  const sim::RobotStart before = document_->spec().robot_start;
  sim::RobotStart after = before;
  mutate(after);
  Commit(before, after, text, field);
}

QWidget* PropertiesPanel::BuildWorldPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  form->addRow(Heading(QStringLiteral("World")));
  world_name_ = new QLineEdit;
  world_name_->setObjectName("world_name");
  connect(world_name_, &QLineEdit::editingFinished, this, [this] {
    WorldProperties after = document_->Properties();
    after.name = world_name_->text().trimmed().toStdString();
    if (after == document_->Properties()) return;
    document_->undo_stack()->push(new SetPropertiesCommand(document_, document_->Properties(),
                                                           after, QStringLiteral("Rename world")));
  });
  form->addRow(QStringLiteral("Name"), world_name_);

  const auto bounds_edit = [this](auto mutate) {
    return [this, mutate](double value) {
      WorldProperties after = document_->Properties();
      mutate(after.bounds, value);
      if (!(after.bounds.min_m.array() < after.bounds.max_m.array()).all()) {
        LoadWorld();  // min must stay below max: put the field back
        return;
      }
      auto* command = new SetPropertiesCommand(document_, document_->Properties(), after,
                                               QStringLiteral("Change bounds"));
      document_->undo_stack()->push(command);
    };
  };
  bounds_min_x_ = Spin("bounds_min_x", -kMaxCoordinate_m, kMaxCoordinate_m, 0.5, 2, " m",
                       bounds_edit([](sim::Bounds& b, double v) { b.min_m.x() = v; }));
  bounds_min_y_ = Spin("bounds_min_y", -kMaxCoordinate_m, kMaxCoordinate_m, 0.5, 2, " m",
                       bounds_edit([](sim::Bounds& b, double v) { b.min_m.y() = v; }));
  bounds_max_x_ = Spin("bounds_max_x", -kMaxCoordinate_m, kMaxCoordinate_m, 0.5, 2, " m",
                       bounds_edit([](sim::Bounds& b, double v) { b.max_m.x() = v; }));
  bounds_max_y_ = Spin("bounds_max_y", -kMaxCoordinate_m, kMaxCoordinate_m, 0.5, 2, " m",
                       bounds_edit([](sim::Bounds& b, double v) { b.max_m.y() = v; }));
  auto* min_row = new QHBoxLayout;
  min_row->addWidget(bounds_min_x_);
  min_row->addWidget(bounds_min_y_);
  auto* max_row = new QHBoxLayout;
  max_row->addWidget(bounds_max_x_);
  max_row->addWidget(bounds_max_y_);
  form->addRow(QStringLiteral("Bounds min (x, y)"), min_row);
  form->addRow(QStringLiteral("Bounds max (x, y)"), max_row);

  world_seed_ = new QSpinBox;
  world_seed_->setObjectName("world_seed");
  world_seed_->setRange(0, std::numeric_limits<int>::max());
  world_seed_->setKeyboardTracking(false);
  world_seed_->setToolTip(QStringLiteral("Default seed for spawn poses and obstacle phases"));
  connect(world_seed_, &QSpinBox::valueChanged, this, [this](int seed) {
    WorldProperties after = document_->Properties();
    after.seed = static_cast<uint64_t>(seed);
    if (after == document_->Properties()) return;
    document_->undo_stack()->push(new SetPropertiesCommand(document_, document_->Properties(),
                                                           after, QStringLiteral("Change seed")));
  });
  form->addRow(QStringLiteral("Seed"), world_seed_);
  world_summary_ = new QLabel;
  world_summary_->setObjectName("world_summary");
  world_summary_->setWordWrap(true);
  form->addRow(world_summary_);
  auto* hint = new QLabel(QStringLiteral(
      "Pick a tool in the palette and drag in the editor to place it; select to edit."));
  hint->setWordWrap(true);
  hint->setEnabled(false);
  form->addRow(hint);
  return page;
}

QWidget* PropertiesPanel::BuildMultiPage() {
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  multi_summary_ = new QLabel;
  multi_summary_->setObjectName("multi_summary");
  multi_summary_->setWordWrap(true);
  layout->addWidget(multi_summary_);
  return page;
}

QWidget* PropertiesPanel::BuildWallPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  form->addRow(Heading(QStringLiteral("Wall")));
  const auto L = kMaxCoordinate_m;
  wall_start_x_ = Spin("wall_start_x", -L, L, 0.05, 3, " m", [this](double v) {
    EditWall(kWallStartX, "Move wall start", [v](sim::Wall& w) { w.start_m.x() = v; });
  });
  wall_start_y_ = Spin("wall_start_y", -L, L, 0.05, 3, " m", [this](double v) {
    EditWall(kWallStartY, "Move wall start", [v](sim::Wall& w) { w.start_m.y() = v; });
  });
  wall_end_x_ = Spin("wall_end_x", -L, L, 0.05, 3, " m", [this](double v) {
    EditWall(kWallEndX, "Move wall end", [v](sim::Wall& w) { w.end_m.x() = v; });
  });
  wall_end_y_ = Spin("wall_end_y", -L, L, 0.05, 3, " m", [this](double v) {
    EditWall(kWallEndY, "Move wall end", [v](sim::Wall& w) { w.end_m.y() = v; });
  });
  auto* start_row = new QHBoxLayout;
  start_row->addWidget(wall_start_x_);
  start_row->addWidget(wall_start_y_);
  auto* end_row = new QHBoxLayout;
  end_row->addWidget(wall_end_x_);
  end_row->addWidget(wall_end_y_);
  form->addRow(QStringLiteral("Start (x, y)"), start_row);
  form->addRow(QStringLiteral("End (x, y)"), end_row);
  wall_length_ = new QLabel;
  wall_length_->setObjectName("wall_length");
  form->addRow(QStringLiteral("Length"), wall_length_);
  wall_thickness_ = Spin("wall_thickness", 0.01, 2.0, 0.05, 3, " m", [this](double v) {
    EditWall(kWallThickness, "Change wall thickness", [v](sim::Wall& w) { w.thickness_m = v; });
  });
  form->addRow(QStringLiteral("Thickness"), wall_thickness_);
  wall_height_ = Spin("wall_height", 0.05, 10.0, 0.1, 2, " m", [this](double v) {
    EditWall(kWallHeight, "Change wall height", [v](sim::Wall& w) { w.height_m = v; });
  });
  form->addRow(QStringLiteral("Height"), wall_height_);
  wall_color_ = new QPushButton;
  wall_color_->setObjectName("wall_color");
  connect(wall_color_, &QPushButton::clicked, this, &PropertiesPanel::PickColor);
  form->addRow(QStringLiteral("Colour"), wall_color_);
  return page;
}

QWidget* PropertiesPanel::BuildObstaclePage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  obstacle_form_ = form;
  form->addRow(Heading(QStringLiteral("Obstacle")));
  obstacle_name_ = new QLineEdit;
  obstacle_name_->setObjectName("obstacle_name");
  connect(obstacle_name_, &QLineEdit::editingFinished, this, [this] {
    const std::string name = obstacle_name_->text().trimmed().toStdString();
    EditObstacle(kNone, "Rename obstacle", [&](sim::Obstacle& o) { o.name = name; });
  });
  form->addRow(QStringLiteral("Name"), obstacle_name_);

  obstacle_kind_ = new QComboBox;
  obstacle_kind_->setObjectName("obstacle_kind");
  for (const sim::ObstacleKind kind : kKinds) {
    obstacle_kind_->addItem(QString::fromLatin1(sim::ToString(kind)), static_cast<int>(kind));
  }
  connect(obstacle_kind_, &QComboBox::activated, this, [this](int row) {
    const auto kind = static_cast<sim::ObstacleKind>(obstacle_kind_->itemData(row).toInt());
    EditObstacle(kNone, "Change kind", [kind](sim::Obstacle& o) {
      // a colour left at the old kind's default follows the kind
      if (o.color == sim::DefaultColor(o.kind)) o.color = sim::DefaultColor(kind);
      o.kind = kind;
    });
  });
  form->addRow(QStringLiteral("Kind"), obstacle_kind_);

  obstacle_shape_ = new QComboBox;
  obstacle_shape_->setObjectName("obstacle_shape");
  obstacle_shape_->addItem(QStringLiteral("Box"), static_cast<int>(sim::ShapeType::kBox));
  obstacle_shape_->addItem(QStringLiteral("Cylinder"), static_cast<int>(sim::ShapeType::kCylinder));
  connect(obstacle_shape_, &QComboBox::activated, this, [this](int row) {
    const auto type = static_cast<sim::ShapeType>(obstacle_shape_->itemData(row).toInt());
    EditObstacle(kNone, "Change shape", [type](sim::Obstacle& o) {
      if (o.shape.type == type) return;
      // keep the footprint and height as close as the new primitive allows
      if (type == sim::ShapeType::kCylinder && o.shape.type == sim::ShapeType::kBox) {
        o.shape.radius_m = 0.5 * std::max(o.shape.box_size_m.x(), o.shape.box_size_m.y());
        o.shape.height_m = o.shape.box_size_m.z();
      } else if (type == sim::ShapeType::kBox) {
        o.shape.box_size_m = {2.0 * o.shape.radius_m, 2.0 * o.shape.radius_m, o.shape.height_m};
      }
      o.shape.type = type;
    });
  });
  form->addRow(QStringLiteral("Shape"), obstacle_shape_);
  obstacle_mesh_ = new QLabel;
  obstacle_mesh_->setObjectName("obstacle_mesh");
  obstacle_mesh_->setWordWrap(true);
  form->addRow(QStringLiteral("Mesh"), obstacle_mesh_);

  const auto L = kMaxCoordinate_m;
  obstacle_x_ = Spin("obstacle_x", -L, L, 0.05, 3, " m", [this](double v) {
    EditObstacle(kObstacleX, "Move obstacle", [v](sim::Obstacle& o) { o.pose.x = v; });
  });
  obstacle_y_ = Spin("obstacle_y", -L, L, 0.05, 3, " m", [this](double v) {
    EditObstacle(kObstacleY, "Move obstacle", [v](sim::Obstacle& o) { o.pose.y = v; });
  });
  obstacle_position_row_ = new QHBoxLayout;
  obstacle_position_row_->addWidget(obstacle_x_);
  obstacle_position_row_->addWidget(obstacle_y_);
  form->addRow(QStringLiteral("Position (x, y)"), obstacle_position_row_);
  obstacle_yaw_ =
      Spin("obstacle_yaw", -180.0, 180.0, 5.0, 1, QStringLiteral("°"), [this](double v) {
        EditObstacle(kObstacleYaw, "Rotate",
                     [v](sim::Obstacle& o) { o.pose.theta = sim::WrapAngle(v / kRadToDeg); });
      });
  form->addRow(QStringLiteral("Yaw"), obstacle_yaw_);
  obstacle_size_x_ = Spin("obstacle_size_x", 0.01, 50.0, 0.05, 3, " m", [this](double v) {
    EditObstacle(kObstacleSizeX, "Resize", [v](sim::Obstacle& o) { o.shape.box_size_m.x() = v; });
  });
  obstacle_size_y_ = Spin("obstacle_size_y", 0.01, 50.0, 0.05, 3, " m", [this](double v) {
    EditObstacle(kObstacleSizeY, "Resize", [v](sim::Obstacle& o) { o.shape.box_size_m.y() = v; });
  });
  form->addRow(QStringLiteral("Size x"), obstacle_size_x_);
  form->addRow(QStringLiteral("Size y"), obstacle_size_y_);
  obstacle_radius_ = Spin("obstacle_radius", 0.01, 25.0, 0.05, 3, " m", [this](double v) {
    EditObstacle(kObstacleRadius, "Resize", [v](sim::Obstacle& o) { o.shape.radius_m = v; });
  });
  form->addRow(QStringLiteral("Radius"), obstacle_radius_);
  obstacle_height_ = Spin("obstacle_height", 0.01, 10.0, 0.1, 2, " m", [this](double v) {
    EditObstacle(kObstacleHeight, "Change height", [v](sim::Obstacle& o) {
      if (o.shape.type == sim::ShapeType::kBox) {
        o.shape.box_size_m.z() = v;
      } else {
        o.shape.height_m = v;
      }
    });
  });
  form->addRow(QStringLiteral("Height"), obstacle_height_);
  obstacle_color_ = new QPushButton;
  obstacle_color_->setObjectName("obstacle_color");
  connect(obstacle_color_, &QPushButton::clicked, this, &PropertiesPanel::PickColor);
  form->addRow(QStringLiteral("Colour"), obstacle_color_);

  form->addRow(Heading(QStringLiteral("Motion")));
  obstacle_moves_ = new QCheckBox(QStringLiteral("Moves along a path"));
  obstacle_moves_->setObjectName("obstacle_moves");
  connect(obstacle_moves_, &QCheckBox::toggled, this, [this](bool moves) {
    EditObstacle(kNone, moves ? "Make obstacle move" : "Make obstacle static",
                 [this, moves](sim::Obstacle& o) {
                   if (moves == o.motion.has_value()) return;
                   if (moves) {
                     // a 2 m path through where it stands, inside the bounds
                     const sim::Bounds& b = document_->spec().bounds;
                     const Eigen::Vector2d c(o.pose.x, o.pose.y);
                     sim::Motion motion;
                     motion.waypoints_m = {(c - Eigen::Vector2d(1.0, 0.0)).cwiseMax(b.min_m),
                                           (c + Eigen::Vector2d(1.0, 0.0)).cwiseMin(b.max_m)};
                     o.motion = motion;
                     o.pose.x = 0.0;
                     o.pose.y = 0.0;
                   } else {
                     // it stays where the path had it at t = 0
                     const sim::Pose2 pose = sim::ObstaclePoseAt(o, 0.0);
                     o.motion.reset();
                     o.pose = pose;
                   }
                 });
  });
  form->addRow(obstacle_moves_);
  motion_mode_ = new QComboBox;
  motion_mode_->setObjectName("motion_mode");
  motion_mode_->addItem(QStringLiteral("Back and forth"),
                        static_cast<int>(sim::PathMode::kBackAndForth));
  motion_mode_->addItem(QStringLiteral("Loop"), static_cast<int>(sim::PathMode::kLoop));
  connect(motion_mode_, &QComboBox::activated, this, [this](int row) {
    const auto mode = static_cast<sim::PathMode>(motion_mode_->itemData(row).toInt());
    EditObstacle(kNone, "Change path mode", [mode](sim::Obstacle& o) {
      if (o.motion) o.motion->mode = mode;
    });
  });
  form->addRow(QStringLiteral("Path"), motion_mode_);
  motion_speed_ = Spin("motion_speed", 0.01, 5.0, 0.05, 3, " m/s", [this](double v) {
    EditObstacle(kMotionSpeed, "Change speed", [v](sim::Obstacle& o) {
      if (o.motion) o.motion->speed_mps = v;
    });
  });
  form->addRow(QStringLiteral("Speed"), motion_speed_);
  motion_period_ = Spin("motion_period", 0.1, 3600.0, 1.0, 2, " s", [this](double v) {
    EditObstacle(kMotionPeriod, "Change period", [v](sim::Obstacle& o) {
      if (o.motion) o.motion->speed_mps = SpeedForPeriod(*o.motion, v);
    });
  });
  motion_period_->setToolTip(QStringLiteral("Time for one cycle; sets the speed"));
  form->addRow(QStringLiteral("Period"), motion_period_);
  motion_phase_ = Spin("motion_phase", 0.0, 0.999, 0.05, 3, QString(), [this](double v) {
    EditObstacle(kMotionPhase, "Change phase", [v](sim::Obstacle& o) {
      if (o.motion) o.motion->phase = v;
    });
  });
  motion_phase_->setToolTip(QStringLiteral("Where the cycle starts, as a fraction of the period"));
  form->addRow(QStringLiteral("Phase"), motion_phase_);
  motion_waypoints_ = new QLabel;
  motion_waypoints_->setObjectName("motion_waypoints");
  motion_waypoints_->setWordWrap(true);
  form->addRow(QStringLiteral("Waypoints"), motion_waypoints_);
  add_waypoint_ = new QPushButton(QStringLiteral("Add waypoint"));
  add_waypoint_->setObjectName("add_waypoint");
  connect(add_waypoint_, &QPushButton::clicked, this, [this] {
    EditObstacle(kNone, "Add waypoint", [this](sim::Obstacle& o) {
      if (!o.motion || o.motion->waypoints_m.empty()) return;
      // one metre on along the last segment, kept inside the bounds
      auto& points = o.motion->waypoints_m;
      Eigen::Vector2d direction(1.0, 0.0);
      if (points.size() >= 2 && (points.back() - points[points.size() - 2]).norm() > 1e-9) {
        direction = (points.back() - points[points.size() - 2]).normalized();
      }
      const sim::Bounds& b = document_->spec().bounds;
      points.push_back((points.back() + direction).cwiseMax(b.min_m).cwiseMin(b.max_m));
    });
  });
  remove_waypoint_ = new QPushButton(QStringLiteral("Remove last"));
  remove_waypoint_->setObjectName("remove_waypoint");
  connect(remove_waypoint_, &QPushButton::clicked, this, [this] {
    EditObstacle(kNone, "Remove waypoint", [](sim::Obstacle& o) {
      if (o.motion && o.motion->waypoints_m.size() > 2) o.motion->waypoints_m.pop_back();
    });
  });
  waypoint_row_ = new QHBoxLayout;
  waypoint_row_->addWidget(add_waypoint_);
  waypoint_row_->addWidget(remove_waypoint_);
  form->addRow(QString(), waypoint_row_);
  motion_hint_ = new QLabel(
      QStringLiteral("In the editor: drag the yellow waypoints to shape the path; double-click "
                     "the path to add one, a waypoint to remove it."));
  motion_hint_->setObjectName("motion_hint");
  motion_hint_->setWordWrap(true);
  motion_hint_->setEnabled(false);
  form->addRow(motion_hint_);
  return page;
}

QWidget* PropertiesPanel::BuildRobotPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  robot_form_ = form;
  form->addRow(Heading(QStringLiteral("Robot start")));
  robot_fixed_ = new QCheckBox(QStringLiteral("Fixed start pose (else a random pose in a region)"));
  robot_fixed_->setObjectName("robot_fixed");
  connect(robot_fixed_, &QCheckBox::toggled, this, [this](bool fixed) {
    EditRobot(kNone, fixed ? "Set robot start pose" : "Set spawn region",
              [this, fixed](sim::RobotStart& s) {
                if (fixed == s.pose.has_value()) return;
                const Eigen::Vector2d centre = 0.5 * (s.region_min_m + s.region_max_m);
                if (fixed) {
                  s = PlacedRobotStart(s, centre, centre);
                } else {
                  // a 2 m x 2 m region around the pose, inside the bounds
                  const sim::Bounds& b = document_->spec().bounds;
                  const Eigen::Vector2d p(s.pose->x, s.pose->y);
                  s = PlacedRobotStart(s, (p - Eigen::Vector2d(1.0, 1.0)).cwiseMax(b.min_m),
                                       (p + Eigen::Vector2d(1.0, 1.0)).cwiseMin(b.max_m));
                }
              });
  });
  form->addRow(robot_fixed_);
  const auto L = kMaxCoordinate_m;
  robot_x_ = Spin("robot_x", -L, L, 0.05, 3, " m", [this](double v) {
    EditRobot(kRobotX, "Move robot start", [v](sim::RobotStart& s) {
      if (s.pose) s.pose->x = v;
    });
  });
  robot_y_ = Spin("robot_y", -L, L, 0.05, 3, " m", [this](double v) {
    EditRobot(kRobotY, "Move robot start", [v](sim::RobotStart& s) {
      if (s.pose) s.pose->y = v;
    });
  });
  auto* position_row = new QHBoxLayout;
  position_row->addWidget(robot_x_);
  position_row->addWidget(robot_y_);
  form->addRow(QStringLiteral("Position (x, y)"), position_row);
  robot_yaw_ = Spin("robot_yaw", -180.0, 180.0, 5.0, 1, QStringLiteral("°"), [this](double v) {
    EditRobot(kRobotYaw, "Rotate robot start", [v](sim::RobotStart& s) {
      if (s.pose) s.pose->theta = sim::WrapAngle(v / kRadToDeg);
    });
  });
  form->addRow(QStringLiteral("Yaw"), robot_yaw_);
  const auto region_edit = [this](auto mutate) {
    return [this, mutate](double v) {
      EditRobot(kRegion, "Resize spawn region", [&](sim::RobotStart& s) {
        sim::RobotStart changed = s;
        mutate(changed, v);
        if ((changed.region_min_m.array() < changed.region_max_m.array()).all()) s = changed;
      });
      Refresh();  // shows the value kept when min would pass max
    };
  };
  region_min_x_ = Spin("region_min_x", -L, L, 0.1, 2, " m",
                       region_edit([](sim::RobotStart& s, double v) { s.region_min_m.x() = v; }));
  region_min_y_ = Spin("region_min_y", -L, L, 0.1, 2, " m",
                       region_edit([](sim::RobotStart& s, double v) { s.region_min_m.y() = v; }));
  region_max_x_ = Spin("region_max_x", -L, L, 0.1, 2, " m",
                       region_edit([](sim::RobotStart& s, double v) { s.region_max_m.x() = v; }));
  region_max_y_ = Spin("region_max_y", -L, L, 0.1, 2, " m",
                       region_edit([](sim::RobotStart& s, double v) { s.region_max_m.y() = v; }));
  auto* min_row = new QHBoxLayout;
  min_row->addWidget(region_min_x_);
  min_row->addWidget(region_min_y_);
  auto* max_row = new QHBoxLayout;
  max_row->addWidget(region_max_x_);
  max_row->addWidget(region_max_y_);
  form->addRow(QStringLiteral("Region min (x, y)"), min_row);
  form->addRow(QStringLiteral("Region max (x, y)"), max_row);
  clearance_ = Spin("robot_clearance", 0.0, 5.0, 0.05, 2, " m", [this](double v) {
    EditRobot(kClearance, "Change clearance", [v](sim::RobotStart& s) { s.min_clearance_m = v; });
  });
  clearance_->setToolTip(QStringLiteral("Free space required around the robot beyond its radius"));
  form->addRow(QStringLiteral("Clearance"), clearance_);
  return page;
}

void PropertiesPanel::Refresh() {
  const std::vector<ItemRef> selected = scene_->SelectedRefs();
  current_.reset();
  if (selected.empty()) {
    pages_->setCurrentWidget(world_page_);
    LoadWorld();
    return;
  }
  if (selected.size() > 1) {
    int walls = 0, obstacles = 0;
    for (const ItemRef& ref : selected) (ref.kind == ItemKind::kWall ? walls : obstacles) += 1;
    multi_summary_->setText(
        QStringLiteral("%1 items selected (%2 walls, %3 others).\n\nDrag to move them together, "
                       "arrow keys to nudge, Delete to remove, Ctrl+C / Ctrl+V to copy.")
            .arg(selected.size())
            .arg(walls)
            .arg(obstacles));
    pages_->setCurrentWidget(multi_page_);
    return;
  }
  if (!document_->Contains(selected.front())) {
    pages_->setCurrentWidget(world_page_);
    LoadWorld();
    return;
  }
  current_ = selected.front();
  const ItemValue value = document_->Value(*current_);
  if (const auto* wall = std::get_if<sim::Wall>(&value)) {
    pages_->setCurrentWidget(wall_page_);
    LoadWall(*wall);
  } else if (const auto* obstacle = std::get_if<sim::Obstacle>(&value)) {
    pages_->setCurrentWidget(obstacle_page_);
    LoadObstacle(*obstacle);
  } else {
    pages_->setCurrentWidget(robot_page_);
    LoadRobot(std::get<sim::RobotStart>(value));
  }
}

void PropertiesPanel::LoadWorld() {
  const sim::WorldSpec& spec = document_->spec();
  if (!world_name_->hasFocus()) world_name_->setText(QString::fromStdString(spec.name));
  SetSpin(bounds_min_x_, spec.bounds.min_m.x());
  SetSpin(bounds_min_y_, spec.bounds.min_m.y());
  SetSpin(bounds_max_x_, spec.bounds.max_m.x());
  SetSpin(bounds_max_y_, spec.bounds.max_m.y());
  {
    const QSignalBlocker blocker(world_seed_);
    world_seed_->setValue(static_cast<int>(std::min<uint64_t>(spec.seed, INT32_MAX)));
  }
  const auto moving = std::count_if(spec.obstacles.begin(), spec.obstacles.end(),
                                    [](const sim::Obstacle& o) { return o.motion.has_value(); });
  world_summary_->setText(QStringLiteral("%1 walls, %2 obstacles (%3 moving); %4 m x %5 m")
                              .arg(spec.walls.size())
                              .arg(spec.obstacles.size())
                              .arg(moving)
                              .arg(spec.bounds.max_m.x() - spec.bounds.min_m.x())
                              .arg(spec.bounds.max_m.y() - spec.bounds.min_m.y()));
}

void PropertiesPanel::LoadWall(const sim::Wall& wall) {
  SetSpin(wall_start_x_, wall.start_m.x());
  SetSpin(wall_start_y_, wall.start_m.y());
  SetSpin(wall_end_x_, wall.end_m.x());
  SetSpin(wall_end_y_, wall.end_m.y());
  wall_length_->setText(QStringLiteral("%1 m").arg((wall.end_m - wall.start_m).norm(), 0, 'f', 3));
  SetSpin(wall_thickness_, wall.thickness_m);
  SetSpin(wall_height_, wall.height_m);
  SetSwatch(wall_color_, wall.color);
}

void PropertiesPanel::LoadObstacle(const sim::Obstacle& obstacle) {
  QFormLayout* form = obstacle_form_;
  if (!obstacle_name_->hasFocus()) obstacle_name_->setText(QString::fromStdString(obstacle.name));
  {
    const QSignalBlocker blocker(obstacle_kind_);
    obstacle_kind_->setCurrentIndex(obstacle_kind_->findData(static_cast<int>(obstacle.kind)));
  }
  const bool is_box = obstacle.shape.type == sim::ShapeType::kBox;
  const bool is_cylinder = obstacle.shape.type == sim::ShapeType::kCylinder;
  const bool is_mesh = obstacle.shape.type == sim::ShapeType::kMesh;
  {
    const QSignalBlocker blocker(obstacle_shape_);
    obstacle_shape_->setCurrentIndex(
        obstacle_shape_->findData(static_cast<int>(obstacle.shape.type)));
  }
  form->setRowVisible(obstacle_shape_, !is_mesh);
  form->setRowVisible(obstacle_mesh_, is_mesh);
  obstacle_mesh_->setText(QString::fromStdString(obstacle.shape.mesh_path));

  const bool moves = obstacle.motion.has_value();
  // a moving obstacle's position is its path's: edit the waypoints instead
  form->setRowVisible(obstacle_position_row_, !moves);
  SetSpin(obstacle_x_, obstacle.pose.x);
  SetSpin(obstacle_y_, obstacle.pose.y);
  SetSpin(obstacle_yaw_, obstacle.pose.theta * kRadToDeg);
  form->setRowVisible(obstacle_size_x_, is_box);
  form->setRowVisible(obstacle_size_y_, is_box);
  form->setRowVisible(obstacle_radius_, is_cylinder);
  SetSpin(obstacle_size_x_, obstacle.shape.box_size_m.x());
  SetSpin(obstacle_size_y_, obstacle.shape.box_size_m.y());
  SetSpin(obstacle_radius_, obstacle.shape.radius_m);
  SetSpin(obstacle_height_, is_box ? obstacle.shape.box_size_m.z() : obstacle.shape.height_m);
  SetSwatch(obstacle_color_, obstacle.color);

  {
    const QSignalBlocker blocker(obstacle_moves_);
    obstacle_moves_->setChecked(moves);
  }
  for (QWidget* field : std::initializer_list<QWidget*>{motion_mode_, motion_speed_, motion_period_,
                                                        motion_phase_, motion_waypoints_}) {
    form->setRowVisible(field, moves);
  }
  form->setRowVisible(waypoint_row_, moves);
  form->setRowVisible(motion_hint_, moves);
  if (moves) {
    const sim::Motion& motion = *obstacle.motion;
    {
      const QSignalBlocker blocker(motion_mode_);
      motion_mode_->setCurrentIndex(motion_mode_->findData(static_cast<int>(motion.mode)));
    }
    SetSpin(motion_speed_, motion.speed_mps);
    SetSpin(motion_period_, sim::MotionPeriod(motion));
    SetSpin(motion_phase_, motion.phase);
    QStringList points;
    for (const Eigen::Vector2d& p : motion.waypoints_m) {
      points << QStringLiteral("(%1, %2)").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
    }
    motion_waypoints_->setText(points.join(QStringLiteral(", ")));
    remove_waypoint_->setEnabled(motion.waypoints_m.size() > 2);
  }
}

void PropertiesPanel::LoadRobot(const sim::RobotStart& start) {
  const bool fixed = start.pose.has_value();
  {
    const QSignalBlocker blocker(robot_fixed_);
    robot_fixed_->setChecked(fixed);
  }
  for (QWidget* field : {robot_x_, robot_y_, robot_yaw_}) field->setEnabled(fixed);
  for (QWidget* field : {region_min_x_, region_min_y_, region_max_x_, region_max_y_}) {
    field->setEnabled(!fixed);
  }
  if (fixed) {
    SetSpin(robot_x_, start.pose->x);
    SetSpin(robot_y_, start.pose->y);
    SetSpin(robot_yaw_, start.pose->theta * kRadToDeg);
  }
  SetSpin(region_min_x_, start.region_min_m.x());
  SetSpin(region_min_y_, start.region_min_m.y());
  SetSpin(region_max_x_, start.region_max_m.x());
  SetSpin(region_max_y_, start.region_max_m.y());
  SetSpin(clearance_, start.min_clearance_m);
}

void PropertiesPanel::PickColor() {
  if (!current_) return;
  const ItemValue value = document_->Value(*current_);
  sim::Color initial;
  if (const auto* wall = std::get_if<sim::Wall>(&value)) initial = wall->color;
  if (const auto* obstacle = std::get_if<sim::Obstacle>(&value)) initial = obstacle->color;
  const QColor picked = QColorDialog::getColor(ToQColor(initial), this, QStringLiteral("Colour"));
  if (!picked.isValid()) return;
  const sim::Color color = FromQColor(picked);
  if (current_->kind == ItemKind::kWall) {
    EditWall(kNone, "Change colour", [color](sim::Wall& w) { w.color = color; });
  } else {
    EditObstacle(kNone, "Change colour", [color](sim::Obstacle& o) { o.color = color; });
  }
}

}  // namespace asl::app
