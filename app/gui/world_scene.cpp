#include "app/gui/world_scene.h"

#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "app/gui/edit_commands.h"
#include "app/gui/scene_geometry.h"
#include "common/assert.h"

namespace asl::app {
namespace {

constexpr double kClickTolerance_m = 0.05;  // a placing drag shorter than this is a click
constexpr double kMinPlacedSize_m = 0.05;

bool IsClick(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return (to - from).norm() < kClickTolerance_m;
}

sim::Obstacle MakeObstacle(sim::ObstacleKind kind, sim::ShapeType type) {
  sim::Obstacle obstacle;
  obstacle.kind = kind;
  obstacle.shape.type = type;
  obstacle.color = sim::DefaultColor(kind);
  return obstacle;
}

// A box-shaped obstacle from a dragged rectangle, or of `default_size` at a click.
sim::Obstacle PlaceBox(sim::ObstacleKind kind, const Eigen::Vector3d& default_size,
                       const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  sim::Obstacle obstacle = MakeObstacle(kind, sim::ShapeType::kBox);
  obstacle.shape.box_size_m = default_size;
  Eigen::Vector2d centre = from;
  if (!IsClick(from, to)) {
    centre = 0.5 * (from + to);
    obstacle.shape.box_size_m.x() = std::max(kMinPlacedSize_m, std::abs(to.x() - from.x()));
    obstacle.shape.box_size_m.y() = std::max(kMinPlacedSize_m, std::abs(to.y() - from.y()));
  }
  obstacle.pose = {centre.x(), centre.y(), 0.0};
  return obstacle;
}

// A moving obstacle whose path is the dragged segment (2 m along x at a click).
sim::Obstacle PlaceMover(sim::Obstacle obstacle, double speed_mps, const Eigen::Vector2d& from,
                         const Eigen::Vector2d& to) {
  sim::Motion motion;
  motion.mode = sim::PathMode::kBackAndForth;
  motion.speed_mps = speed_mps;
  motion.waypoints_m = {from,
                        IsClick(from, to) ? Eigen::Vector2d(from + Eigen::Vector2d(2.0, 0.0)) : to};
  obstacle.motion = motion;
  // a moving obstacle's x, y are not stored: its path decides
  obstacle.pose = {0.0, 0.0, 0.0};
  return obstacle;
}

QString Plural(int count, const QString& singular) {
  return count == 1 ? QStringLiteral("1 %1").arg(singular)
                    : QStringLiteral("%1 %2s").arg(count).arg(singular);
}

}  // namespace

std::vector<EditorTool> AllEditorTools() {
  return {EditorTool::kSelect,     EditorTool::kWall,      EditorTool::kCabinet,
          EditorTool::kBin,        EditorTool::kBox,       EditorTool::kColumn,
          EditorTool::kPedestrian, EditorTool::kRobotStart};
}

QString ToolName(EditorTool tool) {
  switch (tool) {
    case EditorTool::kSelect:
      return QStringLiteral("Select");
    case EditorTool::kWall:
      return QStringLiteral("Wall");
    case EditorTool::kCabinet:
      return QStringLiteral("Cabinet");
    case EditorTool::kBin:
      return QStringLiteral("Bin");
    case EditorTool::kBox:
      return QStringLiteral("Box");
    case EditorTool::kColumn:
      return QStringLiteral("Moving column");
    case EditorTool::kPedestrian:
      return QStringLiteral("Pedestrian");
    case EditorTool::kRobotStart:
      return QStringLiteral("Robot start");
  }
  return {};
}

ItemValue MakePlacedItem(EditorTool tool, const Eigen::Vector2d& from_W,
                         const Eigen::Vector2d& to_W) {
  switch (tool) {
    case EditorTool::kWall: {
      sim::Wall wall;
      wall.start_m = from_W;
      wall.end_m =
          IsClick(from_W, to_W) ? Eigen::Vector2d(from_W + Eigen::Vector2d(1.0, 0.0)) : to_W;
      wall.thickness_m = 0.15;
      wall.height_m = 2.0;
      return wall;
    }
    case EditorTool::kCabinet:
      return PlaceBox(sim::ObstacleKind::kCabinet, {0.8, 0.45, 1.2}, from_W, to_W);
    case EditorTool::kBox:
      return PlaceBox(sim::ObstacleKind::kBox, {0.6, 0.6, 0.6}, from_W, to_W);
    case EditorTool::kBin: {
      sim::Obstacle bin = MakeObstacle(sim::ObstacleKind::kBin, sim::ShapeType::kCylinder);
      bin.shape.radius_m =
          IsClick(from_W, to_W) ? 0.25 : std::max(kMinPlacedSize_m, (to_W - from_W).norm());
      bin.shape.height_m = 0.6;
      bin.pose = {from_W.x(), from_W.y(), 0.0};
      return bin;
    }
    case EditorTool::kColumn: {
      sim::Obstacle column = MakeObstacle(sim::ObstacleKind::kColumn, sim::ShapeType::kBox);
      column.shape.box_size_m = {0.4, 0.4, 2.0};
      return PlaceMover(column, 0.3, from_W, to_W);
    }
    case EditorTool::kPedestrian: {
      sim::Obstacle person =
          MakeObstacle(sim::ObstacleKind::kPedestrian, sim::ShapeType::kCylinder);
      person.shape.radius_m = 0.25;
      person.shape.height_m = 1.7;
      return PlaceMover(person, 0.4, from_W, to_W);
    }
    case EditorTool::kSelect:
    case EditorTool::kRobotStart:
      break;
  }
  ASL_DEMAND(!"MakePlacedItem needs a placing tool");
  return {};
}

sim::RobotStart PlacedRobotStart(const sim::RobotStart& current, const Eigen::Vector2d& from_W,
                                 const Eigen::Vector2d& to_W) {
  sim::RobotStart start = current;
  if (IsClick(from_W, to_W)) {
    // a fixed pose; the file keeps no region beside it, so neither does the value
    const double theta = current.pose ? current.pose->theta : 0.0;
    start.pose = sim::Pose2{from_W.x(), from_W.y(), theta};
    start.region_min_m = sim::RobotStart{}.region_min_m;
    start.region_max_m = sim::RobotStart{}.region_max_m;
  } else {
    start.pose.reset();
    start.region_min_m = from_W.cwiseMin(to_W);
    start.region_max_m =
        from_W.cwiseMax(to_W).cwiseMax((start.region_min_m.array() + kMinPlacedSize_m).matrix());
  }
  return start;
}

WorldScene::WorldScene(WorldDocument* document, QObject* parent)
    : QGraphicsScene(parent), document_(document) {
  ASL_DEMAND(document_ != nullptr);
  qRegisterMetaType<EditorTool>();
  setItemIndexMethod(QGraphicsScene::NoIndex);  // few items, all edited often
  connect(document_, &WorldDocument::structureChanged, this, &WorldScene::Rebuild);
  connect(document_, &WorldDocument::itemChanged, this, &WorldScene::OnItemChanged);
  connect(document_, &WorldDocument::propertiesChanged, this, [this] {
    UpdateSceneRect();
    update();
  });
  connect(this, &QGraphicsScene::selectionChanged, this, &WorldScene::OnSelectionChanged);
  Rebuild();
  UpdateSceneRect();
}

WorldScene::~WorldScene() {
  // QGraphicsScene's destructor would emit selectionChanged into this half-destroyed object
  blockSignals(true);
  clear();
}

void WorldScene::SetOptions(const EditorOptions& options) {
  ASL_DEMAND(options.grid_step_m > 0.0 && options.rotation_step_deg >= 0.0);
  options_ = options;
  update();
}

void WorldScene::SetTool(EditorTool tool) {
  if (tool == tool_) return;
  if (drag_) {
    // a tool switch mid-gesture cancels it
    if (preview_ != nullptr) {
      delete preview_;
      preview_ = nullptr;
    }
    for (const auto& [ref, value] : drag_->originals) {
      if (ElementItem* item = ItemFor(ref)) item->SetValue(value);
    }
    drag_.reset();
  }
  tool_ = tool;
  if (tool_ != EditorTool::kSelect) clearSelection();
  UpdateHandles();
  emit toolChanged(tool_);
}

std::vector<ItemRef> WorldScene::SelectedRefs() const {
  std::vector<ItemRef> refs;
  for (QGraphicsItem* item : selectedItems()) {
    if (item->type() == ElementItem::kElementType) {
      const auto* element = static_cast<ElementItem*>(item);
      if (element->ref().index >= 0) refs.push_back(element->ref());
    }
  }
  std::sort(refs.begin(), refs.end());
  return refs;
}

void WorldScene::SelectRefs(const std::vector<ItemRef>& refs) {
  {
    const QSignalBlocker blocker(this);
    clearSelection();
    for (const ItemRef& ref : refs) {
      if (ElementItem* item = ItemFor(ref)) item->setSelected(true);
    }
  }
  OnSelectionChanged();
}

ElementItem* WorldScene::ItemFor(const ItemRef& ref) const {
  const auto it = items_.find(ref);
  return it == items_.end() ? nullptr : it->second;
}

std::vector<HandleItem*> WorldScene::Handles() const { return handles_; }

QRectF WorldScene::WorldRect() const {
  const sim::Bounds& bounds = document_->spec().bounds;
  return QRectF(ToScene(bounds.min_m), ToScene(bounds.max_m)).normalized();
}

void WorldScene::Rebuild() {
  rebuilding_ = true;
  drag_.reset();
  for (HandleItem* handle : handles_) delete handle;
  handles_.clear();
  for (auto& [ref, item] : items_) delete item;
  items_.clear();
  const sim::WorldSpec& spec = document_->spec();
  const auto add = [this](const ItemRef& ref, const ItemValue& value) {
    auto* item = new ElementItem(ref, value);
    addItem(item);
    items_[ref] = item;
  };
  for (size_t i = 0; i < spec.walls.size(); ++i) {
    add({ItemKind::kWall, static_cast<int>(i)}, spec.walls[i]);
  }
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    add({ItemKind::kObstacle, static_cast<int>(i)}, spec.obstacles[i]);
  }
  add({ItemKind::kRobotStart, 0}, spec.robot_start);
  rebuilding_ = false;
  OnSelectionChanged();
}

void WorldScene::OnItemChanged(const ItemRef& ref) {
  if (ElementItem* item = ItemFor(ref)) item->SetValue(document_->Value(ref));
  UpdateHandles();
}

void WorldScene::OnSelectionChanged() {
  if (rebuilding_) return;
  UpdateHandles();
  emit selectedRefsChanged();
}

void WorldScene::UpdateHandles() {
  for (HandleItem* handle : handles_) delete handle;
  handles_.clear();
  const std::vector<ItemRef> selected = SelectedRefs();
  if (tool_ != EditorTool::kSelect || selected.size() != 1) return;
  const ElementItem* item = ItemFor(selected.front());
  if (item == nullptr) return;
  for (const HandleSpec& spec : HandlesOf(item->value())) {
    auto* handle = new HandleItem(spec.role, spec.index, ToScene(spec.p_W));
    addItem(handle);
    handles_.push_back(handle);
  }
}

void WorldScene::UpdateSceneRect() {
  // room around the world to place things at its edge and to see the handles
  setSceneRect(WorldRect().adjusted(-2.0, -2.0, 2.0, 2.0));
}

void WorldScene::BeginMove(ElementItem* pressed, const Eigen::Vector2d& p_W) {
  Drag drag;
  drag.kind = Drag::Kind::kMove;
  drag.press_W = p_W;
  drag.anchor_W = AnchorOf(pressed->value());
  for (const ItemRef& ref : SelectedRefs()) drag.originals.emplace_back(ref, ItemFor(ref)->value());
  drag_ = drag;
}

void WorldScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_) {
    QGraphicsScene::mousePressEvent(event);
    return;
  }
  const Eigen::Vector2d p_W = ToWorld(event->scenePos());
  if (tool_ == EditorTool::kSelect) {
    // handles first: they sit on top and never change the selection
    for (QGraphicsItem* item :
         items(event->scenePos(), Qt::IntersectsItemShape, Qt::DescendingOrder,
               views().isEmpty() ? QTransform() : views().front()->viewportTransform())) {
      if (item->type() != ElementItem::kHandleType) continue;
      const auto* handle = static_cast<HandleItem*>(item);
      const ItemRef ref = SelectedRefs().front();
      Drag drag;
      drag.kind = Drag::Kind::kHandle;
      drag.press_W = p_W;
      drag.role = handle->role();
      drag.handle_index = handle->index();
      drag.originals.emplace_back(ref, ItemFor(ref)->value());
      drag_ = drag;
      event->accept();
      return;
    }
    QGraphicsScene::mousePressEvent(event);
    QGraphicsItem* top = itemAt(
        event->scenePos(), views().isEmpty() ? QTransform() : views().front()->viewportTransform());
    if (event->isAccepted() && top != nullptr && top->type() == ElementItem::kElementType &&
        top->isSelected()) {
      BeginMove(static_cast<ElementItem*>(top), p_W);
    }
    return;
  }
  // a placing tool
  Drag drag;
  drag.kind = Drag::Kind::kPlace;
  drag.press_W = SnapPoint(p_W, SnapStep());
  drag_ = drag;
  if (tool_ == EditorTool::kRobotStart) {
    if (ElementItem* robot = ItemFor({ItemKind::kRobotStart, 0})) robot->setVisible(false);
    preview_ = new ElementItem(
        {ItemKind::kRobotStart, -1},
        PlacedRobotStart(document_->spec().robot_start, drag.press_W, drag.press_W));
  } else {
    const ItemValue value = MakePlacedItem(tool_, drag.press_W, drag.press_W);
    const ItemKind kind =
        std::holds_alternative<sim::Wall>(value) ? ItemKind::kWall : ItemKind::kObstacle;
    preview_ = new ElementItem({kind, -1}, value);
  }
  addItem(preview_);
  event->accept();
}

void WorldScene::UpdatePlacePreview(const Eigen::Vector2d& p_W) {
  const Eigen::Vector2d to = SnapPoint(p_W, SnapStep());
  if (tool_ == EditorTool::kRobotStart) {
    preview_->SetValue(PlacedRobotStart(document_->spec().robot_start, drag_->press_W, to));
  } else {
    preview_->SetValue(MakePlacedItem(tool_, drag_->press_W, to));
  }
}

void WorldScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  if (!drag_) {
    QGraphicsScene::mouseMoveEvent(event);
    return;
  }
  const Eigen::Vector2d p_W = ToWorld(event->scenePos());
  switch (drag_->kind) {
    case Drag::Kind::kMove: {
      const Eigen::Vector2d raw = p_W - drag_->press_W;
      const Eigen::Vector2d delta = SnapPoint(drag_->anchor_W + raw, SnapStep()) - drag_->anchor_W;
      drag_->moved = delta.norm() > 1e-12;
      for (const auto& [ref, value] : drag_->originals) {
        ItemFor(ref)->SetValue(Translated(value, delta));
      }
      break;
    }
    case Drag::Kind::kHandle: {
      const auto& [ref, value] = drag_->originals.front();
      const HandleDragOptions options{
          .grid_step_m = SnapStep(),
          .rotation_step_rad =
              options_.snap_to_grid ? options_.rotation_step_deg * M_PI / 180.0 : 0.0};
      ItemFor(ref)->SetValue(DragHandle(value, drag_->role, drag_->handle_index, p_W, options));
      drag_->moved = true;
      // keep the handles on the previewed shape
      for (HandleItem* handle : handles_) delete handle;
      handles_.clear();
      for (const HandleSpec& spec : HandlesOf(ItemFor(ref)->value())) {
        auto* handle = new HandleItem(spec.role, spec.index, ToScene(spec.p_W));
        addItem(handle);
        handles_.push_back(handle);
      }
      break;
    }
    case Drag::Kind::kPlace:
      UpdatePlacePreview(p_W);
      break;
  }
  event->accept();
}

void WorldScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  if (drag_ && event->button() == Qt::LeftButton) {
    if (drag_->kind == Drag::Kind::kPlace) UpdatePlacePreview(ToWorld(event->scenePos()));
    FinishDrag();
  }
  // always: the pressed item ungrabs the mouse and settles click selection
  QGraphicsScene::mouseReleaseEvent(event);
}

void WorldScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
  const std::vector<ItemRef> selected = SelectedRefs();
  if (event->button() != Qt::LeftButton || tool_ != EditorTool::kSelect || drag_ ||
      selected.size() != 1 || selected.front().kind != ItemKind::kObstacle) {
    QGraphicsScene::mouseDoubleClickEvent(event);
    return;
  }
  const ItemRef ref = selected.front();
  const sim::Obstacle before = std::get<sim::Obstacle>(document_->Value(ref));
  if (!before.motion) {
    QGraphicsScene::mouseDoubleClickEvent(event);
    return;
  }
  const QTransform transform =
      views().isEmpty() ? QTransform() : views().front()->viewportTransform();
  sim::Obstacle after = before;
  auto& points = after.motion->waypoints_m;
  QString text;
  bool on_handle = false;
  // on a waypoint handle: remove that waypoint (a path keeps at least two)
  for (QGraphicsItem* item :
       items(event->scenePos(), Qt::IntersectsItemShape, Qt::DescendingOrder, transform)) {
    if (item->type() != ElementItem::kHandleType) continue;
    const auto* handle = static_cast<HandleItem*>(item);
    on_handle = true;
    if (handle->role() == HandleRole::kWaypoint && points.size() > 2) {
      points.erase(points.begin() + handle->index());
      text = QStringLiteral("Remove waypoint %1").arg(handle->index() + 1);
    }
    break;
  }
  // on the path: a new waypoint there
  if (!on_handle) {
    const double pixels_per_m = views().isEmpty() ? 100.0 : transform.m11();
    const auto insertion =
        WaypointInsertion(before, ToWorld(event->scenePos()), 8.0 / pixels_per_m);
    if (insertion) {
      points.insert(points.begin() + insertion->first, SnapPoint(insertion->second, SnapStep()));
      text = QStringLiteral("Add waypoint %1").arg(insertion->first + 1);
    }
  }
  if (text.isEmpty()) {
    QGraphicsScene::mouseDoubleClickEvent(event);
    return;
  }
  document_->undo_stack()->push(new ChangeItemsCommand(document_, {{ref, before, after}}, text));
  event->accept();
}

void WorldScene::FinishDrag() {
  const Drag drag = *drag_;
  drag_.reset();
  QUndoStack* stack = document_->undo_stack();
  switch (drag.kind) {
    case Drag::Kind::kMove:
    case Drag::Kind::kHandle: {
      std::vector<ItemChange> changes;
      for (const auto& [ref, before] : drag.originals) {
        const ItemValue after = ItemFor(ref)->value();
        if (after != before) changes.push_back({ref, before, after});
      }
      if (changes.empty()) return;
      QString text;
      if (drag.kind == Drag::Kind::kMove) {
        text = QStringLiteral("Move %1").arg(Plural(static_cast<int>(changes.size()), "item"));
      } else {
        switch (drag.role) {
          case HandleRole::kWallStart:
          case HandleRole::kWallEnd:
            text = QStringLiteral("Move wall end");
            break;
          case HandleRole::kBoxCorner:
          case HandleRole::kRadius:
            text = QStringLiteral("Resize");
            break;
          case HandleRole::kRotate:
            text = QStringLiteral("Rotate");
            break;
          case HandleRole::kWaypoint:
            text = QStringLiteral("Move waypoint %1").arg(drag.handle_index + 1);
            break;
          case HandleRole::kRegionMin:
          case HandleRole::kRegionMax:
            text = QStringLiteral("Resize spawn region");
            break;
        }
      }
      stack->push(new ChangeItemsCommand(document_, std::move(changes), text));
      return;
    }
    case Drag::Kind::kPlace: {
      const ItemValue value = preview_->value();
      delete preview_;
      preview_ = nullptr;
      if (tool_ == EditorTool::kRobotStart) {
        ElementItem* robot = ItemFor({ItemKind::kRobotStart, 0});
        robot->setVisible(true);
        const ItemValue before = document_->spec().robot_start;
        if (value != before) {
          const bool fixed = std::get<sim::RobotStart>(value).pose.has_value();
          stack->push(new ChangeItemsCommand(
              document_, {{{ItemKind::kRobotStart, 0}, before, value}},
              fixed ? QStringLiteral("Set robot start pose") : QStringLiteral("Set spawn region")));
        }
        return;
      }
      ItemValue named = value;
      if (auto* obstacle = std::get_if<sim::Obstacle>(&named)) {
        // "cabinet 3": one more than the highest number of that kind so far
        const std::string prefix = std::string(sim::ToString(obstacle->kind)) + " ";
        int highest = 0;
        for (const sim::Obstacle& other : document_->spec().obstacles) {
          if (other.name.rfind(prefix, 0) == 0) {
            highest = std::max(highest, std::atoi(other.name.c_str() + prefix.size()));
          }
        }
        obstacle->name = prefix + std::to_string(highest + 1);
      }
      auto* command = new InsertItemsCommand(
          document_, {named}, QStringLiteral("Add %1").arg(ToolName(tool_).toLower()));
      stack->push(command);
      SelectRefs(command->inserted());
      return;
    }
  }
}

void WorldScene::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    if (drag_) {
      // cancel the gesture: put previews back
      if (preview_ != nullptr) {
        delete preview_;
        preview_ = nullptr;
        if (ElementItem* robot = ItemFor({ItemKind::kRobotStart, 0})) robot->setVisible(true);
      }
      for (const auto& [ref, value] : drag_->originals) ItemFor(ref)->SetValue(value);
      drag_.reset();
      UpdateHandles();
    } else if (tool_ != EditorTool::kSelect) {
      SetTool(EditorTool::kSelect);
    } else {
      clearSelection();
    }
    event->accept();
    return;
  }
  const double step = options_.snap_to_grid ? options_.grid_step_m : 0.05;
  Eigen::Vector2d nudge = Eigen::Vector2d::Zero();
  switch (event->key()) {
    case Qt::Key_Left:
      nudge = {-step, 0.0};
      break;
    case Qt::Key_Right:
      nudge = {step, 0.0};
      break;
    case Qt::Key_Up:
      nudge = {0.0, step};
      break;
    case Qt::Key_Down:
      nudge = {0.0, -step};
      break;
    default:
      QGraphicsScene::keyPressEvent(event);
      return;
  }
  if (!drag_ && !SelectedRefs().empty()) {
    MoveSelection(nudge);
    event->accept();
    return;
  }
  QGraphicsScene::keyPressEvent(event);
}

void WorldScene::DeleteSelection() {
  std::vector<ItemRef> refs;
  for (const ItemRef& ref : SelectedRefs()) {
    if (ref.kind != ItemKind::kRobotStart) refs.push_back(ref);
  }
  if (refs.empty()) return;
  const int count = static_cast<int>(refs.size());
  document_->undo_stack()->push(new RemoveItemsCommand(
      document_, std::move(refs), QStringLiteral("Delete %1").arg(Plural(count, "item"))));
}

void WorldScene::CopySelection() {
  std::vector<ItemValue> values;
  for (const ItemRef& ref : SelectedRefs()) {
    if (ref.kind != ItemKind::kRobotStart) values.push_back(document_->Value(ref));
  }
  if (values.empty()) return;
  clipboard_ = std::move(values);
  paste_count_ = 0;
  emit clipboardChanged();
}

void WorldScene::Paste() {
  if (clipboard_.empty()) return;
  ++paste_count_;
  const double shift = options_.paste_offset_m * paste_count_;
  std::vector<ItemValue> values;
  for (const ItemValue& value : clipboard_) values.push_back(Translated(value, {shift, -shift}));
  const int count = static_cast<int>(values.size());
  auto* command = new InsertItemsCommand(document_, std::move(values),
                                         QStringLiteral("Paste %1").arg(Plural(count, "item")));
  document_->undo_stack()->push(command);
  SelectRefs(command->inserted());
}

void WorldScene::MoveSelection(const Eigen::Vector2d& delta_W) {
  std::vector<ItemChange> changes;
  for (const ItemRef& ref : SelectedRefs()) {
    const ItemValue before = document_->Value(ref);
    changes.push_back({ref, before, Translated(before, delta_W)});
  }
  if (changes.empty()) return;
  const int count = static_cast<int>(changes.size());
  document_->undo_stack()->push(new ChangeItemsCommand(
      document_, std::move(changes), QStringLiteral("Move %1").arg(Plural(count, "item"))));
}

void WorldScene::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, QColor(58, 60, 64));
  const QRectF world = WorldRect();
  const sim::Color floor = document_->spec().lighting.floor_color;
  // the floor, lightened so that dark obstacles (boxes are black) stand out
  QColor floor_color = ToQColor(floor);
  floor_color =
      QColor::fromRgbF(0.35f * floor_color.redF() + 0.65f, 0.35f * floor_color.greenF() + 0.65f,
                       0.35f * floor_color.blueF() + 0.65f);
  painter->fillRect(world, floor_color);

  const QRectF visible = rect.intersected(world);
  if (visible.isEmpty()) return;
  const double pixels_per_m = painter->worldTransform().m11();
  const auto draw_grid = [&](double step_m, const QColor& color) {
    if (step_m * pixels_per_m < 6.0) return;  // too dense to read
    QPen pen(color, 0.0);
    pen.setCosmetic(true);
    painter->setPen(pen);
    QVector<QLineF> lines;
    for (double x = std::ceil(visible.left() / step_m) * step_m; x <= visible.right();
         x += step_m) {
      lines.append(QLineF(x, visible.top(), x, visible.bottom()));
    }
    for (double y = std::ceil(visible.top() / step_m) * step_m; y <= visible.bottom();
         y += step_m) {
      lines.append(QLineF(visible.left(), y, visible.right(), y));
    }
    painter->drawLines(lines);
  };
  draw_grid(options_.grid_step_m, QColor(0, 0, 0, 22));
  draw_grid(1.0, QColor(0, 0, 0, 50));

  // the world frame's axes at the origin: x red, y green (REP-103 colours)
  QPen axis(QColor(200, 40, 40), 2.0);
  axis.setCosmetic(true);
  painter->setPen(axis);
  painter->drawLine(ToScene(0.0, 0.0), ToScene(0.5, 0.0));
  axis.setColor(QColor(40, 160, 40));
  painter->setPen(axis);
  painter->drawLine(ToScene(0.0, 0.0), ToScene(0.0, 0.5));

  QPen border(QColor(30, 30, 30), 1.5);
  border.setCosmetic(true);
  painter->setPen(border);
  painter->setBrush(Qt::NoBrush);
  painter->drawRect(world);
}

}  // namespace asl::app
