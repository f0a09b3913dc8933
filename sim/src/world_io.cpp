#include "sim/world_io.h"

#include <cmath>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_reader.h"

namespace asl::sim {
namespace {

// Largest world this code accepts along an axis (m); far beyond any room, catches unit slips
// (a layout drawn in millimetres).
constexpr double kMaxWorldExtent_m = 200.0;

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Reads a colour: [r, g, b] in [0, 1] or "#rrggbb".
Color ReadColor(const JsonValue& value) {
  if (value.is_string()) {
    const std::string text = value.AsString();
    unsigned int rgb = 0;
    if (text.size() != 7 || text[0] != '#' || std::sscanf(text.c_str() + 1, "%6x", &rgb) != 1 ||
        text.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos) {
      value.Fail("must be \"#rrggbb\" or [r, g, b] with channels in [0, 1], got \"" + text + "\"");
    }
    return {static_cast<float>((rgb >> 16) & 0xff) / 255.0f,
            static_cast<float>((rgb >> 8) & 0xff) / 255.0f,
            static_cast<float>(rgb & 0xff) / 255.0f};
  }
  const std::vector<double> channels = value.AsNumbers(3);
  for (size_t i = 0; i < 3; ++i) {
    if (channels[i] < 0.0 || channels[i] > 1.0) {
      JsonValue(value.raw()[i], value.source(), value.path() + "[" + std::to_string(i) + "]")
          .Fail("must be in [0, 1] (got " + Number(channels[i]) +
                "); for 0-255 values write \"#rrggbb\"");
    }
  }
  return {static_cast<float>(channels[0]), static_cast<float>(channels[1]),
          static_cast<float>(channels[2])};
}

Eigen::Vector2d ReadPoint(const JsonValue& value) {
  const std::vector<double> xy = value.AsNumbers(2);
  return {xy[0], xy[1]};
}

double ReadPositive(JsonObject& object, std::string_view key, double default_value, bool required) {
  const double value = required ? object.Number(key) : object.Number(key, default_value);
  if (!(value > 0.0)) object.Fail(key, "must be > 0 (got " + Number(value) + ")");
  return value;
}

Pose2 ReadPose(JsonObject object) {
  Pose2 pose;
  pose.x = object.Number("x");
  pose.y = object.Number("y");
  pose.theta = object.Number("yaw", 0.0);
  object.Finish({"x", "y", "yaw"});
  return pose;
}

Shape ReadShape(JsonObject object, const std::filesystem::path& source_dir) {
  Shape shape;
  const std::string type = object.String("type");
  if (type == "box") {
    shape.type = ShapeType::kBox;
    const JsonValue size_value = object.Get("size");
    const std::vector<double> size = size_value.AsNumbers(3);
    for (size_t i = 0; i < 3; ++i) {
      if (!(size[i] > 0.0)) {
        object.Fail("size[" + std::to_string(i) + "]", "must be > 0 (got " + Number(size[i]) + ")");
      }
    }
    shape.box_size_m = {size[0], size[1], size[2]};
    object.Finish({"type", "size"});
  } else if (type == "cylinder") {
    shape.type = ShapeType::kCylinder;
    shape.radius_m = ReadPositive(object, "radius", 0.0, true);
    shape.height_m = ReadPositive(object, "height", 0.0, true);
    object.Finish({"type", "radius", "height"});
  } else if (type == "mesh") {
    shape.type = ShapeType::kMesh;
    shape.mesh_path = object.String("file");
    if (shape.mesh_path.empty()) object.Fail("file", "must name a mesh file (OBJ, STL, DAE, PLY)");
    std::filesystem::path resolved(shape.mesh_path);
    if (resolved.is_relative() && !source_dir.empty()) resolved = source_dir / resolved;
    if (!source_dir.empty() && !std::filesystem::exists(resolved)) {
      object.Fail("file", "mesh file '" + resolved.string() +
                              "' does not exist (paths are relative to the world file)");
    }
    if (object.Has("scale")) {
      const std::vector<double> scale = object.Numbers("scale", 3);
      for (size_t i = 0; i < 3; ++i) {
        if (!(scale[i] > 0.0)) {
          object.Fail("scale[" + std::to_string(i) + "]",
                      "must be > 0 (got " + Number(scale[i]) + ")");
        }
      }
      shape.mesh_scale = {scale[0], scale[1], scale[2]};
    }
    shape.height_m = ReadPositive(object, "height", 1.0, false);
    object.Finish({"type", "file", "scale", "height"});
  } else {
    object.Fail("type", "unknown shape type \"" + type + "\" (use box, cylinder or mesh)");
  }
  return shape;
}

Motion ReadMotion(JsonObject object) {
  Motion motion;
  const std::string mode = object.String("mode", "back_and_forth");
  if (mode == "loop") {
    motion.mode = PathMode::kLoop;
  } else if (mode == "back_and_forth") {
    motion.mode = PathMode::kBackAndForth;
  } else {
    object.Fail("mode", "unknown mode \"" + mode + "\" (use loop or back_and_forth)");
  }
  JsonArray waypoints = object.Array("waypoints");
  if (waypoints.size() < 2) {
    object.Fail("waypoints", "needs at least 2 points [[x, y], [x, y], ...] (got " +
                                 std::to_string(waypoints.size()) + ")");
  }
  for (size_t i = 0; i < waypoints.size(); ++i)
    motion.waypoints_m.push_back(ReadPoint(waypoints[i]));
  double length = 0.0;
  for (size_t i = 0; i + 1 < motion.waypoints_m.size(); ++i) {
    length += (motion.waypoints_m[i + 1] - motion.waypoints_m[i]).norm();
  }
  if (!(length > 1e-6))
    object.Fail("waypoints", "all waypoints are the same point; spread them out");
  const bool has_speed = object.Has("speed"), has_period = object.Has("period");
  if (has_speed == has_period) {
    object.Fail("speed", "give exactly one of \"speed\" (m/s) and \"period\" (s)");
  }
  if (has_speed) {
    motion.speed_mps = ReadPositive(object, "speed", 0.0, true);
  } else {
    const double period = ReadPositive(object, "period", 0.0, true);
    motion.speed_mps = 1.0;
    motion.speed_mps = MotionPeriod(motion) / period;  // the period at speed 1 is the length
  }
  motion.phase = object.Number("phase", 0.0);
  if (motion.phase < 0.0 || motion.phase >= 1.0) {
    object.Fail("phase",
                "must be in [0, 1), a fraction of the period (got " + Number(motion.phase) + ")");
  }
  object.Finish({"mode", "waypoints", "speed", "period", "phase"});
  return motion;
}

Obstacle ReadObstacle(JsonObject object, const std::filesystem::path& source_dir) {
  Obstacle obstacle;
  obstacle.name = object.String("name", "");
  const std::string kind = object.String("kind");
  const std::optional<ObstacleKind> parsed = ObstacleKindFromString(kind);
  if (!parsed) {
    object.Fail("kind", "unknown kind \"" + kind +
                            "\" (use wall, cabinet, bin, box, column or pedestrian)");
  }
  obstacle.kind = *parsed;
  obstacle.shape = ReadShape(object.Object("shape"), source_dir);
  if (object.Has("motion")) {
    obstacle.motion = ReadMotion(object.Object("motion"));
    obstacle.pose.theta = object.Number("yaw", 0.0);
    if (object.Has("pose")) {
      object.Fail("pose", "a moving obstacle has no pose (its path decides); give \"yaw\" only");
    }
  } else {
    obstacle.pose = ReadPose(object.Object("pose"));
  }
  obstacle.color = object.Has("color") ? ReadColor(object.Get("color")) : DefaultColor(*parsed);
  object.Finish({"name", "kind", "shape", "pose", "yaw", "color", "motion"});
  return obstacle;
}

Wall ReadWall(JsonObject object) {
  Wall wall;
  wall.start_m = ReadPoint(object.Get("start"));
  wall.end_m = ReadPoint(object.Get("end"));
  if ((wall.end_m - wall.start_m).norm() < 1e-6) {
    object.Fail("end", "equals start; a wall needs two distinct ends");
  }
  wall.thickness_m = ReadPositive(object, "thickness", wall.thickness_m, false);
  wall.height_m = ReadPositive(object, "height", wall.height_m, false);
  if (object.Has("color")) wall.color = ReadColor(object.Get("color"));
  object.Finish({"start", "end", "thickness", "height", "color"});
  return wall;
}

RobotStart ReadRobotStart(JsonObject object) {
  RobotStart start;
  const bool has_pose = object.Has("pose"), has_region = object.Has("region");
  if (has_pose == has_region) {
    object.Fail("pose", "give exactly one of \"pose\" {x, y, yaw} and \"region\" {min, max}");
  }
  if (has_pose) {
    start.pose = ReadPose(object.Object("pose"));
  } else {
    JsonObject region = object.Object("region");
    start.region_min_m = ReadPoint(region.Get("min"));
    start.region_max_m = ReadPoint(region.Get("max"));
    region.Finish({"min", "max"});
    if (!(start.region_min_m.array() < start.region_max_m.array()).all()) {
      object.Fail("region.max", "must be greater than region.min in x and y");
    }
  }
  start.min_clearance_m = object.Number("min_clearance", start.min_clearance_m);
  if (start.min_clearance_m < 0.0) {
    object.Fail("min_clearance", "must be >= 0 (got " + Number(start.min_clearance_m) + ")");
  }
  object.Finish({"pose", "region", "min_clearance"});
  return start;
}

Lighting ReadLighting(JsonObject object) {
  Lighting lighting;
  lighting.ambient = object.Number("ambient", lighting.ambient);
  if (lighting.ambient < 0.0 || lighting.ambient > 1.0) {
    object.Fail("ambient", "must be in [0, 1] (got " + Number(lighting.ambient) + ")");
  }
  if (object.Has("direction")) {
    const std::vector<double> d = object.Numbers("direction", 3);
    lighting.direction = {d[0], d[1], d[2]};
    if (lighting.direction.norm() < 1e-9) object.Fail("direction", "must not be zero");
  }
  if (object.Has("floor_color")) lighting.floor_color = ReadColor(object.Get("floor_color"));
  if (object.Has("sky_color")) lighting.sky_color = ReadColor(object.Get("sky_color"));
  object.Finish({"ambient", "direction", "floor_color", "sky_color"});
  return lighting;
}

bool Inside(const Bounds& bounds, const Eigen::Vector2d& p, double margin = 1e-9) {
  return (p.array() >= bounds.min_m.array() - margin).all() &&
         (p.array() <= bounds.max_m.array() + margin).all();
}

std::string Point(const Eigen::Vector2d& p) {
  // appended piece by piece: `"(" + std::string` trips GCC 12's -Wrestrict false positive
  std::string text = "(";
  text += Number(p.x());
  text += ", ";
  text += Number(p.y());
  text += ')';
  return text;
}

// Cross-field checks that need the bounds; the per-field checks happen while reading.
void CheckPlacement(const WorldSpec& spec, const std::string& source) {
  const auto fail = [&](const std::string& path, const std::string& message) {
    throw InputError(source + ": " + path + ": " + message);
  };
  const std::string bounds_text =
      "the bounds " + Point(spec.bounds.min_m) + " to " + Point(spec.bounds.max_m);
  for (size_t i = 0; i < spec.walls.size(); ++i) {
    const std::string path = "walls[" + std::to_string(i) + "]";
    if (!Inside(spec.bounds, spec.walls[i].start_m)) {
      fail(path + ".start", Point(spec.walls[i].start_m) + " lies outside " + bounds_text);
    }
    if (!Inside(spec.bounds, spec.walls[i].end_m)) {
      fail(path + ".end", Point(spec.walls[i].end_m) + " lies outside " + bounds_text);
    }
  }
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const Obstacle& obstacle = spec.obstacles[i];
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    if (obstacle.motion) {
      for (size_t k = 0; k < obstacle.motion->waypoints_m.size(); ++k) {
        if (!Inside(spec.bounds, obstacle.motion->waypoints_m[k])) {
          fail(path + ".motion.waypoints[" + std::to_string(k) + "]",
               Point(obstacle.motion->waypoints_m[k]) + " lies outside " + bounds_text);
        }
      }
    } else if (!Inside(spec.bounds, {obstacle.pose.x, obstacle.pose.y})) {
      fail(path + ".pose",
           Point({obstacle.pose.x, obstacle.pose.y}) + " lies outside " + bounds_text);
    }
  }
  const RobotStart& start = spec.robot_start;
  if (start.pose && !Inside(spec.bounds, {start.pose->x, start.pose->y})) {
    fail("robot_start.pose",
         Point({start.pose->x, start.pose->y}) + " lies outside " + bounds_text);
  }
  if (!start.pose &&
      (!Inside(spec.bounds, start.region_min_m) || !Inside(spec.bounds, start.region_max_m))) {
    fail("robot_start.region", "the spawn region must lie inside " + bounds_text);
  }
}

nlohmann::json ColorJson(const Color& color) {
  return nlohmann::json::array({color.r, color.g, color.b});
}

nlohmann::json PointJson(const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json PoseJson(const Pose2& pose) {
  return {{"x", pose.x}, {"y", pose.y}, {"yaw", pose.theta}};
}

}  // namespace

WorldSpec ParseWorld(const std::string& text, const std::string& source,
                     const std::filesystem::path& source_dir) {
  const nlohmann::json json = ParseJsonText(text, source);
  JsonObject root(json, source, "");
  WorldSpec spec;
  spec.source_dir = source_dir;

  // version first: a newer file gets a clear message, not a cascade of unknown keys
  const long long version = root.Integer("version");
  if (version != WorldSpec::kFormatVersion) {
    root.Fail("version", "unsupported version " + std::to_string(version) + " (this build reads " +
                             std::to_string(WorldSpec::kFormatVersion) + ")");
  }
  spec.name = root.String("name", "");
  const long long seed = root.Integer("seed", 1);
  if (seed < 0) root.Fail("seed", "must be >= 0 (got " + std::to_string(seed) + ")");
  spec.seed = static_cast<uint64_t>(seed);

  JsonObject bounds = root.Object("bounds");
  spec.bounds.min_m = ReadPoint(bounds.Get("min"));
  spec.bounds.max_m = ReadPoint(bounds.Get("max"));
  bounds.Finish({"min", "max"});
  if (!(spec.bounds.min_m.array() < spec.bounds.max_m.array()).all()) {
    root.Fail("bounds.max", "must be greater than bounds.min in x and y");
  }
  if (((spec.bounds.max_m - spec.bounds.min_m).array() > kMaxWorldExtent_m).any()) {
    root.Fail("bounds",
              "spans more than " + Number(kMaxWorldExtent_m) + " m; coordinates are in metres");
  }

  if (root.Has("walls")) {
    JsonArray walls = root.Array("walls");
    for (size_t i = 0; i < walls.size(); ++i) spec.walls.push_back(ReadWall(walls[i].AsObject()));
  }
  if (root.Has("obstacles")) {
    JsonArray obstacles = root.Array("obstacles");
    for (size_t i = 0; i < obstacles.size(); ++i) {
      spec.obstacles.push_back(ReadObstacle(obstacles[i].AsObject(), source_dir));
    }
  }
  spec.robot_start = ReadRobotStart(root.Object("robot_start"));
  if (root.Has("lighting")) spec.lighting = ReadLighting(root.Object("lighting"));
  root.Finish(
      {"version", "name", "seed", "bounds", "walls", "obstacles", "robot_start", "lighting"});
  CheckPlacement(spec, source);
  return spec;
}

WorldSpec LoadWorld(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  std::filesystem::path folder = path.parent_path();
  if (folder.empty()) folder = ".";
  WorldSpec spec = ParseWorld(text, path.string(), folder);
  if (spec.name.empty()) spec.name = path.stem().string();
  return spec;
}

nlohmann::json WorldToJson(const WorldSpec& spec) {
  nlohmann::json json;
  json["version"] = WorldSpec::kFormatVersion;
  json["name"] = spec.name;
  json["seed"] = spec.seed;
  json["bounds"] = {{"min", PointJson(spec.bounds.min_m)}, {"max", PointJson(spec.bounds.max_m)}};
  json["walls"] = nlohmann::json::array();
  for (const Wall& wall : spec.walls) {
    json["walls"].push_back({{"start", PointJson(wall.start_m)},
                             {"end", PointJson(wall.end_m)},
                             {"thickness", wall.thickness_m},
                             {"height", wall.height_m},
                             {"color", ColorJson(wall.color)}});
  }
  json["obstacles"] = nlohmann::json::array();
  for (const Obstacle& obstacle : spec.obstacles) {
    nlohmann::json item;
    if (!obstacle.name.empty()) item["name"] = obstacle.name;
    item["kind"] = ToString(obstacle.kind);
    const Shape& shape = obstacle.shape;
    switch (shape.type) {
      case ShapeType::kBox:
        item["shape"] = {
            {"type", "box"},
            {"size", {shape.box_size_m.x(), shape.box_size_m.y(), shape.box_size_m.z()}}};
        break;
      case ShapeType::kCylinder:
        item["shape"] = {
            {"type", "cylinder"}, {"radius", shape.radius_m}, {"height", shape.height_m}};
        break;
      case ShapeType::kMesh:
        item["shape"] = {
            {"type", "mesh"},
            {"file", shape.mesh_path},
            {"scale", {shape.mesh_scale.x(), shape.mesh_scale.y(), shape.mesh_scale.z()}},
            {"height", shape.height_m}};
        break;
    }
    if (obstacle.motion) {
      item["yaw"] = obstacle.pose.theta;
      nlohmann::json motion;
      motion["mode"] = obstacle.motion->mode == PathMode::kLoop ? "loop" : "back_and_forth";
      motion["waypoints"] = nlohmann::json::array();
      for (const Eigen::Vector2d& p : obstacle.motion->waypoints_m) {
        motion["waypoints"].push_back(PointJson(p));
      }
      motion["speed"] = obstacle.motion->speed_mps;
      motion["phase"] = obstacle.motion->phase;
      item["motion"] = motion;
    } else {
      item["pose"] = PoseJson(obstacle.pose);
    }
    item["color"] = ColorJson(obstacle.color);
    json["obstacles"].push_back(item);
  }
  nlohmann::json start;
  if (spec.robot_start.pose) {
    start["pose"] = PoseJson(*spec.robot_start.pose);
  } else {
    start["region"] = {{"min", PointJson(spec.robot_start.region_min_m)},
                       {"max", PointJson(spec.robot_start.region_max_m)}};
  }
  start["min_clearance"] = spec.robot_start.min_clearance_m;
  json["robot_start"] = start;
  const Lighting& light = spec.lighting;
  json["lighting"] = {
      {"ambient", light.ambient},
      {"direction", {light.direction.x(), light.direction.y(), light.direction.z()}},
      {"floor_color", ColorJson(light.floor_color)},
      {"sky_color", ColorJson(light.sky_color)}};
  return json;
}

void ValidateWorld(const WorldSpec& spec, const std::string& source) {
  // one set of rules: what a file would say, this spec must pass too
  ParseWorld(WorldToJson(spec).dump(), source, spec.source_dir);
}

void SaveWorld(const WorldSpec& spec, const std::filesystem::path& path) {
  ValidateWorld(spec, path.string());
  WriteFileAtomically(path, WorldToJson(spec).dump(2) + "\n");
}

}  // namespace asl::sim
