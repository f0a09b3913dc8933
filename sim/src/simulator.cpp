#include "sim/simulator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "common/assert.h"
#include "common/error.h"
#include "sim/world_io.h"

#include "bullet_builder.h"

namespace asl::sim {
namespace {

using internal::BodyKind;
using internal::FromBullet;
using internal::FusedBody;
using internal::ToBullet;

constexpr double kGravity_mps2 = 9.81;
constexpr btScalar kWallFriction = 0.5f;
constexpr btScalar kFloorFriction = 1.0f;
// The wheel-speed PI loop (wheeled model): integral gain and anti-windup limit.
constexpr double kWheelIntegralGain_per_s = 20.0;
constexpr double kWheelIntegralLimit_rad = 0.2;

BodyKind KindOf(const btCollisionObject* object) {
  return static_cast<BodyKind>(object->getUserIndex());
}

void Tag(btCollisionObject& object, BodyKind kind, int index) {
  object.setUserIndex(static_cast<int>(kind));
  object.setUserIndex2(index);
}

// a (+) b: b given in a's frame, composed onto a.
Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta);
  const double s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, WrapAngle(a.theta + b.theta)};
}

// The pose of `to` in the frame of `from`.
Pose2 Between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.theta);
  const double s = std::sin(from.theta);
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(to.theta - from.theta)};
}

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void Require(bool condition, const std::string& field, const std::string& rule, double got) {
  ThrowUnless(condition, "SimulatorOptions." + field + ": " + rule + " (got " + Number(got) + ")");
}

int ValidateOptions(const SimulatorOptions& o) {
  Require(o.physics_step_s > 0.0 && std::isfinite(o.physics_step_s), "physics_step_s",
          "must be > 0, usually 1/240 s", o.physics_step_s);
  Require(o.control_period_s > 0.0 && std::isfinite(o.control_period_s), "control_period_s",
          "must be > 0, usually 0.2 s", o.control_period_s);
  const double ratio = o.control_period_s / o.physics_step_s;
  const long long substeps = std::llround(ratio);
  Require(substeps >= 1 && std::abs(ratio - static_cast<double>(substeps)) < 1e-6,
          "control_period_s",
          "must be a whole multiple of physics_step_s = " + Number(o.physics_step_s),
          o.control_period_s);
  Require(std::isfinite(o.v_min_mps), "v_min_mps", "must be finite", o.v_min_mps);
  Require(std::isfinite(o.v_max_mps) && o.v_max_mps >= o.v_min_mps, "v_max_mps",
          "must be finite and >= v_min_mps", o.v_max_mps);
  Require(std::isfinite(o.omega_max_radps) && o.omega_max_radps >= 0.0, "omega_max_radps",
          "must be finite and >= 0", o.omega_max_radps);
  Require(o.max_linear_accel_mps2 >= 0.0, "max_linear_accel_mps2",
          "must be >= 0 (0 or infinity: no limit)", o.max_linear_accel_mps2);
  Require(o.max_angular_accel_radps2 >= 0.0, "max_angular_accel_radps2",
          "must be >= 0 (0 or infinity: no limit)", o.max_angular_accel_radps2);
  const OdometryNoise& n = o.odometry_noise;
  for (const auto& [name, value] :
       {std::pair{"odometry_noise.translation_per_m", n.translation_per_m},
        std::pair{"odometry_noise.translation_per_rad", n.translation_per_rad},
        std::pair{"odometry_noise.rotation_per_rad", n.rotation_per_rad},
        std::pair{"odometry_noise.rotation_per_m", n.rotation_per_m}}) {
    Require(std::isfinite(value) && value >= 0.0, name, "must be finite and >= 0", value);
  }
  Require(std::isfinite(o.contact_distance_m) && o.contact_distance_m >= 0.0, "contact_distance_m",
          "must be finite and >= 0, usually 0.002 m", o.contact_distance_m);
  Require(std::isfinite(o.max_wheel_torque_nm) && o.max_wheel_torque_nm > 0.0,
          "max_wheel_torque_nm", "must be finite and > 0", o.max_wheel_torque_nm);
  Require(std::isfinite(o.wheel_friction) && o.wheel_friction >= 0.0, "wheel_friction",
          "must be finite and >= 0", o.wheel_friction);
  Require(o.max_tilt_rad > 0.0 && o.max_tilt_rad <= M_PI, "max_tilt_rad", "must be in (0, pi]",
          o.max_tilt_rad);
  Require(o.spawn_attempts >= 1, "spawn_attempts", "must be >= 1", o.spawn_attempts);
  Require(o.solver_iterations >= 1 && o.solver_iterations <= 1000, "solver_iterations",
          "must be in [1, 1000], usually 10", o.solver_iterations);
  return static_cast<int>(substeps);
}

// Moves `current` towards `target` by at most max_rate * dt (no limit when max_rate is 0 or
// infinite).
double Approach(double current, double target, double max_rate, double dt) {
  if (!(max_rate > 0.0) || std::isinf(max_rate)) return target;
  const double step = max_rate * dt;
  return current + std::clamp(target - current, -step, step);
}

// The exact diff-drive arc from `pose` at (v, omega) for dt.
Pose2 Integrate(const Pose2& pose, double v, double omega, double dt) {
  const double theta1 = pose.theta + omega * dt;
  if (std::abs(omega) < 1e-9) {
    return {pose.x + v * dt * std::cos(pose.theta), pose.y + v * dt * std::sin(pose.theta),
            WrapAngle(theta1)};
  }
  const double radius = v / omega;
  return {pose.x + radius * (std::sin(theta1) - std::sin(pose.theta)),
          pose.y - radius * (std::cos(theta1) - std::cos(pose.theta)), WrapAngle(theta1)};
}

btTransform PlanarTransform(const Pose2& pose, double z_m) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(pose.theta)),
                     btVector3(static_cast<btScalar>(pose.x), static_cast<btScalar>(pose.y),
                               static_cast<btScalar>(z_m)));
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Collects the deepest robot contact closer than max_distance against walls and obstacles.
struct ContactFinder : btCollisionWorld::ContactResultCallback {
  double max_distance_m = 0.0;
  bool static_only = false;  ///< spawn probes: only walls and static obstacles
  bool found = false;
  double depth_m = 0.0;
  Contact contact;

  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    const BodyKind kind = KindOf(object);
    if (kind != BodyKind::kWall && kind != BodyKind::kObstacle) return false;
    return !static_only || object->isStaticObject();
  }

  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* wrap0, int, int,
                           const btCollisionObjectWrapper* wrap1, int, int) override {
    const bool robot_is_0 = KindOf(wrap1->getCollisionObject()) == BodyKind::kWall ||
                            KindOf(wrap1->getCollisionObject()) == BodyKind::kObstacle;
    Record(point, robot_is_0,
           robot_is_0 ? wrap1->getCollisionObject() : wrap0->getCollisionObject());
    return 0;
  }

  // `robot_is_a`: the robot is the manifold's body A (the normal on B points towards it).
  void Record(const btManifoldPoint& point, bool robot_is_a, const btCollisionObject* other) {
    const double distance = point.getDistance();
    if (distance >= max_distance_m) return;
    if (found && distance >= depth_m) return;
    found = true;
    depth_m = distance;
    const btVector3& on_robot =
        robot_is_a ? point.getPositionWorldOnA() : point.getPositionWorldOnB();
    const btVector3 normal = robot_is_a ? point.m_normalWorldOnB : -point.m_normalWorldOnB;
    contact.point_W = Eigen::Vector2d(on_robot.x(), on_robot.y());
    const Eigen::Vector2d n(normal.x(), normal.y());
    contact.normal_W = n.norm() > 1e-9 ? Eigen::Vector2d(n.normalized()) : Eigen::Vector2d::Zero();
    contact.wall_index = KindOf(other) == BodyKind::kWall ? other->getUserIndex2() : -1;
    contact.obstacle_index = KindOf(other) == BodyKind::kObstacle ? other->getUserIndex2() : -1;
  }
};

struct CandidateCollector : btBroadphaseAabbCallback {
  std::vector<btCollisionObject*>* candidates = nullptr;
  bool process(const btBroadphaseProxy* proxy) override {
    candidates->push_back(static_cast<btCollisionObject*>(proxy->m_clientObject));
    return true;
  }
};

}  // namespace

namespace internal {

/// What both the Simulator and the physics-only baseline are built from.
struct Model {
  WorldSpec world;
  RobotModel robot;
  SimulatorOptions options;
  int substeps = 1;
  ShapeStore store;
  std::vector<WorldPiece> pieces;
  RobotBodies bodies;
  /// The floor: a slab whose top is z = 0, covering the bounds with 5 m to spare. Not an
  /// infinite plane: the plane's unbounded AABB would make Bullet test every child of the
  /// robot's compound (plates, Kinect...) against it each substep; a slab's AABB culls them.
  btBoxShape* floor_shape = nullptr;
  btTransform floor_pose;

  Model(const WorldSpec& world_in, const RobotModel& robot_in, const SimulatorOptions& options_in)
      : world(world_in), robot(robot_in), options(options_in) {
    // A spec built in code passes the rules of a world file (walls of non-zero length,
    // paths of two waypoints or more...), so nothing below meets a degenerate shape.
    ValidateWorld(world, "world '" + world.name + "'");
    substeps = ValidateOptions(options);
    pieces = BuildWorldPieces(world, store);
    bodies = BuildRobotBodies(robot, options.frame_names, store);
    const Eigen::Vector2d centre = 0.5 * (world.bounds.min_m + world.bounds.max_m);
    const Eigen::Vector2d half =
        0.5 * (world.bounds.max_m - world.bounds.min_m) + Eigen::Vector2d::Constant(5.0);
    floor_shape = store.Make<btBoxShape>(ToBullet(Eigen::Vector3d(half.x(), half.y(), 0.5)));
    floor_shape->setMargin(internal::kShapeMargin);
    floor_pose = btTransform(btQuaternion::getIdentity(),
                             ToBullet(Eigen::Vector3d(centre.x(), centre.y(), -0.5)));
  }

  Pose2 PieceObstaclePose(int obstacle, double time_s, const std::vector<double>& offsets) const {
    return ObstaclePoseAt(world.obstacles[obstacle], time_s + offsets[obstacle]);
  }

  btTransform PieceTransform(const WorldPiece& piece, double time_s,
                             const std::vector<double>& offsets) const {
    if (piece.kind == BodyKind::kWall) return WallTransform(world.walls[piece.index]);
    return PlanarTransform(PieceObstaclePose(piece.index, time_s, offsets), piece.z_m);
  }
};

/// Walls and obstacles in a collision-only world: the planar model's contact queries and the
/// spawn probes. Moving obstacles are posed on demand.
struct QueryWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // one per piece
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};
  std::vector<btCollisionObject*> candidates;

  QueryWorld(const Model& model, const std::vector<double>& offsets) {
    for (const WorldPiece& piece : model.pieces) {
      auto object = std::make_unique<btCollisionObject>();
      object->setCollisionShape(piece.shape);
      object->setWorldTransform(model.PieceTransform(piece, 0.0, offsets));
      if (piece.moving) {  // kinematic, and not static: spawn probes skip it
        object->setCollisionFlags(
            (object->getCollisionFlags() & ~btCollisionObject::CF_STATIC_OBJECT) |
            btCollisionObject::CF_KINEMATIC_OBJECT);
      }
      Tag(*object, piece.kind, piece.index);
      world.addCollisionObject(object.get());
      objects.push_back(std::move(object));
    }
  }
  ~QueryWorld() {
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }

  void PoseMoving(const Model& model, double time_s, const std::vector<double>& offsets) {
    for (size_t i = 0; i < model.pieces.size(); ++i) {
      if (!model.pieces[i].moving) continue;
      objects[i]->setWorldTransform(model.PieceTransform(model.pieces[i], time_s, offsets));
      world.updateSingleAabb(objects[i].get());
    }
  }

  // The deepest contact of `probe` (posed) closer than finder.max_distance_m, into `finder`.
  void Query(btCollisionObject& probe, ContactFinder& finder) {
    btVector3 aabb_min;
    btVector3 aabb_max;
    probe.getCollisionShape()->getAabb(probe.getWorldTransform(), aabb_min, aabb_max);
    const btVector3 pad(static_cast<btScalar>(finder.max_distance_m),
                        static_cast<btScalar>(finder.max_distance_m),
                        static_cast<btScalar>(finder.max_distance_m));
    candidates.clear();
    CandidateCollector collector;
    collector.candidates = &candidates;
    broadphase.aabbTest(aabb_min - pad, aabb_max + pad, collector);
    // Deterministic order whatever the tree's history: by kind, then index.
    std::sort(candidates.begin(), candidates.end(),
              [](const btCollisionObject* a, const btCollisionObject* b) {
                return std::pair(a->getUserIndex(), a->getUserIndex2()) <
                       std::pair(b->getUserIndex(), b->getUserIndex2());
              });
    finder.m_closestDistanceThreshold = static_cast<btScalar>(finder.max_distance_m);
    for (btCollisionObject* candidate : candidates) {
      if (!finder.needsCollision(candidate->getBroadphaseHandle())) continue;
      world.contactPairTest(&probe, candidate, finder);
    }
  }
};

/// The wheeled model's Bullet world: floor, walls, obstacles (moving ones kinematic) and the
/// robot's multibody with wheel motors. Rebuilt on Reset and SetState.
struct WheeledWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // floor, then one per piece
  std::unique_ptr<btMultiBody> multibody;
  std::unique_ptr<btMultiBodyLinkCollider> colliders[3];  // base, left, right
  std::unique_ptr<btMultiBodyJointMotor> motors[2];
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_origins;

  WheeledWorld(const Model& model, double time_s, const std::vector<double>& offsets,
               const State& state) {
    const SimulatorOptions& options = model.options;
    world.setGravity(btVector3(0, 0, static_cast<btScalar>(-kGravity_mps2)));
    world.getSolverInfo().m_numIterations = options.solver_iterations;

    // Floor, walls, obstacles.
    auto floor = std::make_unique<btCollisionObject>();
    floor->setCollisionShape(model.floor_shape);
    floor->setWorldTransform(model.floor_pose);
    floor->setFriction(kFloorFriction);
    Tag(*floor, BodyKind::kFloor, -1);
    world.addCollisionObject(floor.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    objects.push_back(std::move(floor));
    for (const WorldPiece& piece : model.pieces) {
      const btTransform pose = model.PieceTransform(piece, time_s, offsets);
      if (piece.moving) {
        auto body = std::make_unique<btRigidBody>(
            btRigidBody::btRigidBodyConstructionInfo(0, nullptr, piece.shape));
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
        body->setActivationState(DISABLE_DEACTIVATION);
        body->setWorldTransform(pose);
        body->setInterpolationWorldTransform(pose);
        body->setFriction(kWallFriction);
        Tag(*body, piece.kind, piece.index);
        world.addRigidBody(body.get());
        objects.push_back(std::move(body));
      } else {
        auto object = std::make_unique<btCollisionObject>();
        object->setCollisionShape(piece.shape);
        object->setWorldTransform(pose);
        object->setFriction(kWallFriction);
        Tag(*object, piece.kind, piece.index);
        world.addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter,
                                 btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
        objects.push_back(std::move(object));
      }
    }

    // The robot: base and two wheels on revolute joints (see BuildRobotBodies).
    const RobotBodies& bodies = model.bodies;
    const Eigen::Isometry3d& X_RB = bodies.base.X_FB;  // base body frame in the root
    multibody = std::make_unique<btMultiBody>(2, static_cast<btScalar>(bodies.base.mass_kg),
                                              ToBullet(bodies.base.principal_inertia_kgm2),
                                              /*fixedBase=*/false, /*canSleep=*/false);
    for (int side = 0; side < 2; ++side) {
      // Joint frame W (the wheel link), wheel body frame C; the joint turns about W's origin.
      const FusedBody& wheel = bodies.wheels[side];
      const RobotJoint& joint = model.robot.joints[bodies.wheel_joints[side]];
      const Eigen::Isometry3d X_RW = model.robot.LinkPoseInRoot(joint.child_link);
      const Eigen::Isometry3d& X_WC = wheel.X_FB;
      const Eigen::Matrix3d R_BC = X_RB.linear().transpose() * X_RW.linear() * X_WC.linear();
      const Eigen::Quaterniond q_CB(R_BC.transpose());  // rotates parent (B) coords into C's
      multibody->setupRevolute(
          side, static_cast<btScalar>(wheel.mass_kg), ToBullet(wheel.principal_inertia_kgm2),
          /*parent=*/-1,
          btQuaternion(static_cast<btScalar>(q_CB.x()), static_cast<btScalar>(q_CB.y()),
                       static_cast<btScalar>(q_CB.z()), static_cast<btScalar>(q_CB.w())),
          ToBullet(Eigen::Vector3d(X_WC.linear().transpose() * joint.axis)),
          ToBullet(Eigen::Vector3d(X_RB.linear().transpose() *
                                   (X_RW.translation() - X_RB.translation()))),
          ToBullet(Eigen::Vector3d(X_WC.linear().transpose() * X_WC.translation())),
          /*disableParentCollision=*/true);
    }
    multibody->finalizeMultiDof();
    multibody->setLinearDamping(0);
    multibody->setAngularDamping(0);
    multibody->setHasSelfCollision(false);
    multibody->setBasePos(ToBullet(state.p_WBcm));
    multibody->setWorldToBaseRot(btQuaternion(
        static_cast<btScalar>(-state.q_WB.x()), static_cast<btScalar>(-state.q_WB.y()),
        static_cast<btScalar>(-state.q_WB.z()), static_cast<btScalar>(state.q_WB.w())));
    multibody->setBaseVel(ToBullet(state.v_WBcm));
    multibody->setBaseOmega(ToBullet(state.w_WB));
    for (int side = 0; side < 2; ++side) {
      multibody->setJointPos(side, static_cast<btScalar>(state.wheel_angle_rad[side]));
      multibody->setJointVel(side, static_cast<btScalar>(state.wheel_rate_radps[side]));
    }
    world.addMultiBody(multibody.get());

    for (int link = -1; link < 2; ++link) {
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), link);
      collider->setCollisionShape(link < 0 ? bodies.base.shape : bodies.wheels[link].shape);
      // The base carries the casters: frictionless. The wheels grip.
      collider->setFriction(link < 0 ? 0.0f : static_cast<btScalar>(options.wheel_friction));
      Tag(*collider, BodyKind::kRobot, link);
      world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                               btBroadphaseProxy::AllFilter);
      if (link < 0) {
        multibody->setBaseCollider(collider.get());
      } else {
        multibody->getLink(link).m_collider = collider.get();
      }
      colliders[link + 1] = std::move(collider);
    }
    multibody->updateCollisionObjectWorldTransforms(scratch_rotations, scratch_origins);

    const btScalar max_impulse =
        static_cast<btScalar>(options.max_wheel_torque_nm * options.physics_step_s);
    for (int side = 0; side < 2; ++side) {
      motors[side] =
          std::make_unique<btMultiBodyJointMotor>(multibody.get(), side, 0, 0.0f, max_impulse);
      world.addMultiBodyConstraint(motors[side].get());
    }
  }

  ~WheeledWorld() {
    for (auto& motor : motors) world.removeMultiBodyConstraint(motor.get());
    for (auto& collider : colliders) world.removeCollisionObject(collider.get());
    world.removeMultiBody(multibody.get());
    for (auto& object : objects) world.removeCollisionObject(object.get());
  }

  // The moving obstacles' poses at the end of the coming substep; Bullet derives their
  // velocities from the previous poses.
  void PoseMoving(const Model& model, double time_s, const std::vector<double>& offsets) {
    for (size_t i = 0; i < model.pieces.size(); ++i) {
      if (model.pieces[i].moving) {
        objects[i + 1]->setWorldTransform(model.PieceTransform(model.pieces[i], time_s, offsets));
      }
    }
  }

  void ScanContacts(ContactFinder& finder) {
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      const bool robot_a = KindOf(a) == BodyKind::kRobot;
      const bool robot_b = KindOf(b) == BodyKind::kRobot;
      if (robot_a == robot_b) continue;  // neither, or the robot with itself
      const btCollisionObject* other = robot_a ? b : a;
      if (KindOf(other) != BodyKind::kWall && KindOf(other) != BodyKind::kObstacle) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        finder.Record(manifold->getContactPoint(p), robot_a, other);
      }
    }
  }

  Eigen::Isometry3d BaseCmPose() const {
    const btQuaternion& q_BW = multibody->getWorldToBaseRot();
    Eigen::Isometry3d X_WBcm = Eigen::Isometry3d::Identity();
    X_WBcm.linear() =
        Eigen::Quaterniond(q_BW.w(), -q_BW.x(), -q_BW.y(), -q_BW.z()).toRotationMatrix();
    X_WBcm.translation() = FromBullet(multibody->getBasePos());
    return X_WBcm;
  }
};

}  // namespace internal

using internal::Model;
using internal::QueryWorld;
using internal::WheeledWorld;

struct Simulator::Impl {
  Model model;
  std::unique_ptr<QueryWorld> query;
  std::unique_ptr<WheeledWorld> wheeled;
  btCollisionObject planar_robot;  // the fused planar body; never added to a world
  btCollisionObject spawn_probe;
  std::unique_ptr<btCylinderShapeZ> spawn_shape;

  // What evolves (the planar model keeps the robot here; the wheeled one in `wheeled`).
  int64_t substep_count = 0;
  Pose2 X_WR;
  Pose2 odometry;
  double v_mps = 0.0;
  double omega_radps = 0.0;
  std::array<double, 2> wheel_integral_rad{0.0, 0.0};  // the wheel-speed loop's state
  std::vector<double> offsets;
  std::mt19937_64 rng;

  Impl(const WorldSpec& world, const RobotModel& robot, const SimulatorOptions& options)
      : model(world, robot, options), offsets(world.obstacles.size(), 0.0) {
    query = std::make_unique<QueryWorld>(model, offsets);
    planar_robot.setCollisionShape(model.bodies.planar_shape);
    Tag(planar_robot, BodyKind::kRobot, -1);
    const double probe_radius =
        model.robot.footprint_radius_m + model.world.robot_start.min_clearance_m;
    spawn_shape = std::make_unique<btCylinderShapeZ>(
        btVector3(static_cast<btScalar>(probe_radius), static_cast<btScalar>(probe_radius), 0.5f));
    spawn_shape->setMargin(internal::kShapeMargin);
    spawn_probe.setCollisionShape(spawn_shape.get());
    Tag(spawn_probe, BodyKind::kRobot, -1);
  }

  double time_s() const {
    return static_cast<double>(substep_count) * model.options.physics_step_s;
  }
  bool is_wheeled() const { return model.options.drive_model == DriveModel::kWheeled; }

  Pose2 TruePose() const {
    if (!is_wheeled()) return X_WR;
    const Eigen::Isometry3d X_WB = Pose3d();
    const Eigen::Matrix3d& R = X_WB.linear();
    return {X_WB.translation().x(), X_WB.translation().y(), std::atan2(R(1, 0), R(0, 0))};
  }

  Eigen::Isometry3d Pose3d() const {
    if (!is_wheeled()) return ToIsometry(X_WR);
    return wheeled->BaseCmPose() * model.bodies.base.X_FB.inverse();
  }

  // Is the robot's spawn disc (footprint + clearance) free of walls and obstacles, and of the
  // paths of moving obstacles?
  bool SpawnIsFree(const Eigen::Vector2d& p) {
    const double radius = model.robot.footprint_radius_m + model.world.robot_start.min_clearance_m;
    for (const internal::WorldPiece& piece : model.pieces) {
      if (!piece.moving) continue;
      const Motion& motion = *model.world.obstacles[piece.index].motion;
      const auto& w = motion.waypoints_m;
      const size_t segments = motion.mode == PathMode::kLoop ? w.size() : w.size() - 1;
      for (size_t s = 0; s < segments; ++s) {
        if (DistanceToSegment(p, w[s], w[(s + 1) % w.size()]) < radius + piece.bounding_radius_m) {
          return false;
        }
      }
    }
    // The probe stands 2 cm above the floor, 1 m tall.
    spawn_probe.setWorldTransform(PlanarTransform({p.x(), p.y(), 0.0}, 0.52));
    ContactFinder finder;
    finder.static_only = true;
    finder.max_distance_m = 0.0;
    query->Query(spawn_probe, finder);
    return !finder.found;
  }

  Pose2 SampleSpawn() {
    const RobotStart& start = model.world.robot_start;
    const double radius = model.robot.footprint_radius_m + start.min_clearance_m;
    const Eigen::Vector2d lo =
        start.region_min_m.cwiseMax(model.world.bounds.min_m + Eigen::Vector2d::Constant(radius));
    const Eigen::Vector2d hi =
        start.region_max_m.cwiseMin(model.world.bounds.max_m - Eigen::Vector2d::Constant(radius));
    const std::string where = "world '" + model.world.name + "': robot_start: ";
    ThrowUnless((lo.array() <= hi.array()).all(),
                where +
                    "the spawn region leaves no room for the robot inside the bounds (it "
                    "needs " +
                    Number(radius) + " m from the bounds); enlarge the region");
    std::uniform_real_distribution<double> x(lo.x(), hi.x());
    std::uniform_real_distribution<double> y(lo.y(), hi.y());
    std::uniform_real_distribution<double> theta(-M_PI, M_PI);
    for (int attempt = 0; attempt < model.options.spawn_attempts; ++attempt) {
      const Eigen::Vector2d p(x(rng), y(rng));
      const double heading = theta(rng);
      if (SpawnIsFree(p)) return {p.x(), p.y(), heading};
    }
    throw InputError(where + "no collision-free spawn found in " +
                     std::to_string(model.options.spawn_attempts) +
                     " tries (the robot needs a free disc of radius " + Number(radius) +
                     " m; enlarge the region, move obstacles, or lower min_clearance)");
  }

  void Start(uint64_t seed, const std::optional<Pose2>& fixed_pose) {
    rng.seed(seed);
    substep_count = 0;
    v_mps = 0.0;
    omega_radps = 0.0;
    wheel_integral_rad = {0.0, 0.0};
    std::fill(offsets.begin(), offsets.end(), 0.0);
    if (model.options.randomize_obstacle_phases) {
      for (size_t i = 0; i < offsets.size(); ++i) {
        const Obstacle& obstacle = model.world.obstacles[i];
        if (!obstacle.motion) continue;
        offsets[i] =
            std::uniform_real_distribution<double>(0.0, MotionPeriod(*obstacle.motion))(rng);
      }
    }
    query->PoseMoving(model, 0.0, offsets);
    Pose2 spawn;
    if (fixed_pose) {
      spawn = *fixed_pose;
    } else if (model.world.robot_start.pose) {
      spawn = *model.world.robot_start.pose;
    } else {
      spawn = SampleSpawn();
    }
    ThrowUnless(std::isfinite(spawn.x) && std::isfinite(spawn.y) && std::isfinite(spawn.theta),
                "Simulator::Reset: the start pose must be finite");
    spawn.theta = WrapAngle(spawn.theta);
    X_WR = spawn;
    if (is_wheeled()) {
      State state = InitialWheeledState(spawn);
      wheeled.reset();
      wheeled = std::make_unique<WheeledWorld>(model, 0.0, offsets, state);
    }
    // The spawn as the physics holds it (Bullet rounds the wheeled model's pose to floats).
    odometry = TruePose();
  }

  State InitialWheeledState(const Pose2& spawn) const {
    State state;
    // Through Bullet's single precision, so the stored doubles are what Bullet holds.
    const btTransform X_WBcm = PlanarTransform(spawn, 0.0) * ToBullet(model.bodies.base.X_FB);
    state.p_WBcm = FromBullet(X_WBcm.getOrigin());
    const btQuaternion q = X_WBcm.getRotation();
    state.q_WB = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
    return state;
  }

  StepResult Step(const VelocityCommand& command) {
    ThrowUnless(std::isfinite(command.v_mps) && std::isfinite(command.omega_radps),
                "Simulator::Step: the command must be finite (got v " + Number(command.v_mps) +
                    ", omega " + Number(command.omega_radps) + ")");
    const SimulatorOptions& o = model.options;
    const double v_target = std::clamp(command.v_mps, o.v_min_mps, o.v_max_mps);
    const double omega_target =
        std::clamp(command.omega_radps, -o.omega_max_radps, o.omega_max_radps);
    const Pose2 before = TruePose();
    StepResult result =
        is_wheeled() ? StepWheeled(v_target, omega_target) : StepPlanar(v_target, omega_target);
    const Pose2 after = TruePose();
    if (!std::isfinite(after.x) || !std::isfinite(after.y) || !std::isfinite(after.theta)) {
      result.failure = true;
      return result;
    }
    if (is_wheeled()) {
      const double tilt = std::acos(std::clamp(Pose3d().linear()(2, 2), -1.0, 1.0));
      if (tilt > o.max_tilt_rad) result.failure = true;
    }
    UpdateOdometry(before, after);
    return result;
  }

  StepResult StepPlanar(double v_target, double omega_target) {
    const SimulatorOptions& o = model.options;
    const double dt = o.physics_step_s;
    const double period = o.control_period_s;
    // Could the robot come within contact distance of anything during this step? Its centre
    // stays within `reach` of where it starts; every shape stays inside its bounding disc
    // (moved by at most speed * period for moving obstacles). If no disc comes near, no
    // substep can touch anything and the contact queries are skipped: exact, and cheap.
    const double reach = std::max(std::abs(v_mps), std::abs(v_target)) * period;
    const double robot_radius = model.robot.footprint_radius_m + 0.01 + o.contact_distance_m;
    const Eigen::Vector2d p0(X_WR.x, X_WR.y);
    bool near = false;
    for (const internal::WorldPiece& piece : model.pieces) {
      if (piece.kind == BodyKind::kWall) {
        // A wall's box lies within half its thickness (and a corner's rounding, covered by
        // taking the whole thickness) of its centre line extended by half a thickness.
        const Wall& wall = model.world.walls[piece.index];
        const Eigen::Vector2d along = (wall.end_m - wall.start_m).normalized();
        const Eigen::Vector2d a = wall.start_m - 0.5 * wall.thickness_m * along;
        const Eigen::Vector2d b = wall.end_m + 0.5 * wall.thickness_m * along;
        if (DistanceToSegment(p0, a, b) <= robot_radius + reach + wall.thickness_m) near = true;
        continue;
      }
      const Obstacle& obstacle = model.world.obstacles[piece.index];
      const Pose2 pose = model.PieceObstaclePose(piece.index, time_s(), offsets);
      double radius = piece.bounding_radius_m;
      if (obstacle.motion) radius += obstacle.motion->speed_mps * period;
      if (std::hypot(p0.x() - pose.x, p0.y() - pose.y) <= robot_radius + reach + radius) {
        near = true;
      }
    }

    StepResult result;
    for (int s = 0; s < model.substeps; ++s) {
      v_mps = Approach(v_mps, v_target, o.max_linear_accel_mps2, dt);
      omega_radps = Approach(omega_radps, omega_target, o.max_angular_accel_radps2, dt);
      const Pose2 next = Integrate(X_WR, v_mps, omega_radps, dt);
      ++substep_count;
      if (!near) {
        X_WR = next;
        continue;
      }
      query->PoseMoving(model, time_s(), offsets);
      planar_robot.setWorldTransform(PlanarTransform(next, 0.0));
      ContactFinder finder;
      finder.max_distance_m = o.contact_distance_m;
      query->Query(planar_robot, finder);
      if (!finder.found) {
        X_WR = next;
        continue;
      }
      // Blocked: the robot stays at its last free pose.
      if (!result.collision) result.contact = finder.contact;
      result.collision = true;
    }
    return result;
  }

  StepResult StepWheeled(double v_target, double omega_target) {
    const SimulatorOptions& o = model.options;
    const double dt = o.physics_step_s;
    const double half_track = 0.5 * model.robot.wheel_separation_m;
    StepResult result;
    for (int s = 0; s < model.substeps; ++s) {
      v_mps = Approach(v_mps, v_target, o.max_linear_accel_mps2, dt);
      omega_radps = Approach(omega_radps, omega_target, o.max_angular_accel_radps2, dt);
      const double wheel_speed_mps[2] = {v_mps - omega_radps * half_track,
                                         v_mps + omega_radps * half_track};
      // The wheel-speed loop of the Kobuki's firmware, as a PI: Bullet's velocity motor alone
      // ends a few tenths of a percent off its target (the solver's 10 iterations share the
      // correction with the contacts), so the integral of the rate error trims its target.
      for (int side = 0; side < 2; ++side) {
        const double target_radps = wheel_speed_mps[side] / model.bodies.forward_per_rad[side];
        const double error_radps = target_radps - wheeled->multibody->getJointVel(side);
        wheel_integral_rad[side] = std::clamp(wheel_integral_rad[side] + error_radps * dt,
                                              -kWheelIntegralLimit_rad, kWheelIntegralLimit_rad);
        wheeled->motors[side]->setVelocityTarget(static_cast<btScalar>(
            target_radps + kWheelIntegralGain_per_s * wheel_integral_rad[side]));
      }
      ++substep_count;
      wheeled->PoseMoving(model, time_s(), offsets);
      wheeled->world.stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
      ContactFinder finder;
      finder.max_distance_m = o.contact_distance_m;
      wheeled->ScanContacts(finder);
      if (finder.found) {
        if (!result.collision) result.contact = finder.contact;
        result.collision = true;
      }
    }
    return result;
  }

  void UpdateOdometry(const Pose2& before, const Pose2& after) {
    const Pose2 u = Between(before, after);
    const OdometryNoise& n = model.options.odometry_noise;
    const double translation = std::hypot(u.x, u.y);
    const double rotation = std::abs(u.theta);
    const double sigma_xy = n.translation_per_m * translation + n.translation_per_rad * rotation;
    const double sigma_theta = n.rotation_per_rad * rotation + n.rotation_per_m * translation;
    // A fresh distribution per step: its cached second value must not outlive the step, or a
    // state restored from the generator alone would draw differently.
    std::normal_distribution<double> normal(0.0, 1.0);
    const double nx = normal(rng);
    const double ny = normal(rng);
    const double ntheta = normal(rng);
    odometry = Compose(odometry,
                       {u.x + sigma_xy * nx, u.y + sigma_xy * ny, u.theta + sigma_theta * ntheta});
  }

  State GetState() const {
    State state;
    state.time_s = time_s();
    state.X_WR = TruePose();
    state.odometry = odometry;
    state.v_mps = v_mps;
    state.omega_radps = omega_radps;
    state.obstacle_time_offsets_s = offsets;
    state.rng = rng;
    if (is_wheeled()) {
      const btMultiBody& mb = *wheeled->multibody;
      state.p_WBcm = FromBullet(mb.getBasePos());
      const btQuaternion& q_BW = mb.getWorldToBaseRot();
      state.q_WB = Eigen::Quaterniond(q_BW.w(), -q_BW.x(), -q_BW.y(), -q_BW.z());
      state.v_WBcm = FromBullet(mb.getBaseVel());
      state.w_WB = FromBullet(mb.getBaseOmega());
      for (int side = 0; side < 2; ++side) {
        state.wheel_angle_rad[side] = mb.getJointPos(side);
        state.wheel_rate_radps[side] = mb.getJointVel(side);
      }
      state.wheel_speed_integral_rad = wheel_integral_rad;
    }
    return state;
  }

  void SetState(const State& state) {
    ThrowUnless(state.obstacle_time_offsets_s.size() == model.world.obstacles.size(),
                "Simulator::SetState: the state has " +
                    std::to_string(state.obstacle_time_offsets_s.size()) +
                    " obstacle offsets but the world has " +
                    std::to_string(model.world.obstacles.size()) +
                    " obstacles (a state of another world?)");
    ThrowUnless(std::isfinite(state.time_s) && state.time_s >= 0.0 && std::isfinite(state.X_WR.x) &&
                    std::isfinite(state.X_WR.y) && std::isfinite(state.X_WR.theta) &&
                    std::isfinite(state.v_mps) && std::isfinite(state.omega_radps),
                "Simulator::SetState: the state is not finite");
    substep_count = std::llround(state.time_s / model.options.physics_step_s);
    X_WR = state.X_WR;
    odometry = state.odometry;
    v_mps = state.v_mps;
    omega_radps = state.omega_radps;
    offsets = state.obstacle_time_offsets_s;
    rng = state.rng;
    wheel_integral_rad = state.wheel_speed_integral_rad;
    query->PoseMoving(model, time_s(), offsets);
    if (is_wheeled()) {
      wheeled.reset();
      wheeled = std::make_unique<WheeledWorld>(model, time_s(), offsets, state);
    }
  }
};

Simulator::Simulator(const WorldSpec& world, const RobotModel& robot,
                     const SimulatorOptions& options)
    : impl_(std::make_unique<Impl>(world, robot, options)) {
  Reset(options.seed);
}

Simulator::~Simulator() = default;

StepResult Simulator::Step(const VelocityCommand& command) { return impl_->Step(command); }

void Simulator::Reset(uint64_t seed) { impl_->Start(seed, std::nullopt); }

void Simulator::Reset(uint64_t seed, const Pose2& X_WR) { impl_->Start(seed, X_WR); }

State Simulator::GetState() const { return impl_->GetState(); }

void Simulator::SetState(const State& state) { impl_->SetState(state); }

double Simulator::time_s() const { return impl_->time_s(); }

Pose2 Simulator::robot_pose() const { return impl_->TruePose(); }

Eigen::Isometry3d Simulator::robot_pose_3d() const { return impl_->Pose3d(); }

Pose2 Simulator::odometry_pose() const { return impl_->odometry; }

VelocityCommand Simulator::actual_command() const { return {impl_->v_mps, impl_->omega_radps}; }

std::vector<Pose2> Simulator::obstacle_poses() const {
  std::vector<Pose2> poses;
  poses.reserve(impl_->model.world.obstacles.size());
  for (size_t i = 0; i < impl_->model.world.obstacles.size(); ++i) {
    poses.push_back(
        impl_->model.PieceObstaclePose(static_cast<int>(i), impl_->time_s(), impl_->offsets));
  }
  return poses;
}

const WorldSpec& Simulator::world() const { return impl_->model.world; }

const RobotModel& Simulator::robot() const { return impl_->model.robot; }

const SimulatorOptions& Simulator::options() const { return impl_->model.options; }

struct PhysicsOnlyWorld::Impl {
  Model model;
  std::unique_ptr<WheeledWorld> wheeled;

  Impl(const WorldSpec& world, const RobotModel& robot, const SimulatorOptions& options)
      : model(world, robot, options) {
    // The robot where a Simulator with this seed would put it.
    SimulatorOptions wheeled_options = options;
    wheeled_options.drive_model = DriveModel::kWheeled;
    const Simulator simulator(world, robot, wheeled_options);
    State state = simulator.GetState();
    wheeled = std::make_unique<WheeledWorld>(model, 0.0, state.obstacle_time_offsets_s, state);
  }
};

PhysicsOnlyWorld::PhysicsOnlyWorld(const WorldSpec& world, const RobotModel& robot,
                                   const SimulatorOptions& options)
    : impl_(std::make_unique<Impl>(world, robot, options)) {}

PhysicsOnlyWorld::~PhysicsOnlyWorld() = default;

void PhysicsOnlyWorld::Step() {
  const auto dt = static_cast<btScalar>(impl_->model.options.physics_step_s);
  for (int s = 0; s < impl_->model.substeps; ++s) impl_->wheeled->world.stepSimulation(dt, 0, dt);
}

double PhysicsOnlyWorld::base_height_m() const {
  return impl_->wheeled->multibody->getBasePos().z();
}

}  // namespace asl::sim
