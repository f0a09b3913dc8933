#include "bullet_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <Eigen/Eigenvalues>

#include "common/assert.h"
#include "common/error.h"
#include "sim/mesh.h"

namespace asl::sim::internal {

btVector3 ToBullet(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}

btTransform ToBullet(const Eigen::Isometry3d& transform) {
  const Eigen::Matrix3d& r = transform.linear();
  const btMatrix3x3 basis(static_cast<btScalar>(r(0, 0)), static_cast<btScalar>(r(0, 1)),
                          static_cast<btScalar>(r(0, 2)), static_cast<btScalar>(r(1, 0)),
                          static_cast<btScalar>(r(1, 1)), static_cast<btScalar>(r(1, 2)),
                          static_cast<btScalar>(r(2, 0)), static_cast<btScalar>(r(2, 1)),
                          static_cast<btScalar>(r(2, 2)));
  return btTransform(basis, ToBullet(Eigen::Vector3d(transform.translation())));
}

Eigen::Vector3d FromBullet(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Isometry3d FromBullet(const btTransform& transform) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& basis = transform.getBasis();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) out.linear()(row, col) = basis[row][col];
  }
  out.translation() = FromBullet(transform.getOrigin());
  return out;
}

namespace {

btConvexHullShape* MakeHull(const TriangleMesh& mesh, ShapeStore& store) {
  auto* hull = store.Make<btConvexHullShape>();
  for (const Eigen::Vector3f& v : mesh.vertices)
    hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  hull->setMargin(kShapeMargin);
  return hull;
}

// The principal axes of an inertia (columns, right-handed, each the one closest to the
// reference axis of its index) and the principal moments.
Eigen::Matrix3d PrincipalAxes(const Eigen::Matrix3d& inertia, Eigen::Vector3d& moments) {
  Eigen::Matrix3d off_diagonal = inertia;
  off_diagonal.diagonal().setZero();
  const double scale = inertia.diagonal().cwiseAbs().maxCoeff();
  if (scale <= 0.0 || off_diagonal.cwiseAbs().maxCoeff() <= 1e-12 * scale) {
    moments = inertia.diagonal();
    return Eigen::Matrix3d::Identity();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Matrix3d& vectors = solver.eigenvectors();
  Eigen::Matrix3d axes;
  std::array<bool, 3> used{false, false, false};
  for (int axis = 0; axis < 3; ++axis) {
    int best = -1;
    for (int j = 0; j < 3; ++j) {
      if (!used[j] && (best < 0 || std::abs(vectors(axis, j)) > std::abs(vectors(axis, best)))) {
        best = j;
      }
    }
    used[best] = true;
    axes.col(axis) = vectors(axis, best) < 0.0 ? Eigen::Vector3d(-vectors.col(best))
                                               : Eigen::Vector3d(vectors.col(best));
    moments(axis) = solver.eigenvalues()(best);
  }
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  return axes;
}

// Mass, centre of mass and inertia of a set of links posed by X_FL (link frame in the group's
// reference frame F), about the centre of mass, in F's axes (parallel-axis theorem).
void FuseInertia(const RobotModel& robot, const std::vector<int>& links,
                 const std::function<Eigen::Isometry3d(int)>& X_FL, FusedBody& body) {
  body.mass_kg = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int index : links) {
    const RobotLink& link = robot.links[index];
    body.mass_kg += link.mass_kg;
    moment += link.mass_kg * (X_FL(index) * link.X_LI).translation();
  }
  body.p_Fcm =
      body.mass_kg > 0.0 ? Eigen::Vector3d(moment / body.mass_kg) : Eigen::Vector3d::Zero();
  body.inertia_kgm2.setZero();
  for (int index : links) {
    const RobotLink& link = robot.links[index];
    const Eigen::Isometry3d X_FI = X_FL(index) * link.X_LI;
    const Eigen::Matrix3d& R = X_FI.linear();
    const Eigen::Vector3d d = X_FI.translation() - body.p_Fcm;
    body.inertia_kgm2 +=
        R * link.inertia_kgm2 * R.transpose() +
        link.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  body.X_FB = Eigen::Isometry3d::Identity();
  body.X_FB.linear() = PrincipalAxes(body.inertia_kgm2, body.principal_inertia_kgm2);
  body.X_FB.translation() = body.p_Fcm;
}

// A compound of the links' collision shapes, in the frame X_FB (the body frame in F).
btCollisionShape* FuseShapes(const RobotModel& robot, const std::vector<int>& links,
                             const std::function<Eigen::Isometry3d(int)>& X_FL,
                             const Eigen::Isometry3d& X_FB, ShapeStore& store) {
  auto* compound = store.Make<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  for (int index : links) {
    for (const LinkGeometry& geometry : robot.links[index].collisions) {
      const Eigen::Isometry3d X_BG = X_FB.inverse() * X_FL(index) * geometry.X_LG;
      compound->addChildShape(ToBullet(X_BG), MakeLinkShape(geometry, store));
    }
  }
  if (compound->getNumChildShapes() == 0) return nullptr;
  compound->setMargin(kShapeMargin);
  return compound;
}

}  // namespace

btCollisionShape* MakeLinkShape(const LinkGeometry& geometry, ShapeStore& store) {
  btCollisionShape* shape = nullptr;
  switch (geometry.type) {
    case LinkGeometry::Type::kBox:
      shape = store.Make<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * geometry.box_size_m)));
      break;
    case LinkGeometry::Type::kCylinder:
      shape = store.Make<btCylinderShapeZ>(
          ToBullet(Eigen::Vector3d(geometry.radius_m, geometry.radius_m, 0.5 * geometry.length_m)));
      break;
    case LinkGeometry::Type::kSphere:
      // A sphere's margin is its radius; it must not be changed.
      return store.Make<btSphereShape>(static_cast<btScalar>(geometry.radius_m));
    case LinkGeometry::Type::kMesh:
      return MakeHull(LoadMesh(geometry.mesh_path, geometry.mesh_scale), store);
  }
  shape->setMargin(kShapeMargin);
  return shape;
}

RobotBodies BuildRobotBodies(const RobotModel& robot, const RobotFrameNames& names,
                             ShapeStore& store) {
  RobotBodies bodies;
  const std::string wheel_joint_names[2] = {names.left_wheel_joint, names.right_wheel_joint};
  for (int side = 0; side < 2; ++side) {
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      if (robot.joints[j].name == wheel_joint_names[side])
        bodies.wheel_joints[side] = static_cast<int>(j);
    }
    ThrowUnless(bodies.wheel_joints[side] >= 0,
                "robot '" + robot.name + "': no wheel joint '" + wheel_joint_names[side] + "'");
  }

  // Which group each link belongs to: follow joints from the root; a wheel joint starts a
  // wheel's group, every other joint keeps the parent's group.
  std::vector<int> group(robot.links.size(), -1);  // 0 base, 1 left wheel, 2 right wheel
  group[robot.FindLink(robot.root_link)] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      const RobotJoint& joint = robot.joints[j];
      const int parent = robot.FindLink(joint.parent_link);
      const int child = robot.FindLink(joint.child_link);
      if (group[parent] < 0 || group[child] >= 0) continue;
      group[child] = static_cast<int>(j) == bodies.wheel_joints[0]   ? 1
                     : static_cast<int>(j) == bodies.wheel_joints[1] ? 2
                                                                     : group[parent];
      changed = true;
    }
  }
  for (size_t i = 0; i < robot.links.size(); ++i) {
    ASL_DEMAND(group[i] >= 0);  // a URDF is a tree from its root
    (group[i] == 0 ? bodies.base : bodies.wheels[group[i] - 1])
        .links.push_back(static_cast<int>(i));
  }

  // Base: reference frame = root; body frame = root axes at the base's centre of mass.
  const auto X_RL = [&](int index) { return robot.LinkPoseInRoot(robot.links[index].name); };
  FuseInertia(robot, bodies.base.links, X_RL, bodies.base);
  bodies.base.shape = FuseShapes(robot, bodies.base.links, X_RL, bodies.base.X_FB, store);
  ThrowUnless(bodies.base.mass_kg > 0.0 && bodies.base.shape != nullptr,
              "robot '" + robot.name + "': the base needs mass and collision geometry");

  // Wheels: reference frame = the wheel link (joint) frame.
  for (int side = 0; side < 2; ++side) {
    FusedBody& wheel = bodies.wheels[side];
    const RobotJoint& joint = robot.joints[bodies.wheel_joints[side]];
    const Eigen::Isometry3d X_RW = robot.LinkPoseInRoot(joint.child_link);
    const auto X_WL = [&](int index) { return X_RW.inverse() * X_RL(index); };
    FuseInertia(robot, wheel.links, X_WL, wheel);
    // A sphere of the wheel's radius at its centre touches the floor in one point below the
    // axle. Bullet's cylinder on a plane touches at both rims, whose scrubbing while turning
    // cost 2.6% of the yaw rate (measured at v 0.1 m/s, omega pi/4 rad/s).
    // The wheel link's own collision geometry matters only for its radius (RobotModel).
    auto* sphere = store.Make<btSphereShape>(static_cast<btScalar>(robot.wheel_radius_m));
    if (wheel.p_Fcm.norm() < 1e-9) {
      wheel.shape = sphere;  // the usual case: the wheel's centre of mass on its axle
    } else {
      auto* contact = store.Make<btCompoundShape>(/*enableDynamicAabbTree=*/false);
      contact->addChildShape(ToBullet(wheel.X_FB.inverse()), sphere);
      wheel.shape = contact;
    }
    ThrowUnless(wheel.mass_kg > 0.0 && wheel.shape != nullptr,
                "robot '" + robot.name + "': wheel '" + joint.child_link +
                    "' needs mass and collision geometry");
    // Rolling without slip about axis a (root frame) at the wheel's contact point below its
    // centre moves the robot forward by a_y * r per rad.
    const Eigen::Vector3d axis_R = X_RW.linear() * joint.axis;
    bodies.forward_per_rad[side] = axis_R.y() * robot.wheel_radius_m;
    ThrowUnless(std::abs(axis_R.y()) > 0.9,
                "robot '" + robot.name + "': wheel joint '" + joint.name +
                    "' must turn about the robot's y axis (left-right)");
  }

  // The planar model: every link fused, shapes in the root frame.
  std::vector<int> all(robot.links.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  bodies.planar_shape = FuseShapes(robot, all, X_RL, Eigen::Isometry3d::Identity(), store);
  return bodies;
}

btTransform WallTransform(const Wall& wall) {
  const Eigen::Vector2d centre = 0.5 * (wall.start_m + wall.end_m);
  const Eigen::Vector2d along = wall.end_m - wall.start_m;
  return btTransform(
      btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(std::atan2(along.y(), along.x()))),
      btVector3(static_cast<btScalar>(centre.x()), static_cast<btScalar>(centre.y()),
                static_cast<btScalar>(0.5 * wall.height_m)));
}

std::vector<WorldPiece> BuildWorldPieces(const WorldSpec& world, ShapeStore& store) {
  std::vector<WorldPiece> pieces;
  for (size_t i = 0; i < world.walls.size(); ++i) {
    const Wall& wall = world.walls[i];
    const double length = (wall.end_m - wall.start_m).norm() + wall.thickness_m;
    auto* box = store.Make<btBoxShape>(
        ToBullet(Eigen::Vector3d(0.5 * length, 0.5 * wall.thickness_m, 0.5 * wall.height_m)));
    box->setMargin(kShapeMargin);
    pieces.push_back({.shape = box,
                      .kind = BodyKind::kWall,
                      .index = static_cast<int>(i),
                      .z_m = 0.5 * wall.height_m,
                      .moving = false,
                      .bounding_radius_m = std::hypot(0.5 * length, 0.5 * wall.thickness_m)});
  }
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& obstacle = world.obstacles[i];
    WorldPiece piece{.kind = BodyKind::kObstacle,
                     .index = static_cast<int>(i),
                     .moving = obstacle.motion.has_value()};
    switch (obstacle.shape.type) {
      case ShapeType::kBox: {
        const Eigen::Vector3d& size = obstacle.shape.box_size_m;
        piece.shape = store.Make<btBoxShape>(ToBullet(Eigen::Vector3d(0.5 * size)));
        piece.shape->setMargin(kShapeMargin);
        piece.z_m = 0.5 * size.z();
        piece.bounding_radius_m = 0.5 * std::hypot(size.x(), size.y());
        break;
      }
      case ShapeType::kCylinder: {
        const double r = obstacle.shape.radius_m;
        piece.shape = store.Make<btCylinderShapeZ>(
            ToBullet(Eigen::Vector3d(r, r, 0.5 * obstacle.shape.height_m)));
        piece.shape->setMargin(kShapeMargin);
        piece.z_m = 0.5 * obstacle.shape.height_m;
        piece.bounding_radius_m = r;
        break;
      }
      case ShapeType::kMesh: {
        const TriangleMesh mesh =
            LoadMesh(ResolveAssetPath(world, obstacle.shape.mesh_path), obstacle.shape.mesh_scale);
        for (const Eigen::Vector3f& v : mesh.vertices) {
          piece.bounding_radius_m =
              std::max(piece.bounding_radius_m, std::hypot(double{v.x()}, double{v.y()}));
        }
        if (piece.moving) {
          // A kinematic body needs a convex shape against the robot's compound.
          piece.shape = MakeHull(mesh, store);
        } else {
          auto triangles = std::make_unique<btTriangleMesh>(/*use32bitIndices=*/true,
                                                            /*use4componentVertices=*/false);
          for (const auto& t : mesh.triangles) {
            const Eigen::Vector3f& a = mesh.vertices[t[0]];
            const Eigen::Vector3f& b = mesh.vertices[t[1]];
            const Eigen::Vector3f& c = mesh.vertices[t[2]];
            triangles->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                                   btVector3(c.x(), c.y(), c.z()));
          }
          auto* shape = store.Make<btBvhTriangleMeshShape>(triangles.get(),
                                                           /*useQuantizedAabbCompression=*/true);
          shape->setMargin(kShapeMargin);
          piece.shape = shape;
          store.meshes.push_back(std::move(triangles));
        }
        piece.z_m = 0.0;
        break;
      }
    }
    pieces.push_back(piece);
  }
  return pieces;
}

}  // namespace asl::sim::internal
