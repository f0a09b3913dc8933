#include "sim/world_io.h"

#include <filesystem>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::filesystem::path kWorldsDir = std::filesystem::path(ASL_SOURCE_DIR) / "assets/worlds";

// A small valid world; each bad-file test breaks one field of it.
nlohmann::json ValidWorldJson() {
  return nlohmann::json::parse(R"({
    "version": 1, "name": "t", "seed": 4,
    "bounds": {"min": [-3, -3], "max": [3, 3]},
    "walls": [{"start": [-2, -2], "end": [2, -2], "thickness": 0.1, "height": 1.0}],
    "obstacles": [
      {"kind": "cabinet", "shape": {"type": "box", "size": [0.8, 0.4, 1.2]},
       "pose": {"x": 1, "y": 1, "yaw": 0.5}},
      {"kind": "bin", "shape": {"type": "cylinder", "radius": 0.25, "height": 0.6},
       "pose": {"x": -1, "y": 1}, "color": "#1030e0"},
      {"kind": "column", "shape": {"type": "box", "size": [0.4, 0.4, 2]}, "yaw": 0,
       "motion": {"mode": "back_and_forth", "waypoints": [[0, -1], [2, -1]], "period": 8,
                  "phase": 0.25}}
    ],
    "robot_start": {"region": {"min": [-1, -1], "max": [1, 0]}, "min_clearance": 0.3}
  })");
}

WorldSpec Parse(const nlohmann::json& json) { return ParseWorld(json.dump(), "t.json"); }

TEST(WorldIoTest, ParsesEveryField) {
  const WorldSpec spec = Parse(ValidWorldJson());
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.seed, 4u);
  ASSERT_EQ(spec.walls.size(), 1u);
  ASSERT_EQ(spec.obstacles.size(), 3u);
  EXPECT_EQ(spec.obstacles[0].kind, ObstacleKind::kCabinet);
  EXPECT_DOUBLE_EQ(spec.obstacles[0].pose.theta, 0.5);
  EXPECT_EQ(spec.obstacles[0].color, DefaultColor(ObstacleKind::kCabinet));
  EXPECT_NEAR(spec.obstacles[1].color.b, 0xe0 / 255.0, 1e-6);
  ASSERT_TRUE(spec.obstacles[2].motion.has_value());
  // a 2 m back-and-forth path with period 8 s runs at 4 m / 8 s
  EXPECT_NEAR(spec.obstacles[2].motion->speed_mps, 0.5, 1e-12);
  EXPECT_NEAR(MotionPeriod(*spec.obstacles[2].motion), 8.0, 1e-12);
  EXPECT_FALSE(spec.robot_start.pose.has_value());
}

TEST(WorldIoTest, MovingObstacleFollowsItsPath) {
  const WorldSpec spec = Parse(ValidWorldJson());
  const Obstacle& column = spec.obstacles[2];
  // phase 0.25 of 8 s: starts half way out, at (1, -1); the far end (2, -1) is at cycle 0.5
  EXPECT_NEAR(ObstaclePoseAt(column, 0.0).x, 1.0, 1e-9);
  EXPECT_NEAR(ObstaclePoseAt(column, 2.0).x, 2.0, 1e-9);            // cycle 0.5: far end
  EXPECT_NEAR(ObstaclePoseAt(column, 4.0).x, 1.0, 1e-9);            // cycle 0.75: half way back
  EXPECT_NEAR(ObstaclePoseAt(column, 6.0).x, 0.0, 1e-9);            // cycle 0: the start
  EXPECT_NEAR(ObstaclePoseAt(column, 6.0 + 8.0 * 3).x, 0.0, 1e-9);  // periodic
  EXPECT_NEAR(ObstaclePoseAt(column, 3.0).y, -1.0, 1e-12);
}

TEST(WorldIoTest, LoopPathIsClosed) {
  Obstacle obstacle;
  obstacle.motion = Motion{
      .mode = PathMode::kLoop, .waypoints_m = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, .speed_mps = 1.0};
  EXPECT_NEAR(MotionPeriod(*obstacle.motion), 4.0, 1e-12);
  const Pose2 p = ObstaclePoseAt(obstacle, 3.5);  // on the closing edge (0,1) -> (0,0)
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 0.5, 1e-12);
}

TEST(WorldIoTest, SaveThenLoadIsExact) {
  const auto folder = std::filesystem::temp_directory_path() / "asl_world_io_test";
  std::filesystem::create_directories(folder);
  for (const char* name : {"simple.json", "simple_moving.json", "complex.json", "unknown.json"}) {
    const WorldSpec first = LoadWorld(kWorldsDir / name);
    SaveWorld(first, folder / name);
    const WorldSpec second = LoadWorld(folder / name);
    EXPECT_EQ(first, second) << name;
    SaveWorld(second, folder / "again.json");
    EXPECT_EQ(ReadFile(folder / name), ReadFile(folder / "again.json")) << name;
  }
  std::filesystem::remove_all(folder);
}

struct BadWorldCase {
  std::string label;
  std::function<void(nlohmann::json&)> breaks;
  std::string message;
};

class BadWorldTest : public ::testing::TestWithParam<BadWorldCase> {};

TEST_P(BadWorldTest, IsRejectedWithItsMessage) {
  nlohmann::json json = ValidWorldJson();
  GetParam().breaks(json);
  EXPECT_THAT([&] { Parse(json); },
              ThrowsMessage<InputError>(HasSubstr("t.json: " + GetParam().message)));
}

INSTANTIATE_TEST_SUITE_P(
    EveryKindOfMistake, BadWorldTest,
    ::testing::Values(
        BadWorldCase{"NoVersion", [](auto& j) { j.erase("version"); },
                     "version: missing required key"},
        BadWorldCase{"NewerVersion", [](auto& j) { j["version"] = 2; },
                     "version: unsupported version 2"},
        BadWorldCase{"UnknownTopKey", [](auto& j) { j["obstacle"] = 1; }, "obstacle: unknown key"},
        BadWorldCase{"UnknownNestedKey", [](auto& j) { j["obstacles"][0]["pose"]["z"] = 1; },
                     "obstacles[0].pose.z: unknown key"},
        BadWorldCase{"NegativeSize", [](auto& j) { j["obstacles"][0]["shape"]["size"][0] = -1; },
                     "obstacles[0].shape.size[0]: must be > 0 (got -1)"},
        BadWorldCase{"SizeNotThree",
                     [](auto& j) {
                       j["obstacles"][0]["shape"]["size"] = {1, 2};
                     },
                     "obstacles[0].shape.size: must have exactly 3 numbers"},
        BadWorldCase{"UnknownKind", [](auto& j) { j["obstacles"][1]["kind"] = "chair"; },
                     "obstacles[1].kind: unknown kind \"chair\""},
        BadWorldCase{"UnknownShape", [](auto& j) { j["obstacles"][1]["shape"]["type"] = "cone"; },
                     "obstacles[1].shape.type: unknown shape type"},
        BadWorldCase{"ZeroRadius", [](auto& j) { j["obstacles"][1]["shape"]["radius"] = 0; },
                     "obstacles[1].shape.radius: must be > 0"},
        BadWorldCase{"BadHexColor", [](auto& j) { j["obstacles"][1]["color"] = "#12345"; },
                     "obstacles[1].color: must be \"#rrggbb\""},
        BadWorldCase{"ColorOutOfRange",
                     [](auto& j) {
                       j["obstacles"][0]["color"] = {255, 0, 0};
                     },
                     "obstacles[0].color[0]: must be in [0, 1]"},
        BadWorldCase{"OneWaypoint",
                     [](auto& j) {
                       j["obstacles"][2]["motion"]["waypoints"] = {{0, 0}};
                     },
                     "obstacles[2].motion.waypoints: needs at least 2 points"},
        BadWorldCase{"SpeedAndPeriod", [](auto& j) { j["obstacles"][2]["motion"]["speed"] = 1; },
                     "obstacles[2].motion.speed: give exactly one of"},
        BadWorldCase{"PhaseOutOfRange", [](auto& j) { j["obstacles"][2]["motion"]["phase"] = 1.0; },
                     "obstacles[2].motion.phase: must be in [0, 1)"},
        BadWorldCase{"MovingWithPose",
                     [](auto& j) {
                       j["obstacles"][2]["pose"] = {{"x", 0}, {"y", 0}};
                     },
                     "obstacles[2].pose: a moving obstacle has no pose"},
        BadWorldCase{"WaypointOutside",
                     [](auto& j) {
                       j["obstacles"][2]["motion"]["waypoints"][1] = {9, 0};
                     },
                     "obstacles[2].motion.waypoints[1]: (9, 0) lies outside the bounds"},
        BadWorldCase{"ObstacleOutside", [](auto& j) { j["obstacles"][0]["pose"]["x"] = 10; },
                     "obstacles[0].pose: (10, 1) lies outside"},
        BadWorldCase{"DegenerateWall",
                     [](auto& j) {
                       j["walls"][0]["end"] = {-2, -2};
                     },
                     "walls[0].end: equals start"},
        BadWorldCase{"WallOutside",
                     [](auto& j) {
                       j["walls"][0]["start"] = {-7, 0};
                     },
                     "walls[0].start: (-7, 0) lies outside"},
        BadWorldCase{"WallNotANumber", [](auto& j) { j["walls"][0]["thickness"] = "thin"; },
                     "walls[0].thickness: must be a number, got a string"},
        BadWorldCase{"InvertedBounds",
                     [](auto& j) {
                       j["bounds"]["max"] = {-4, 3};
                     },
                     "bounds.max: must be greater than bounds.min"},
        BadWorldCase{"HugeBounds",
                     [](auto& j) {
                       j["bounds"]["max"] = {3000, 3000};
                     },
                     "bounds: spans more than 200 m"},
        BadWorldCase{"PoseAndRegion",
                     [](auto& j) {
                       j["robot_start"]["pose"] = {{"x", 0}, {"y", 0}};
                     },
                     "robot_start.pose: give exactly one of"},
        BadWorldCase{"NegativeClearance", [](auto& j) { j["robot_start"]["min_clearance"] = -0.1; },
                     "robot_start.min_clearance: must be >= 0"},
        BadWorldCase{"NegativeSeed", [](auto& j) { j["seed"] = -3; }, "seed: must be >= 0"},
        BadWorldCase{"MissingMesh",
                     [](auto& j) {
                       j["obstacles"][0]["shape"] = {{"type", "mesh"}, {"file", ""}};
                     },
                     "obstacles[0].shape.file: must name a mesh file"}),
    [](const ::testing::TestParamInfo<BadWorldCase>& param) { return param.param.label; });

TEST(WorldIoTest, SyntaxErrorNamesTheLine) {
  EXPECT_THAT([] { ParseWorld("{\n\"version\": 1,\n]", "broken.json"); },
              ThrowsMessage<InputError>(HasSubstr("broken.json: line 3")));
}

TEST(WorldIoTest, MissingFileNamesThePath) {
  EXPECT_THAT([] { LoadWorld("/no/such/world.json"); },
              ThrowsMessage<InputError>(HasSubstr("/no/such/world.json: cannot open")));
}

TEST(WorldIoTest, MeshPathMustExistRelativeToTheFile) {
  nlohmann::json json = ValidWorldJson();
  json["obstacles"][0]["shape"] = {{"type", "mesh"}, {"file", "meshes/absent.obj"}};
  EXPECT_THAT([&] { ParseWorld(json.dump(), "t.json", kWorldsDir); },
              ThrowsMessage<InputError>(HasSubstr("absent.obj' does not exist")));
}

TEST(WorldIoTest, EveryShippedWorldLoadsAndMatchesTheIssue) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kWorldsDir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldSpec spec = LoadWorld(entry.path());
    const Eigen::Vector2d size = spec.bounds.max_m - spec.bounds.min_m;
    EXPECT_GE(size.minCoeff(), 8.0);
    EXPECT_LE(size.maxCoeff(), 14.0);
    EXPECT_GE(spec.walls.size(), 4u);
    ++count;
  }
  EXPECT_GE(count, 3);
  const WorldSpec simple = LoadWorld(kWorldsDir / "simple.json");
  for (const Obstacle& obstacle : simple.obstacles) EXPECT_FALSE(obstacle.motion.has_value());
  const WorldSpec complex = LoadWorld(kWorldsDir / "complex.json");
  auto count_kind = [&](ObstacleKind kind, bool moving) {
    int n = 0;
    for (const Obstacle& o : complex.obstacles)
      n += o.kind == kind && o.motion.has_value() == moving;
    return n;
  };
  EXPECT_EQ(count_kind(ObstacleKind::kCabinet, false), 5);
  EXPECT_EQ(count_kind(ObstacleKind::kBin, false), 3);
  EXPECT_EQ(count_kind(ObstacleKind::kBox, false), 1);
  EXPECT_GE(count_kind(ObstacleKind::kColumn, true), 2);
  EXPECT_GT(complex.walls.size(), simple.walls.size());
}

// simple_moving.json is a transfer source: simple.json's room with moving columns added, and
// nothing else changed, so that a fine-tuning from it differs from one from simple.json only
// in what the source has seen move. Its columns move at complex.json's speeds.
TEST(WorldIoTest, SimpleMovingIsTheSimpleRoomWithMovingColumns) {
  const WorldSpec simple = LoadWorld(kWorldsDir / "simple.json");
  const WorldSpec moving = LoadWorld(kWorldsDir / "simple_moving.json");
  EXPECT_EQ(moving.bounds, simple.bounds);
  EXPECT_EQ(moving.walls, simple.walls);
  EXPECT_EQ(moving.robot_start, simple.robot_start);
  std::vector<Obstacle> still;
  int columns = 0;
  for (const Obstacle& o : moving.obstacles) {
    if (!o.motion.has_value()) {
      still.push_back(o);
      continue;
    }
    SCOPED_TRACE(o.name);
    EXPECT_EQ(o.kind, ObstacleKind::kColumn);
    EXPECT_GE(o.motion->speed_mps, 0.2);
    EXPECT_LE(o.motion->speed_mps, 0.4);
    ++columns;
  }
  EXPECT_EQ(still, simple.obstacles);
  EXPECT_GE(columns, 2);
  for (const Obstacle& o : LoadWorld(kWorldsDir / "complex.json").obstacles) {
    if (!o.motion.has_value()) continue;
    EXPECT_GE(o.motion->speed_mps, 0.2) << o.name;
    EXPECT_LE(o.motion->speed_mps, 0.4) << o.name;
  }
}

}  // namespace
}  // namespace asl::sim
