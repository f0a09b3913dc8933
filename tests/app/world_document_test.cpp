// The editor's document and edit commands: add / move / undo / redo / save / load round trips,
// bad files, and the geometry of handle drags and placements.
#include "app/gui/world_document.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "app/gui/edit_commands.h"
#include "app/gui/scene_items.h"
#include "app/gui/world_scene.h"
#include "common/error.h"
#include "sim/world_io.h"

#include "test_support.h"

namespace asl::app {
namespace {

using testing::WorldPath;
using testing::WriteText;

sim::Obstacle Cabinet(double x, double y) {
  return std::get<sim::Obstacle>(MakePlacedItem(EditorTool::kCabinet, {x, y}, {x, y}));
}

const sim::Obstacle& ObstacleAt(const WorldDocument& document, int index) {
  return document.spec().obstacles.at(index);
}

}  // namespace

class WorldDocumentTest : public QObject {
  Q_OBJECT

 private slots:
  void newWorldIsValidAndUnmodified();
  void addMoveUndoRedoSaveLoadRoundTrip();
  void badFileChangesNothing();
  void removeAndUndoRestoresOrder();
  void steppedEditsMergeIntoOneUndoStep();
  void everyShippedWorldRoundTrips();
  void everyPlacedItemValidatesAndRoundTrips();
  void handleDragsResizeRotateAndMovePoints();
  void robotStartToolSetsPoseOrRegion();
};

void WorldDocumentTest::newWorldIsValidAndUnmodified() {
  WorldDocument document;
  QVERIFY(!document.IsModified());
  QCOMPARE(document.spec().walls.size(), size_t{4});
  sim::ValidateWorld(document.spec(), "new world");  // throws on a problem
  QCOMPARE(document.DisplayName(), QStringLiteral("untitled"));
}

void WorldDocumentTest::addMoveUndoRedoSaveLoadRoundTrip() {
  WorldDocument document;
  document.Load(WorldPath("simple"));
  const sim::WorldSpec original = document.spec();
  const size_t count = original.obstacles.size();
  QSignalSpy modified(&document, &WorldDocument::modifiedChanged);
  QSignalSpy structure(&document, &WorldDocument::structureChanged);
  QSignalSpy changed(&document, &WorldDocument::itemChanged);

  // add
  auto* add = new InsertItemsCommand(&document, {Cabinet(1.0, -1.0)}, "Add cabinet");
  document.undo_stack()->push(add);
  QCOMPARE(document.spec().obstacles.size(), count + 1);
  QCOMPARE(add->inserted().front(), (ItemRef{ItemKind::kObstacle, static_cast<int>(count)}));
  QVERIFY(document.IsModified());
  QCOMPARE(modified.count(), 1);
  QCOMPARE(modified.takeFirst().at(0).toBool(), true);
  QCOMPARE(structure.count(), 1);

  // move it
  const ItemRef ref{ItemKind::kObstacle, static_cast<int>(count)};
  const ItemValue before = document.Value(ref);
  const ItemValue after = Translated(before, {0.5, 1.25});
  document.undo_stack()->push(new ChangeItemsCommand(&document, {{ref, before, after}}, "Move"));
  QCOMPARE(changed.count(), 1);
  QCOMPARE(ObstacleAt(document, ref.index).pose.x, 1.5);
  QCOMPARE(ObstacleAt(document, ref.index).pose.y, 0.25);
  const sim::WorldSpec edited = document.spec();

  // undo both, back to the file's world
  document.undo_stack()->undo();
  QCOMPARE(ObstacleAt(document, ref.index).pose.x, 1.0);
  document.undo_stack()->undo();
  QVERIFY(document.spec() == original);
  QVERIFY(!document.IsModified());

  // redo both
  document.undo_stack()->redo();
  document.undo_stack()->redo();
  QVERIFY(document.spec() == edited);
  QVERIFY(document.IsModified());

  // save, then load into another document: the same world
  QTemporaryDir folder;
  const QString path = folder.filePath("edited.json");
  QSignalSpy path_changed(&document, &WorldDocument::filePathChanged);
  document.SaveAs(path);
  QVERIFY(!document.IsModified());
  QCOMPARE(path_changed.count(), 1);
  QCOMPARE(document.file_path(), path);
  WorldDocument reloaded;
  reloaded.Load(path);
  QVERIFY(reloaded.spec() == document.spec());
  QCOMPARE(reloaded.spec().obstacles.size(), count + 1);

  // an undo after the save is an edit again
  document.undo_stack()->undo();
  QVERIFY(document.IsModified());
}

void WorldDocumentTest::badFileChangesNothing() {
  WorldDocument document;
  document.Load(WorldPath("simple"));
  document.undo_stack()->push(new InsertItemsCommand(&document, {Cabinet(0.0, 0.0)}, "Add"));
  const sim::WorldSpec before = document.spec();
  const int history = document.undo_stack()->count();

  // simple.json with the first obstacle's width made negative
  QFile source(WorldPath("simple"));
  QVERIFY(source.open(QIODevice::ReadOnly));
  QByteArray text = source.readAll();
  const QByteArray good = "\"size\": [\n          0.8,";
  QVERIFY2(text.contains(good), "simple.json layout changed; update the test's edit");
  text.replace(text.indexOf(good), good.size(), "\"size\": [\n          -0.8,");
  QTemporaryDir folder;
  const QString bad = folder.filePath("bad.json");
  WriteText(bad, text);

  QSignalSpy structure(&document, &WorldDocument::structureChanged);
  QSignalSpy reset(&document, &WorldDocument::worldReset);
  try {
    document.Load(bad);
    QFAIL("a negative size must not load");
  } catch (const InputError& error) {
    const QString message = QString::fromStdString(error.what());
    QVERIFY2(message.contains("bad.json"), qPrintable(message));
    QVERIFY2(message.contains("obstacles[0].shape.size[0]"), qPrintable(message));
    QVERIFY2(message.contains("must be > 0"), qPrintable(message));
  }
  QVERIFY(document.spec() == before);
  QCOMPARE(document.undo_stack()->count(), history);
  QCOMPARE(document.file_path(), WorldPath("simple"));
  QVERIFY(document.IsModified());
  QCOMPARE(structure.count(), 0);
  QCOMPARE(reset.count(), 0);

  // not JSON at all, and a missing file: the same
  WriteText(bad, "{ \"version\": 1, ");
  QVERIFY_THROWS_EXCEPTION(InputError, document.Load(bad));
  QVERIFY_THROWS_EXCEPTION(InputError, document.Load(folder.filePath("missing.json")));
  QVERIFY(document.spec() == before);
}

void WorldDocumentTest::removeAndUndoRestoresOrder() {
  WorldDocument document;
  document.Load(WorldPath("complex"));
  const sim::WorldSpec original = document.spec();
  document.undo_stack()->push(new RemoveItemsCommand(
      &document, {{ItemKind::kObstacle, 4}, {ItemKind::kObstacle, 0}, {ItemKind::kWall, 1}},
      "Delete 3 items"));
  QCOMPARE(document.spec().obstacles.size(), original.obstacles.size() - 2);
  QCOMPARE(document.spec().walls.size(), original.walls.size() - 1);
  // the remaining ones keep their order
  QVERIFY(document.spec().obstacles[0] == original.obstacles[1]);
  QVERIFY(document.spec().obstacles[3] == original.obstacles[5]);
  document.undo_stack()->undo();
  QVERIFY(document.spec() == original);
  document.undo_stack()->redo();
  QCOMPARE(document.spec().obstacles.size(), original.obstacles.size() - 2);
}

void WorldDocumentTest::steppedEditsMergeIntoOneUndoStep() {
  WorldDocument document;
  document.Load(WorldPath("simple"));
  const ItemRef ref{ItemKind::kObstacle, 0};
  const sim::Obstacle start = ObstacleAt(document, 0);
  constexpr int kSizeKey = 7;
  for (int step = 1; step <= 5; ++step) {
    sim::Obstacle next = ObstacleAt(document, 0);
    const sim::Obstacle previous = next;
    next.shape.box_size_m.x() += 0.1;
    document.undo_stack()->push(
        new ChangeItemsCommand(&document, {{ref, previous, next}}, "Resize", kSizeKey));
  }
  QCOMPARE(document.undo_stack()->count(), 1);
  QVERIFY(std::abs(ObstacleAt(document, 0).shape.box_size_m.x() -
                   (start.shape.box_size_m.x() + 0.5)) < 1e-12);
  document.undo_stack()->undo();
  QVERIFY(ObstacleAt(document, 0) == start);

  // a different field does not merge
  document.undo_stack()->redo();
  sim::Obstacle rotated = ObstacleAt(document, 0);
  const sim::Obstacle previous = rotated;
  rotated.pose.theta = 0.5;
  document.undo_stack()->push(
      new ChangeItemsCommand(&document, {{ref, previous, rotated}}, "Rotate", kSizeKey + 1));
  QCOMPARE(document.undo_stack()->count(), 2);

  // stepping back to where a merged edit began leaves no step behind
  const sim::Obstacle turned = ObstacleAt(document, 0);
  sim::Obstacle back = turned;
  back.pose.theta = previous.pose.theta;
  document.undo_stack()->push(
      new ChangeItemsCommand(&document, {{ref, turned, back}}, "Rotate", kSizeKey + 1));
  QCOMPARE(document.undo_stack()->count(), 1);
}

void WorldDocumentTest::everyShippedWorldRoundTrips() {
  QTemporaryDir folder;
  for (const QString name : {"simple", "complex", "unknown"}) {
    WorldDocument document;
    document.Load(WorldPath(name));
    QVERIFY(!document.spec().obstacles.empty());
    const QString path = folder.filePath(name + ".json");
    document.SaveAs(path);
    WorldDocument reloaded;
    reloaded.Load(path);
    QVERIFY2(reloaded.spec() == document.spec(), qPrintable(name));
  }
}

void WorldDocumentTest::everyPlacedItemValidatesAndRoundTrips() {
  WorldDocument document;
  std::vector<ItemValue> values;
  for (const EditorTool tool : AllEditorTools()) {
    if (tool == EditorTool::kSelect || tool == EditorTool::kRobotStart) continue;
    values.push_back(MakePlacedItem(tool, {-2.0, -2.0}, {-2.0, -2.0}));  // a click
    values.push_back(MakePlacedItem(tool, {1.0, 1.0}, {2.5, 1.75}));     // a drag
  }
  document.undo_stack()->push(new InsertItemsCommand(&document, values, "Add all"));
  QCOMPARE(document.spec().walls.size(), size_t{4 + 2});
  QCOMPARE(document.spec().obstacles.size(), size_t{5 * 2});
  sim::ValidateWorld(document.spec(), "placed");

  // what was dragged has the dragged geometry
  const sim::Wall& wall = document.spec().walls[5];
  QVERIFY(wall.start_m == Eigen::Vector2d(1.0, 1.0) && wall.end_m == Eigen::Vector2d(2.5, 1.75));
  const sim::Obstacle& cabinet = document.spec().obstacles[1];
  QCOMPARE(cabinet.kind, sim::ObstacleKind::kCabinet);
  QCOMPARE(cabinet.pose.x, 1.75);
  QCOMPARE(cabinet.pose.y, 1.375);
  QCOMPARE(cabinet.shape.box_size_m.x(), 1.5);
  QCOMPARE(cabinet.shape.box_size_m.y(), 0.75);
  const sim::Obstacle& bin = document.spec().obstacles[3];
  QCOMPARE(bin.shape.type, sim::ShapeType::kCylinder);
  QVERIFY(std::abs(bin.shape.radius_m - std::hypot(1.5, 0.75)) < 1e-12);
  const sim::Obstacle& column = document.spec().obstacles[7];
  QCOMPARE(column.kind, sim::ObstacleKind::kColumn);
  QVERIFY(column.motion.has_value());
  QVERIFY(column.motion->waypoints_m.back() == Eigen::Vector2d(2.5, 1.75));

  QTemporaryDir folder;
  document.SaveAs(folder.filePath("placed.json"));
  WorldDocument reloaded;
  reloaded.Load(folder.filePath("placed.json"));
  QVERIFY(reloaded.spec() == document.spec());
}

void WorldDocumentTest::handleDragsResizeRotateAndMovePoints() {
  const HandleDragOptions snapping{.grid_step_m = 0.25, .rotation_step_rad = M_PI / 12.0};
  // a 0.8 x 0.45 cabinet at (1, 1), turned 90°: its local x is world y
  sim::Obstacle cabinet = Cabinet(1.0, 1.0);
  cabinet.pose.theta = M_PI / 2.0;
  const auto corner = [](const ItemValue& v) {
    for (const HandleSpec& h : HandlesOf(v)) {
      if (h.role == HandleRole::kBoxCorner) return h.p_W;
    }
    return Eigen::Vector2d(NAN, NAN);
  };
  // the corner sits at centre + R(90°) * (0.4, 0.225) = (1 - 0.225, 1 + 0.4)
  QVERIFY((corner(cabinet) - Eigen::Vector2d(0.775, 1.4)).norm() < 1e-12);
  // drag it to (1.6, 1.9): local (0.9, -0.6) -> size (1.8, 1.2) snapped to 0.25 -> (1.75, 1.25)
  const auto resized =
      std::get<sim::Obstacle>(DragHandle(cabinet, HandleRole::kBoxCorner, 0, {1.6, 1.9}, snapping));
  QCOMPARE(resized.shape.box_size_m.x(), 1.75);
  QCOMPARE(resized.shape.box_size_m.y(), 1.25);
  QCOMPARE(resized.pose.x, 1.0);  // symmetric about the centre
  QCOMPARE(resized.shape.box_size_m.z(), cabinet.shape.box_size_m.z());

  // rotate towards (2, 1.5): atan2(0.5, 1) = 26.6° -> 30° with 15° snapping
  const auto rotated =
      std::get<sim::Obstacle>(DragHandle(cabinet, HandleRole::kRotate, 0, {2.0, 1.5}, snapping));
  QVERIFY(std::abs(rotated.pose.theta - M_PI / 6.0) < 1e-12);
  const auto free_rotated =
      std::get<sim::Obstacle>(DragHandle(cabinet, HandleRole::kRotate, 0, {2.0, 1.5}, {}));
  QVERIFY(std::abs(free_rotated.pose.theta - std::atan2(0.5, 1.0)) < 1e-12);

  // a wall end snaps to the grid; it cannot collapse onto the other end
  sim::Wall wall = std::get<sim::Wall>(MakePlacedItem(EditorTool::kWall, {0.0, 0.0}, {2.0, 0.0}));
  const auto moved_end =
      std::get<sim::Wall>(DragHandle(wall, HandleRole::kWallEnd, 0, {2.1, 0.96}, snapping));
  QVERIFY(moved_end.end_m == Eigen::Vector2d(2.0, 1.0));
  const auto collapsed =
      std::get<sim::Wall>(DragHandle(wall, HandleRole::kWallEnd, 0, {0.01, 0.0}, snapping));
  QVERIFY(collapsed.end_m == wall.end_m);

  // a waypoint of a moving column
  const auto column =
      std::get<sim::Obstacle>(MakePlacedItem(EditorTool::kColumn, {-1.0, 0.0}, {1.0, 0.0}));
  const auto reshaped =
      std::get<sim::Obstacle>(DragHandle(column, HandleRole::kWaypoint, 1, {1.13, 2.07}, snapping));
  QVERIFY(reshaped.motion->waypoints_m[1] == Eigen::Vector2d(1.25, 2.0));
  QVERIFY(reshaped.motion->waypoints_m[0] == column.motion->waypoints_m[0]);
  // moving it moves its path, not its (unused) pose
  const auto shifted = std::get<sim::Obstacle>(Translated(column, {0.5, 0.5}));
  QVERIFY(shifted.motion->waypoints_m[0] == Eigen::Vector2d(-0.5, 0.5));
  QCOMPARE(shifted.pose.x, 0.0);

  // the spawn region's corners cannot cross
  sim::RobotStart start;
  start.region_min_m = {-1.0, -1.0};
  start.region_max_m = {1.0, 1.0};
  const auto region = std::get<sim::RobotStart>(
      DragHandle(start, HandleRole::kRegionMin, 0, {3.0, -2.0}, snapping));
  QVERIFY(region.region_min_m.x() < region.region_max_m.x());
  QCOMPARE(region.region_min_m.y(), -2.0);
}

void WorldDocumentTest::robotStartToolSetsPoseOrRegion() {
  sim::RobotStart start;
  start.region_min_m = {-3.0, -3.0};
  start.region_max_m = {3.0, 3.0};
  const sim::RobotStart fixed = PlacedRobotStart(start, {1.0, 2.0}, {1.0, 2.0});
  QVERIFY(fixed.pose.has_value());
  QCOMPARE(fixed.pose->x, 1.0);
  QCOMPARE(fixed.pose->y, 2.0);
  // the file keeps no region beside a pose, so the value does not either
  QVERIFY(fixed.region_min_m == sim::RobotStart{}.region_min_m);
  const sim::RobotStart region = PlacedRobotStart(fixed, {2.0, 1.0}, {-1.0, 3.0});
  QVERIFY(!region.pose.has_value());
  QVERIFY(region.region_min_m == Eigen::Vector2d(-1.0, 1.0));
  QVERIFY(region.region_max_m == Eigen::Vector2d(2.0, 3.0));

  WorldDocument document;
  const ItemRef ref{ItemKind::kRobotStart, 0};
  document.undo_stack()->push(
      new ChangeItemsCommand(&document, {{ref, document.spec().robot_start, fixed}}, "Pose"));
  QTemporaryDir folder;
  document.SaveAs(folder.filePath("pose.json"));
  WorldDocument reloaded;
  reloaded.Load(folder.filePath("pose.json"));
  QVERIFY(reloaded.spec() == document.spec());
}

}  // namespace asl::app

QTEST_MAIN(asl::app::WorldDocumentTest)
#include "world_document_test.moc"
