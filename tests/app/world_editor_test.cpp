// The world editor driven like a user drives it: mouse presses, drags and keys on the view's
// viewport, checked against the document's values.
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "app/gui/scene_geometry.h"
#include "app/gui/world_document.h"
#include "app/gui/world_scene.h"
#include "app/gui/world_view.h"

#include "test_support.h"

namespace asl::app {

class WorldEditorTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void placeCabinetByDragAndUndo();
  void clickPlacesDefaultBin();
  void dragMovesWithGridSnapping();
  void ctrlClickMultiSelectMovesTogether();
  void rubberBandSelectsAndDeleteRemoves();
  void copyPasteShiftsAndSelectsCopies();
  void cornerHandleResizesAndRotateHandleSnaps();
  void waypointHandleReshapesPath();
  void doubleClickAddsAndRemovesWaypoints();
  void robotStartToolClickAndDrag();
  void escapeCancelsPlacement();
  void arrowKeysNudgeSelection();

 private:
  QPoint At(double x_m, double y_m) const;
  void Drag(const QPoint& from, const QPoint& to, Qt::KeyboardModifiers modifiers = {});
  const sim::WorldSpec& spec() const { return document_->spec(); }

  WorldDocument* document_ = nullptr;
  WorldScene* scene_ = nullptr;
  WorldView* view_ = nullptr;
};

void WorldEditorTest::init() {
  document_ = new WorldDocument;
  document_->Load(testing::WorldPath("simple"));
  scene_ = new WorldScene(document_);
  view_ = new WorldView(scene_);
  view_->resize(800, 800);
  view_->show();
  QVERIFY(QTest::qWaitForWindowExposed(view_));
  view_->FitWorld();
}

void WorldEditorTest::cleanup() {
  delete view_;
  delete scene_;
  delete document_;
}

QPoint WorldEditorTest::At(double x_m, double y_m) const {
  return view_->mapFromScene(ToScene(x_m, y_m));
}

void WorldEditorTest::Drag(const QPoint& from, const QPoint& to, Qt::KeyboardModifiers modifiers) {
  QWidget* viewport = view_->viewport();
  QTest::mousePress(viewport, Qt::LeftButton, modifiers, from);
  // several steps, as a hand would move
  for (int i = 1; i <= 4; ++i) QTest::mouseMove(viewport, from + (to - from) * i / 4);
  QTest::mouseRelease(viewport, Qt::LeftButton, modifiers, to);
}

void WorldEditorTest::placeCabinetByDragAndUndo() {
  // grid 0.25 m and ~70 px/m: a pixel is far less than half a grid step, so points snap exactly
  QVERIFY(view_->pixels_per_m() > 40.0);
  const size_t count = spec().obstacles.size();
  QSignalSpy selection(scene_, &WorldScene::selectedRefsChanged);
  scene_->SetTool(EditorTool::kCabinet);
  Drag(At(0.02, -0.51), At(1.49, 0.26));
  QCOMPARE(spec().obstacles.size(), count + 1);
  const sim::Obstacle& cabinet = spec().obstacles.back();
  QCOMPARE(cabinet.kind, sim::ObstacleKind::kCabinet);
  // snapped corners (0, -0.5) and (1.5, 0.25)
  QCOMPARE(cabinet.pose.x, 0.75);
  QCOMPARE(cabinet.pose.y, -0.125);
  QCOMPARE(cabinet.shape.box_size_m.x(), 1.5);
  QCOMPARE(cabinet.shape.box_size_m.y(), 0.75);
  QCOMPARE(cabinet.name, std::string("cabinet 3"));  // simple.json has cabinets 1 and 2
  QCOMPARE(scene_->SelectedRefs(),
           (std::vector<ItemRef>{{ItemKind::kObstacle, static_cast<int>(count)}}));
  QVERIFY(selection.count() >= 1);
  QCOMPARE(document_->undo_stack()->count(), 1);
  QCOMPARE(document_->undo_stack()->text(0), QStringLiteral("Add cabinet"));
  // the scene mirrors the document
  QVERIFY(scene_->ItemFor({ItemKind::kObstacle, static_cast<int>(count)}) != nullptr);

  document_->undo_stack()->undo();
  QCOMPARE(spec().obstacles.size(), count);
  QVERIFY(scene_->ItemFor({ItemKind::kObstacle, static_cast<int>(count)}) == nullptr);
  document_->undo_stack()->redo();
  QCOMPARE(spec().obstacles.back().pose.x, 0.75);
}

void WorldEditorTest::clickPlacesDefaultBin() {
  scene_->SetTool(EditorTool::kBin);
  QTest::mouseClick(view_->viewport(), Qt::LeftButton, {}, At(-0.49, 1.01));
  const sim::Obstacle& bin = spec().obstacles.back();
  QCOMPARE(bin.kind, sim::ObstacleKind::kBin);
  QCOMPARE(bin.shape.type, sim::ShapeType::kCylinder);
  QCOMPARE(bin.shape.radius_m, 0.25);
  QCOMPARE(bin.pose.x, -0.5);
  QCOMPARE(bin.pose.y, 1.0);
  QVERIFY(bin.color == sim::DefaultColor(sim::ObstacleKind::kBin));
}

void WorldEditorTest::dragMovesWithGridSnapping() {
  // "box 1" of simple.json stands at (-1.8, -2.2): off the 0.25 m grid
  const int index = 3;
  QCOMPARE(spec().obstacles[index].name, std::string("box 1"));
  const QPoint centre = At(-1.8, -2.2);
  QTest::mouseClick(view_->viewport(), Qt::LeftButton, {}, centre);
  QCOMPARE(scene_->SelectedRefs(), (std::vector<ItemRef>{{ItemKind::kObstacle, index}}));
  // drag by about (+1.0, +0.6): the centre lands on the grid point nearest (-0.8, -1.6)
  Drag(centre, At(-0.8, -1.6));
  QCOMPARE(spec().obstacles[index].pose.x, -0.75);
  QCOMPARE(spec().obstacles[index].pose.y, -1.5);
  QCOMPARE(spec().obstacles[index].pose.theta, 0.4);  // a move does not turn it
  QCOMPARE(document_->undo_stack()->count(), 1);
  QCOMPARE(document_->undo_stack()->text(0), QStringLiteral("Move 1 item"));
  document_->undo_stack()->undo();
  QCOMPARE(spec().obstacles[index].pose.x, -1.8);

  // without snapping the move follows the mouse to within a pixel
  EditorOptions options = scene_->options();
  options.snap_to_grid = false;
  scene_->SetOptions(options);
  Drag(At(-1.8, -2.2), At(-0.8, -1.6));
  const double pixel_m = 1.0 / view_->pixels_per_m();
  QVERIFY(std::abs(spec().obstacles[index].pose.x - -0.8) < 1.5 * pixel_m);
  QVERIFY(std::abs(spec().obstacles[index].pose.y - -1.6) < 1.5 * pixel_m);
}

void WorldEditorTest::ctrlClickMultiSelectMovesTogether() {
  // "bin 1" at (1.5, 2.2) and "cabinet 1" at (-2.5, 2.8)
  QTest::mouseClick(view_->viewport(), Qt::LeftButton, {}, At(1.5, 2.2));
  QTest::mouseClick(view_->viewport(), Qt::LeftButton, Qt::ControlModifier, At(-2.5, 2.8));
  const std::vector<ItemRef> both{{ItemKind::kObstacle, 0}, {ItemKind::kObstacle, 2}};
  QCOMPARE(scene_->SelectedRefs(), both);
  QVERIFY(scene_->Handles().empty());  // handles only for a single element
  const sim::Obstacle cabinet = spec().obstacles[0];
  const sim::Obstacle bin = spec().obstacles[2];
  // drag the bin by (-1, -1) (already on the grid: it snaps to a grid point one step away)
  Drag(At(1.5, 2.2), At(0.5, 1.2));
  QCOMPARE(spec().obstacles[2].pose.x, 0.5);
  QCOMPARE(spec().obstacles[2].pose.y, 1.25);  // 2.2 - 1 = 1.2 -> 1.25 on the grid
  // the cabinet moved by the same delta
  QVERIFY(std::abs(spec().obstacles[0].pose.x - (cabinet.pose.x - 1.0)) < 1e-12);
  QVERIFY(std::abs(spec().obstacles[0].pose.y - (cabinet.pose.y + (1.25 - bin.pose.y))) < 1e-12);
  QCOMPARE(document_->undo_stack()->text(document_->undo_stack()->count() - 1),
           QStringLiteral("Move 2 items"));
  document_->undo_stack()->undo();
  QVERIFY(spec().obstacles[0] == cabinet && spec().obstacles[2] == bin);
}

void WorldEditorTest::rubberBandSelectsAndDeleteRemoves() {
  // a band from empty floor around "bin 1" (1.5, 2.2) and "cabinet 1" (-2.5, 2.8), above y = 1.8
  Drag(At(-3.3, 3.5), At(2.2, 1.8));
  const std::vector<ItemRef> both{{ItemKind::kObstacle, 0}, {ItemKind::kObstacle, 2}};
  QCOMPARE(scene_->SelectedRefs(), both);
  const sim::WorldSpec before = spec();
  scene_->DeleteSelection();
  QCOMPARE(spec().obstacles.size(), before.obstacles.size() - 2);
  QCOMPARE(spec().obstacles[0].name, std::string("cabinet 2"));
  document_->undo_stack()->undo();
  QVERIFY(spec() == before);
}

void WorldEditorTest::copyPasteShiftsAndSelectsCopies() {
  const size_t count = spec().obstacles.size();
  scene_->SelectRefs({{ItemKind::kObstacle, 2}, {ItemKind::kWall, 0}});
  QSignalSpy clipboard(scene_, &WorldScene::clipboardChanged);
  QVERIFY(!scene_->CanPaste());
  scene_->CopySelection();
  QCOMPARE(clipboard.count(), 1);
  QVERIFY(scene_->CanPaste());
  scene_->Paste();
  scene_->Paste();
  QCOMPARE(spec().obstacles.size(), count + 2);
  QCOMPARE(spec().walls.size(), size_t{6});
  const sim::Obstacle& original = spec().obstacles[2];
  const sim::Obstacle& second = spec().obstacles.back();
  // each paste shifts by one more offset: +0.5 m in x, -0.5 m in y
  QVERIFY(std::abs(second.pose.x - (original.pose.x + 1.0)) < 1e-12);
  QVERIFY(std::abs(second.pose.y - (original.pose.y - 1.0)) < 1e-12);
  QVERIFY(
      (spec().walls.back().start_m - spec().walls[0].start_m - Eigen::Vector2d(1.0, -1.0)).norm() <
      1e-12);
  // the last paste is selected
  QCOMPARE(scene_->SelectedRefs(),
           (std::vector<ItemRef>{{ItemKind::kWall, 5},
                                 {ItemKind::kObstacle, static_cast<int>(count + 1)}}));
  QCOMPARE(document_->undo_stack()->count(), 2);
  document_->undo_stack()->undo();
  document_->undo_stack()->undo();
  QCOMPARE(spec().obstacles.size(), count);
}

void WorldEditorTest::cornerHandleResizesAndRotateHandleSnaps() {
  // "cabinet 1": 0.8 x 0.45 at (-2.5, 2.8), yaw 0
  scene_->SelectRefs({{ItemKind::kObstacle, 0}});
  std::vector<HandleItem*> handles = scene_->Handles();
  QCOMPARE(handles.size(), size_t{2});
  HandleItem* corner = handles[0]->role() == HandleRole::kBoxCorner ? handles[0] : handles[1];
  QCOMPARE(corner->role(), HandleRole::kBoxCorner);
  const Eigen::Vector2d corner_W = ToWorld(corner->pos());
  QVERIFY((corner_W - Eigen::Vector2d(-2.1, 3.025)).norm() < 1e-9);
  // drag the corner out to (-1.9, 3.3): half-extents (0.6, 0.5) -> size (1.2, 1.0) on the grid
  Drag(At(-2.1, 3.025), At(-1.9, 3.3));
  QCOMPARE(spec().obstacles[0].shape.box_size_m.x(), 1.25);  // 1.2 snapped to 0.25
  QCOMPARE(spec().obstacles[0].shape.box_size_m.y(), 1.0);
  QCOMPARE(spec().obstacles[0].pose.x, -2.5);
  QCOMPARE(document_->undo_stack()->text(0), QStringLiteral("Resize"));
  QCOMPARE(scene_->SelectedRefs(), (std::vector<ItemRef>{{ItemKind::kObstacle, 0}}));

  // the rotate handle sits in front along the heading; drag it to 50° -> 45°
  HandleItem* rotate = nullptr;
  for (HandleItem* handle : scene_->Handles()) {
    if (handle->role() == HandleRole::kRotate) rotate = handle;
  }
  QVERIFY(rotate != nullptr);
  const Eigen::Vector2d rotate_W = ToWorld(rotate->pos());
  const double reach = (rotate_W - Eigen::Vector2d(-2.5, 2.8)).norm();
  const double angle = 50.0 * M_PI / 180.0;
  Drag(view_->mapFromScene(rotate->pos()),
       At(-2.5 + reach * std::cos(angle), 2.8 + reach * std::sin(angle)));
  QVERIFY(std::abs(spec().obstacles[0].pose.theta - M_PI / 4.0) < 1e-12);
  QCOMPARE(document_->undo_stack()->count(), 2);
}

void WorldEditorTest::waypointHandleReshapesPath() {
  scene_->SetTool(EditorTool::kColumn);
  Drag(At(-1.0, -1.0), At(1.0, -1.0));
  const int index = static_cast<int>(spec().obstacles.size()) - 1;
  QVERIFY(spec().obstacles[index].motion.has_value());
  scene_->SetTool(EditorTool::kSelect);
  scene_->SelectRefs({{ItemKind::kObstacle, index}});
  HandleItem* last = nullptr;
  for (HandleItem* handle : scene_->Handles()) {
    if (handle->role() == HandleRole::kWaypoint && handle->index() == 1) last = handle;
  }
  QVERIFY(last != nullptr);
  Drag(At(1.0, -1.0), At(1.5, 0.02));
  const sim::Motion& motion = *spec().obstacles[index].motion;
  QVERIFY(motion.waypoints_m[1] == Eigen::Vector2d(1.5, 0.0));
  QVERIFY(motion.waypoints_m[0] == Eigen::Vector2d(-1.0, -1.0));
  QCOMPARE(document_->undo_stack()->text(document_->undo_stack()->count() - 1),
           QStringLiteral("Move waypoint 2"));
}

void WorldEditorTest::doubleClickAddsAndRemovesWaypoints() {
  scene_->SetTool(EditorTool::kPedestrian);
  Drag(At(-2.0, -1.0), At(2.0, -1.0));
  const int index = static_cast<int>(spec().obstacles.size()) - 1;
  scene_->SetTool(EditorTool::kSelect);
  // a click on the path selects its obstacle; a double-click there adds a waypoint
  QWidget* viewport = view_->viewport();
  QTest::mouseClick(viewport, Qt::LeftButton, {}, At(1.02, -1.0));
  QCOMPARE(scene_->SelectedRefs(), (std::vector<ItemRef>{{ItemKind::kObstacle, index}}));
  QTest::mouseDClick(viewport, Qt::LeftButton, {}, At(1.02, -1.0));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, At(1.02, -1.0));
  const auto points = [&] { return spec().obstacles[index].motion->waypoints_m; };
  QCOMPARE(points().size(), size_t{3});
  QVERIFY(points()[1] == Eigen::Vector2d(1.0, -1.0));  // snapped onto the grid
  QCOMPARE(document_->undo_stack()->text(document_->undo_stack()->count() - 1),
           QStringLiteral("Add waypoint 2"));
  // dragging the new waypoint bends the path
  Drag(At(1.0, -1.0), At(1.0, 0.5));
  QVERIFY(points()[1] == Eigen::Vector2d(1.0, 0.5));
  // a double-click on a waypoint removes it
  QTest::mouseDClick(viewport, Qt::LeftButton, {}, At(1.0, 0.5));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, At(1.0, 0.5));
  QCOMPARE(points().size(), size_t{2});
  QVERIFY(points()[1] == Eigen::Vector2d(2.0, -1.0));
  // but never below two
  QTest::mouseDClick(viewport, Qt::LeftButton, {}, At(2.0, -1.0));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, At(2.0, -1.0));
  QCOMPARE(points().size(), size_t{2});
}

void WorldEditorTest::robotStartToolClickAndDrag() {
  scene_->SetTool(EditorTool::kRobotStart);
  QTest::mouseClick(view_->viewport(), Qt::LeftButton, {}, At(0.51, -0.74));
  QVERIFY(spec().robot_start.pose.has_value());
  QCOMPARE(spec().robot_start.pose->x, 0.5);
  QCOMPARE(spec().robot_start.pose->y, -0.75);
  Drag(At(-2.0, -2.0), At(1.0, 0.5));
  QVERIFY(!spec().robot_start.pose.has_value());
  QVERIFY(spec().robot_start.region_min_m == Eigen::Vector2d(-2.0, -2.0));
  QVERIFY(spec().robot_start.region_max_m == Eigen::Vector2d(1.0, 0.5));
  QCOMPARE(document_->undo_stack()->count(), 2);
}

void WorldEditorTest::escapeCancelsPlacement() {
  const sim::WorldSpec before = spec();
  scene_->SetTool(EditorTool::kWall);
  QWidget* viewport = view_->viewport();
  QTest::mousePress(viewport, Qt::LeftButton, {}, At(0.0, 0.0));
  QTest::mouseMove(viewport, At(1.0, 1.0));
  QTest::keyClick(view_, Qt::Key_Escape);
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, At(1.0, 1.0));
  QVERIFY(spec() == before);
  QCOMPARE(document_->undo_stack()->count(), 0);
  // a second Escape returns to the select tool
  QSignalSpy tool(scene_, &WorldScene::toolChanged);
  QTest::keyClick(view_, Qt::Key_Escape);
  QCOMPARE(scene_->tool(), EditorTool::kSelect);
  QCOMPARE(tool.count(), 1);
}

void WorldEditorTest::arrowKeysNudgeSelection() {
  scene_->SelectRefs({{ItemKind::kObstacle, 2}});
  const double x = spec().obstacles[2].pose.x;
  view_->setFocus();
  QTest::keyClick(view_, Qt::Key_Right);
  QTest::keyClick(view_, Qt::Key_Right);
  QCOMPARE(spec().obstacles[2].pose.x, x + 0.5);
  QCOMPARE(document_->undo_stack()->count(), 2);
}

}  // namespace asl::app

QTEST_MAIN(asl::app::WorldEditorTest)
#include "world_editor_test.moc"
