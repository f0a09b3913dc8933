#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/robot_model.h"
#include "sim/types.h"
#include "sim/world_spec.h"

/// @file
/// The running simulator: Bullet physics of one world and one Turtlebot2, stepped at a fixed
/// control period. Bullet types stay in sim/src; this header speaks Eigen and plain structs.
///
/// Geometry of a world in Bullet (the renderer and the lidar agree with it):
/// - the floor is the plane z = 0 (only the wheeled model touches it; it never counts as a
///   collision);
/// - a wall is a box centred on its centre line, `|end - start| + thickness` long (half a
///   thickness beyond each end, so walls that meet at a corner close it), `thickness` wide,
///   `height` tall, standing on the floor;
/// - box and cylinder obstacles stand on the floor, centred on their pose; mesh obstacles are
///   the file's triangles (scaled) placed at the obstacle's pose, z = 0 at the floor (a
///   triangle mesh when static, its convex hull when moving);
/// - moving obstacles are kinematic: at time t obstacle i is at
///   `ObstaclePoseAt(obstacle, t + obstacle_time_offsets_s[i])` and pushes the robot (wheeled
///   model) without being pushed.

namespace asl::sim {

/// How the robot moves.
enum class DriveModel {
  /// The URDF's links fused into one body that follows the commanded (v, omega) exactly
  /// (diff-drive kinematics, yaw only, no slip, no tilt). Fast; used for training.
  kPlanar,
  /// A btMultiBody: fused base with frictionless casters, two wheels on revolute joints driven
  /// by velocity motors, gravity and friction. Slower; used for evaluation (sim-to-sim gap).
  /// Each wheel touches the floor as a sphere of the wheel's radius (one point under the axle):
  /// Bullet's cylinder on a plane touches at both rims, and their scrubbing cost 2.6% of the
  /// yaw rate when turning. The wheel motors track their rates through a PI loop like the
  /// Kobuki firmware's (exact in steady state). Like a rigid robot it cannot follow a velocity
  /// step: from rest to 0.5 m/s it lags about 2 cm behind, traction-limited while its weight
  /// shifts onto the back caster.
  kWheeled,
};

/// A velocity command in the robot frame.
struct VelocityCommand {
  double v_mps = 0.0;        ///< forward speed (m/s)
  double omega_radps = 0.0;  ///< yaw rate, counter-clockwise (rad/s)
};

/// Additive Gaussian wheel-odometry noise, the paper's eq. (1): R_t = R_{t-1} + u_t + n_t.
///
/// Per control step the true increment u_t = (dx, dy, dtheta) of the robot in its own frame at
/// the start of the step (ground truth, so it includes any wheel slip of the wheeled model)
/// gets n_t ~ N(0, diag(s_xy^2, s_xy^2, s_theta^2)) with
///   s_xy    = translation_per_m * |(dx, dy)| + translation_per_rad * |dtheta|   (m)
///   s_theta = rotation_per_rad  * |dtheta|   + rotation_per_m      * |(dx, dy)| (rad)
/// and the odometry pose integrates it: R_t = R_{t-1} (+) (u_t + n_t) (composed in R_{t-1}'s
/// frame). All zero (`None()`) gives perfect odometry. Drawn from the simulator's seeded
/// generator, so a seed reproduces it.
struct OdometryNoise {
  double translation_per_m = 0.02;     ///< m of sigma per m travelled; usually 0.01-0.1
  double translation_per_rad = 0.005;  ///< m of sigma per rad turned; usually 0-0.02
  double rotation_per_rad = 0.03;      ///< rad of sigma per rad turned; usually 0.01-0.1
  double rotation_per_m = 0.02;        ///< rad of sigma per m travelled; usually 0.01-0.1

  /// Perfect odometry.
  static OdometryNoise None() { return {0.0, 0.0, 0.0, 0.0}; }
};

/// Everything tunable of a Simulator; validated by its constructor.
struct SimulatorOptions {
  DriveModel drive_model = DriveModel::kPlanar;
  double control_period_s = 0.2;        ///< one Step(); the paper's 5 Hz
  double physics_step_s = 1.0 / 240.0;  ///< fixed substep; control_period_s must be a multiple
  /// The command clamp (the paper's action ranges): v in [v_min, v_max], |omega| <= omega_max.
  double v_min_mps = 0.1;
  double v_max_mps = 0.5;
  double omega_max_radps = M_PI / 3.0;
  /// Acceleration limits applied per physics substep while the actual (v, omega) approaches the
  /// clamped command; 0 or infinity turns a limit off (the command takes effect at once).
  /// The Kobuki's firmware limits are about 1 m/s^2 and 2-3 rad/s^2 at full load.
  double max_linear_accel_mps2 = 1.0;
  double max_angular_accel_radps2 = 3.0;
  OdometryNoise odometry_noise;
  /// Seed of the constructor's Reset (spawn, obstacle phases, odometry noise).
  uint64_t seed = 1;
  /// Reset gives each moving obstacle a random time offset in [0, its period), so episodes see
  /// different phases; false keeps all offsets 0 (the spec's own phases).
  bool randomize_obstacle_phases = true;
  /// A robot closer than this to a wall or obstacle collides (m). Usually 1-5 mm: Bullet keeps
  /// shapes this close apart only when they touch.
  double contact_distance_m = 0.002;
  /// Wheeled model: motor torque limit of each wheel (N m); the Kobuki's stall torque is ~6 N m.
  double max_wheel_torque_nm = 6.0;
  /// Wheeled model: Coulomb friction of wheel on floor (the casters have none).
  double wheel_friction = 1.0;
  /// Wheeled model: Bullet's constraint-solver iterations per physics step (contacts, friction,
  /// wheel motors). Bullet's default is 10; with the wheel-speed loop closing the motors'
  /// error, 4-10 iterations gave the same 2 s straight and turning runs within 2 mm and 0.1
  /// deg, and 6 is ~15% faster than 10.
  int solver_iterations = 6;
  /// Robot poses whose roll or pitch exceed this (rad) count as flipped (StepResult::failure).
  double max_tilt_rad = 0.6;
  /// Random spawns: tries before giving up.
  int spawn_attempts = 2000;
  /// The URDF names the simulator looks for (the two wheel joints it drives).
  RobotFrameNames frame_names;
};

/// Where and with what the robot touched something during a Step.
struct Contact {
  Eigen::Vector2d point_W = Eigen::Vector2d::Zero();  ///< contact point on the robot (m, world)
  Eigen::Vector2d normal_W =
      Eigen::Vector2d::Zero();  ///< unit, from the obstacle towards the robot
  int obstacle_index = -1;      ///< index into WorldSpec::obstacles, or -1
  int wall_index = -1;          ///< index into WorldSpec::walls, or -1
};

/// The outcome of one Step.
struct StepResult {
  /// The robot touched a wall or an obstacle (never the floor) in some substep.
  bool collision = false;
  /// The first contact found (in the first colliding substep).
  std::optional<Contact> contact;
  /// A numerical failure: a non-finite pose or the robot flipped (wheeled). The state is not
  /// usable any more; the caller should count it and Reset.
  bool failure = false;
};

/// A snapshot of everything that evolves: GetState/SetState restore it exactly. Copyable value.
struct State {
  double time_s = 0.0;                          ///< simulated time since the Reset (s)
  Pose2 X_WR;                                   ///< ground truth base_footprint pose, planar
  Pose2 odometry;                               ///< the noisy odometry pose
  double v_mps = 0.0;                           ///< the actual (rate-limited) commanded speed
  double omega_radps = 0.0;                     ///< the actual (rate-limited) commanded yaw rate
  std::vector<double> obstacle_time_offsets_s;  ///< one per spec obstacle (0 for static ones)
  /// Wheeled model only (zero in the planar model): the fused base body's centre-of-mass pose
  /// and velocity in the world, and the wheels' angles and rates (left, right). Bullet computes
  /// in single precision, so these doubles hold its values exactly.
  Eigen::Vector3d p_WBcm = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WBcm = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();
  std::array<double, 2> wheel_angle_rad{0.0, 0.0};
  std::array<double, 2> wheel_rate_radps{0.0, 0.0};
  std::array<double, 2> wheel_speed_integral_rad{0.0, 0.0};  ///< the wheel-speed PI loop
  std::mt19937_64 rng;  ///< the noise generator, so a restored run draws the same noise
};

/// Bullet physics of one world and one robot, at a fixed control period (SimulatorOptions).
///
/// Not copyable or movable. Each Simulator owns its own Bullet world, so Simulators in different
/// threads are independent, but one Simulator must not be used from two threads at once
/// (Debian's Bullet is built without thread safety): one per thread.
/// Determinism: after Reset(seed) (or SetState(s)), the same commands give a bit-identical
/// trajectory, on the same machine and build. The wheeled model rebuilds its Bullet world on
/// Reset and SetState so no contact cache from before survives: a run continued without
/// SetState and the same run restored by SetState differ by Bullet's contact warm-starting
/// only (about a millimetre after 2 s of driving); the planar model has no such cache and
/// they agree exactly.
///
/// Planar model and its cost: the fused body is a Bullet collision object posed each physics
/// substep on the exact diff-drive arc (no dynamics). Bullet is asked for its contacts in a
/// substep only when, over the whole control step, the disc the robot can sweep comes near a
/// wall's footprint or an obstacle's bounding disc (grown by how far it moves in the step).
/// That culling is conservative, so the per-substep contact check stays exact, while steps in
/// open space cost almost nothing. On contact the robot stays at its last collision-free pose
/// (it stops at the obstacle) and the step reports the collision.
class Simulator {
 public:
  /// Builds the world and the robot, then Reset(options.seed).
  /// @throws InputError when the options are invalid (naming the field), a mesh obstacle's
  /// file cannot be read, or no collision-free spawn exists.
  Simulator(const WorldSpec& world, const RobotModel& robot, const SimulatorOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Advances control_period_s: the command is clamped, rate-limited per substep, and applied
  /// for control_period_s / physics_step_s substeps; moving obstacles follow their paths; the
  /// odometry integrates the step's increment with noise.
  /// @throws InputError when the command is not finite.
  StepResult Step(const VelocityCommand& command);

  /// A new episode: time 0, the spec's start pose if it has one, else a random collision-free
  /// spawn in the start region (heading uniform); random moving-obstacle phases (unless
  /// disabled); zero velocity; odometry equal to the spawn pose; noise reseeded.
  /// @throws InputError when no collision-free spawn is found in spawn_attempts tries.
  void Reset(uint64_t seed);
  /// As Reset(seed) but at the given start pose (which may collide; Step reports it).
  void Reset(uint64_t seed, const Pose2& X_WR);

  /// A copy of everything that evolves.
  State GetState() const;
  /// Restores a state from GetState of a Simulator of the same world, robot and options.
  /// @throws InputError when the state has the wrong number of obstacle offsets or is not finite.
  void SetState(const State& state);

  /// Simulated time since the last Reset (s).
  double time_s() const;
  /// Ground-truth base_footprint pose, planar (x, y, yaw).
  Pose2 robot_pose() const;
  /// base_footprint in the world; the wheeled model may pitch and roll a little.
  Eigen::Isometry3d robot_pose_3d() const;
  /// The noisy wheel odometry; equal to the spawn pose after a Reset.
  Pose2 odometry_pose() const;
  /// The actual (rate-limited) velocity command (v m/s, omega rad/s).
  VelocityCommand actual_command() const;
  /// One pose per spec obstacle at time_s() (static obstacles at their spec pose).
  std::vector<Pose2> obstacle_poses() const;

  const WorldSpec& world() const;
  const RobotModel& robot() const;
  const SimulatorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The physics-only baseline of `asl bench sim`: the wheeled model's Bullet world (floor,
/// walls, obstacles and the robot's multibody at rest) advanced by the same fixed substeps per
/// control step, with none of the Simulator's logic (no command, motors, moving-obstacle
/// paths, contact scan, odometry or state bookkeeping). Its rate bounds what any robot logic
/// on top of Bullet can reach.
class PhysicsOnlyWorld {
 public:
  /// @throws InputError as Simulator's constructor.
  PhysicsOnlyWorld(const WorldSpec& world, const RobotModel& robot,
                   const SimulatorOptions& options);
  ~PhysicsOnlyWorld();
  PhysicsOnlyWorld(const PhysicsOnlyWorld&) = delete;
  PhysicsOnlyWorld& operator=(const PhysicsOnlyWorld&) = delete;

  /// Advances one control period of substeps.
  void Step();
  /// Height of the robot base's centre of mass (m), so a caller can check it ran.
  double base_height_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asl::sim
