#include "app/gui/world_document.h"

#include <utility>

#include "common/assert.h"
#include "common/error.h"
#include "sim/world_io.h"

namespace asl::app {

WorldDocument::WorldDocument(QObject* parent) : QObject(parent), spec_(MakeNewWorld()) {
  qRegisterMetaType<ItemRef>();
  connect(&undo_stack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

QString WorldDocument::DisplayName() const {
  return spec_.name.empty() ? QStringLiteral("untitled") : QString::fromStdString(spec_.name);
}

sim::WorldSpec WorldDocument::MakeNewWorld() {
  sim::WorldSpec spec;
  spec.name = "untitled";
  spec.bounds = {.min_m = {-5.0, -5.0}, .max_m = {5.0, 5.0}};
  // four walls just inside the bounds, corners shared
  const double e = 4.9;
  const Eigen::Vector2d corners[4] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
  for (int i = 0; i < 4; ++i) {
    spec.walls.push_back({.start_m = corners[i],
                          .end_m = corners[(i + 1) % 4],
                          .thickness_m = 0.15,
                          .height_m = 2.0});
  }
  spec.robot_start.region_min_m = {-4.0, -4.0};
  spec.robot_start.region_max_m = {4.0, 4.0};
  return spec;
}

void WorldDocument::Reset(sim::WorldSpec spec, const QString& file_path) {
  spec_ = std::move(spec);
  undo_stack_.clear();
  undo_stack_.setClean();
  const bool path_changed = file_path != file_path_;
  file_path_ = file_path;
  emit worldReset();
  emit structureChanged();
  emit propertiesChanged();
  if (path_changed) emit filePathChanged(file_path_);
  emit modifiedChanged(false);
}

void WorldDocument::Load(const QString& path) {
  // read into a temporary first: a bad file must leave the open world untouched
  sim::WorldSpec loaded = sim::LoadWorld(path.toStdString());
  Reset(std::move(loaded), path);
}

void WorldDocument::SaveAs(const QString& path) {
  sim::SaveWorld(spec_, path.toStdString());
  if (path != file_path_) {
    file_path_ = path;
    emit filePathChanged(file_path_);
  }
  std::filesystem::path folder = std::filesystem::path(path.toStdString()).parent_path();
  spec_.source_dir = folder.empty() ? std::filesystem::path(".") : folder;
  undo_stack_.setClean();
}

bool WorldDocument::Contains(const ItemRef& ref) const {
  switch (ref.kind) {
    case ItemKind::kWall:
      return ref.index >= 0 && ref.index < static_cast<int>(spec_.walls.size());
    case ItemKind::kObstacle:
      return ref.index >= 0 && ref.index < static_cast<int>(spec_.obstacles.size());
    case ItemKind::kRobotStart:
      return ref.index == 0;
  }
  return false;
}

ItemValue WorldDocument::Value(const ItemRef& ref) const {
  ASL_ASSERT(Contains(ref));
  switch (ref.kind) {
    case ItemKind::kWall:
      return spec_.walls[ref.index];
    case ItemKind::kObstacle:
      return spec_.obstacles[ref.index];
    case ItemKind::kRobotStart:
      break;
  }
  return spec_.robot_start;
}

WorldProperties WorldDocument::Properties() const {
  return {.name = spec_.name, .bounds = spec_.bounds, .seed = spec_.seed};
}

void WorldDocument::SetValue(const ItemRef& ref, const ItemValue& value) {
  ASL_DEMAND(Contains(ref));
  switch (ref.kind) {
    case ItemKind::kWall:
      spec_.walls[ref.index] = std::get<sim::Wall>(value);
      break;
    case ItemKind::kObstacle:
      spec_.obstacles[ref.index] = std::get<sim::Obstacle>(value);
      break;
    case ItemKind::kRobotStart:
      spec_.robot_start = std::get<sim::RobotStart>(value);
      break;
  }
  emit itemChanged(ref);
}

void WorldDocument::Insert(const ItemRef& ref, const ItemValue& value) {
  switch (ref.kind) {
    case ItemKind::kWall:
      ASL_DEMAND(ref.index >= 0 && ref.index <= static_cast<int>(spec_.walls.size()));
      spec_.walls.insert(spec_.walls.begin() + ref.index, std::get<sim::Wall>(value));
      break;
    case ItemKind::kObstacle:
      ASL_DEMAND(ref.index >= 0 && ref.index <= static_cast<int>(spec_.obstacles.size()));
      spec_.obstacles.insert(spec_.obstacles.begin() + ref.index, std::get<sim::Obstacle>(value));
      break;
    case ItemKind::kRobotStart:
      ASL_DEMAND(!"the robot start cannot be inserted");
  }
  emit structureChanged();
}

void WorldDocument::Remove(const ItemRef& ref) {
  ASL_DEMAND(Contains(ref) && ref.kind != ItemKind::kRobotStart);
  if (ref.kind == ItemKind::kWall) {
    spec_.walls.erase(spec_.walls.begin() + ref.index);
  } else {
    spec_.obstacles.erase(spec_.obstacles.begin() + ref.index);
  }
  emit structureChanged();
}

void WorldDocument::SetProperties(const WorldProperties& properties) {
  spec_.name = properties.name;
  spec_.bounds = properties.bounds;
  spec_.seed = properties.seed;
  emit propertiesChanged();
}

}  // namespace asl::app
