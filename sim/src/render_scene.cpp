#include "sim/render_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "common/assert.h"
#include "common/error.h"

namespace asl::sim {
namespace {

// A planar pose as a float isometry at floor height.
Eigen::Isometry3f PoseOnFloor(const Pose2& pose) { return ToIsometry(pose).cast<float>(); }

// Fills a RenderObject's geometry from a mesh moved by `X` (object frame <- mesh frame),
// dropping degenerate triangles, and computes normals and the bounding sphere.
void SetGeometry(const TriangleMesh& mesh, const Eigen::Isometry3f& X, RenderObject& object) {
  object.vertices.clear();
  object.vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) object.vertices.push_back(X * v);
  object.triangles.clear();
  object.normals.clear();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = object.vertices[t[0]];
    const Eigen::Vector3f n = (object.vertices[t[1]] - a).cross(object.vertices[t[2]] - a);
    const float norm = n.norm();
    if (!(norm > 1e-12f)) continue;
    object.triangles.push_back(t);
    object.normals.push_back(n / norm);
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const auto& v : object.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  object.sphere_center = object.vertices.empty() ? Eigen::Vector3f(Eigen::Vector3f::Zero())
                                                 : Eigen::Vector3f(0.5f * (lo + hi));
  float radius = 0.0f;
  for (const auto& v : object.vertices)
    radius = std::max(radius, (v - object.sphere_center).norm());
  object.sphere_radius_m = radius;
  object.shaded.assign(object.triangles.size(), {0, 0, 0});
}

Eigen::Isometry3f Translation(float x, float y, float z) {
  Eigen::Isometry3f X = Eigen::Isometry3f::Identity();
  X.translation() = Eigen::Vector3f(x, y, z);
  return X;
}

}  // namespace

namespace tessellate {

TriangleMesh Box(const Eigen::Vector3d& size_m) {
  const Eigen::Vector3f h = (0.5 * size_m).cast<float>();
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 4, 6}, {0, 6, 2},   // -x
                    {1, 3, 7}, {1, 7, 5},   // +x
                    {0, 1, 5}, {0, 5, 4},   // -y
                    {2, 6, 7}, {2, 7, 3},   // +y
                    {0, 2, 3}, {0, 3, 1},   // -z
                    {4, 5, 7}, {4, 7, 6}};  // +z
  return mesh;
}

TriangleMesh Cylinder(double radius_m, double length_m, int segments) {
  ASL_ASSERT(segments >= 3);
  // Vertices at r_v = 2 r / (1 + cos(pi / n)): the polygon's vertices lie outside the circle by
  // as much as its edge midpoints lie inside, so depth and silhouettes err by half as much.
  const double r_v = 2.0 * radius_m / (1.0 + std::cos(M_PI / segments));
  const float half = static_cast<float>(0.5 * length_m);
  TriangleMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    const float x = static_cast<float>(r_v * std::cos(a));
    const float y = static_cast<float>(r_v * std::sin(a));
    mesh.vertices.emplace_back(x, y, -half);  // 2i
    mesh.vertices.emplace_back(x, y, half);   // 2i + 1
  }
  const auto n = static_cast<uint32_t>(segments);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  for (uint32_t i = 1; i + 1 < n; ++i) {
    mesh.triangles.push_back({1, 2 * i + 1, 2 * (i + 1) + 1});  // top, seen from +z
    mesh.triangles.push_back({0, 2 * (i + 1), 2 * i});          // bottom, seen from -z
  }
  return mesh;
}

TriangleMesh Sphere(double radius_m, int segments) {
  ASL_ASSERT(segments >= 4);
  const int rings = std::max(2, segments / 2);
  TriangleMesh mesh;
  const auto r = static_cast<float>(radius_m);
  mesh.vertices.emplace_back(0.0f, 0.0f, -r);
  for (int k = 1; k < rings; ++k) {
    const double polar = M_PI * k / rings;  // from the south pole
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      mesh.vertices.emplace_back(static_cast<float>(radius_m * std::sin(polar) * std::cos(a)),
                                 static_cast<float>(radius_m * std::sin(polar) * std::sin(a)),
                                 static_cast<float>(-radius_m * std::cos(polar)));
    }
  }
  mesh.vertices.emplace_back(0.0f, 0.0f, r);
  const auto n = static_cast<uint32_t>(segments);
  const auto ring = [&](int k, uint32_t i) { return 1 + (k - 1) * n + i % n; };
  const auto top = static_cast<uint32_t>(mesh.vertices.size() - 1);
  for (uint32_t i = 0; i < n; ++i) {
    mesh.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    mesh.triangles.push_back({top, ring(rings - 1, i), ring(rings - 1, i + 1)});
    for (int k = 1; k + 1 < rings; ++k) {
      mesh.triangles.push_back({ring(k, i), ring(k, i + 1), ring(k + 1, i + 1)});
      mesh.triangles.push_back({ring(k, i), ring(k + 1, i + 1), ring(k + 1, i)});
    }
  }
  return mesh;
}

}  // namespace tessellate

RenderScene::RenderScene(const WorldSpec& world, const RenderSceneOptions& options)
    : world_(world), options_(options) {
  Build(nullptr);
}

RenderScene::RenderScene(const WorldSpec& world, const RobotModel& robot,
                         const RenderSceneOptions& options)
    : world_(world), options_(options) {
  Build(&robot);
}

void RenderScene::Build(const RobotModel* robot) {
  ThrowUnless(options_.cylinder_segments >= 3 && options_.sphere_segments >= 4 &&
                  options_.floor_tiles >= 1 && options_.floor_margin_m >= 0.0,
              "RenderSceneOptions: cylinder_segments >= 3, sphere_segments >= 4, floor_tiles >= "
              "1 and floor_margin_m >= 0 are required");
  // floor: tiles of one quad each, so that frustum culling drops the ones out of view
  const Eigen::Vector2d lo = world_.bounds.min_m.array() - options_.floor_margin_m;
  const Eigen::Vector2d hi = world_.bounds.max_m.array() + options_.floor_margin_m;
  const int tiles = options_.floor_tiles;
  for (int ix = 0; ix < tiles; ++ix) {
    for (int iy = 0; iy < tiles; ++iy) {
      const Eigen::Vector2d a = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(ix, iy) / tiles);
      const Eigen::Vector2d b =
          lo + (hi - lo).cwiseProduct(Eigen::Vector2d(ix + 1, iy + 1) / tiles);
      TriangleMesh quad;
      quad.vertices = {{float(a.x()), float(a.y()), 0.0f},
                       {float(b.x()), float(a.y()), 0.0f},
                       {float(b.x()), float(b.y()), 0.0f},
                       {float(a.x()), float(b.y()), 0.0f}};
      quad.triangles = {{0, 1, 2}, {0, 2, 3}};
      RenderObject object;
      object.kind = RenderObjectKind::kFloor;
      object.albedo = world_.lighting.floor_color;
      SetGeometry(quad, Eigen::Isometry3f::Identity(), object);
      objects_.push_back(std::move(object));
    }
  }

  // walls: boxes along their centre line, from the floor up, half a thickness longer at each
  // end so that walls meeting at a corner close it (as the simulator's Bullet walls)
  for (size_t i = 0; i < world_.walls.size(); ++i) {
    const Wall& wall = world_.walls[i];
    const Eigen::Vector2d d = wall.end_m - wall.start_m;
    const Eigen::Vector2d mid = 0.5 * (wall.start_m + wall.end_m);
    RenderObject object;
    object.kind = RenderObjectKind::kWall;
    object.source_index = static_cast<int>(i);
    object.albedo = wall.color;
    SetGeometry(tessellate::Box({d.norm() + wall.thickness_m, wall.thickness_m, wall.height_m}),
                Translation(0.0f, 0.0f, 0.5f * static_cast<float>(wall.height_m)), object);
    object.X_WO = PoseOnFloor({mid.x(), mid.y(), std::atan2(d.y(), d.x())});
    objects_.push_back(std::move(object));
  }

  // obstacles, in their own frame: centred in x and y, standing on the floor
  std::map<std::string, TriangleMesh> meshes;
  for (size_t i = 0; i < world_.obstacles.size(); ++i) {
    const Obstacle& obstacle = world_.obstacles[i];
    const Shape& shape = obstacle.shape;
    RenderObject object;
    object.kind = RenderObjectKind::kObstacle;
    object.source_index = static_cast<int>(i);
    object.albedo = obstacle.color;
    switch (shape.type) {
      case ShapeType::kBox:
        SetGeometry(tessellate::Box(shape.box_size_m),
                    Translation(0.0f, 0.0f, 0.5f * static_cast<float>(shape.box_size_m.z())),
                    object);
        break;
      case ShapeType::kCylinder:
        SetGeometry(
            tessellate::Cylinder(shape.radius_m, shape.height_m, options_.cylinder_segments),
            Translation(0.0f, 0.0f, 0.5f * static_cast<float>(shape.height_m)), object);
        break;
      case ShapeType::kMesh: {
        // the mesh keeps its own origin: the file's (0, 0, 0) goes to the obstacle's pose
        const std::filesystem::path path = ResolveAssetPath(world_, shape.mesh_path);
        SetGeometry(LoadMesh(path, shape.mesh_scale), Eigen::Isometry3f::Identity(), object);
        break;
      }
    }
    object.X_WO = PoseOnFloor(ObstaclePoseAt(obstacle, 0.0));
    obstacle_objects_.push_back(static_cast<int>(objects_.size()));
    objects_.push_back(std::move(object));
  }

  // the robot's visuals, each posed in the root frame with the joints at zero
  if (robot != nullptr) {
    has_robot_ = true;
    int visual_index = 0;
    for (const RobotLink& link : robot->links) {
      const Eigen::Isometry3d X_BL = robot->LinkPoseInRoot(link.name);
      for (const LinkGeometry& visual : link.visuals) {
        RenderObject object;
        object.kind = RenderObjectKind::kRobot;
        object.source_index = visual_index++;
        object.albedo = visual.color;
        switch (visual.type) {
          case LinkGeometry::Type::kBox:
            SetGeometry(tessellate::Box(visual.box_size_m), Eigen::Isometry3f::Identity(), object);
            break;
          case LinkGeometry::Type::kCylinder:
            SetGeometry(
                tessellate::Cylinder(visual.radius_m, visual.length_m, options_.cylinder_segments),
                Eigen::Isometry3f::Identity(), object);
            break;
          case LinkGeometry::Type::kSphere:
            SetGeometry(tessellate::Sphere(visual.radius_m, options_.sphere_segments),
                        Eigen::Isometry3f::Identity(), object);
            break;
          case LinkGeometry::Type::kMesh: {
            const std::string key =
                visual.mesh_path.string() + "|" + std::to_string(visual.mesh_scale.x()) + "," +
                std::to_string(visual.mesh_scale.y()) + "," + std::to_string(visual.mesh_scale.z());
            auto it = meshes.find(key);
            if (it == meshes.end()) {
              it = meshes.emplace(key, LoadMesh(visual.mesh_path, visual.mesh_scale)).first;
            }
            const TriangleMesh& scaled = it->second;
            SetGeometry(scaled, Eigen::Isometry3f::Identity(), object);
            break;
          }
        }
        object.X_BO = (X_BL * visual.X_LG).cast<float>();
        object.X_WO = object.X_BO;
        robot_objects_.push_back(static_cast<int>(objects_.size()));
        objects_.push_back(std::move(object));
      }
    }
  }
  for (RenderObject& object : objects_) Shade(object);
}

void RenderScene::Shade(RenderObject& object) const {
  const Eigen::Vector3f light =
      world_.lighting.direction.normalized().cast<float>();  // direction the light travels
  const auto ambient = static_cast<float>(world_.lighting.ambient);
  const Eigen::Matrix3f R_WO = object.X_WO.linear();
  for (size_t t = 0; t < object.triangles.size(); ++t) {
    const float lambert = std::max(0.0f, -(R_WO * object.normals[t]).dot(light));
    const float intensity = std::min(1.0f, ambient + lambert);
    const auto channel = [&](float albedo) {
      return static_cast<uint8_t>(std::lround(std::clamp(albedo * intensity, 0.0f, 1.0f) * 255));
    };
    object.shaded[t] = {channel(object.albedo.r), channel(object.albedo.g),
                        channel(object.albedo.b)};
  }
}

void RenderScene::SetObstaclePoses(std::span<const Pose2> poses) {
  ASL_DEMAND(poses.size() == obstacle_objects_.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    RenderObject& object = objects_[obstacle_objects_[i]];
    const Eigen::Isometry3f X_WO = PoseOnFloor(poses[i]);
    const bool rotated = !X_WO.linear().isApprox(object.X_WO.linear(), 1e-7f);
    object.X_WO = X_WO;
    if (rotated) Shade(object);  // shading depends only on the orientation
  }
}

void RenderScene::SetObstacleTime(double time_s) {
  std::vector<Pose2> poses;
  poses.reserve(world_.obstacles.size());
  for (const Obstacle& obstacle : world_.obstacles)
    poses.push_back(ObstaclePoseAt(obstacle, time_s));
  SetObstaclePoses(poses);
}

void RenderScene::SetRobotPose(const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3f X_WB_f = X_WB.cast<float>();
  for (int index : robot_objects_) {
    RenderObject& object = objects_[index];
    const Eigen::Isometry3f X_WO = X_WB_f * object.X_BO;
    const bool rotated = !X_WO.linear().isApprox(object.X_WO.linear(), 1e-7f);
    object.X_WO = X_WO;
    if (rotated) Shade(object);
  }
}

size_t RenderScene::TriangleCount(RenderObjectKind kind) const {
  size_t count = 0;
  for (const RenderObject& object : objects_) {
    if (object.kind == kind) count += object.triangles.size();
  }
  return count;
}

}  // namespace asl::sim
