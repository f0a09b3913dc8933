#pragma once

#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/core/map_scoring.h"
#include "mapping/frontier.h"
#include "mapping/gmapping.h"
#include "rl/exploration_env.h"
#include "rl/policy.h"
#include "sim/ground_truth.h"
#include "sim/lidar.h"

/// @file
/// Active SLAM: a policy drives the robot from its camera while the lidar and the wheel
/// odometry feed the GMapping-style SLAM. The glue between sim/, rl/ and mapping/; no Qt, so
/// the `asl explore` command and the GUI's worker share it.

namespace asl::app {

/// The hybrid of Active SLAM: a frontier planner on the SLAM's own map (mapping/frontier.h)
/// steers towards the nearest unmapped space, and the policy takes over as obstacles come
/// near. The policy alone is trained for fast collision-free driving (the paper's reward) and
/// has no notion of what is mapped, so on its own it settles into loops; the planner alone
/// knows nothing of moving obstacles or of what the lidar misses. Everything it uses is the
/// robot's own: the SLAM's map and pose estimate and the latest lidar scan, never the truth.
struct FrontierGuidanceOptions {
  bool enabled = true;                ///< false: the policy alone drives (the paper's setting)
  mapping::FrontierOptions frontier;  ///< clearance, lookahead, minimum frontier size
  double replan_period_s = 1.0;       ///< the frontier path is recomputed this often (s)
  /// A frontier the robot got this close to (m) without it going away cannot be seen past (an
  /// unknown cell behind a grazing wall, say): it is given up (FrontierOptions::exclusion_radius_m
  /// around it), or the robot would circle it.
  double frontier_reached_m = 0.35;
  /// When the path to a frontier has not got shorter for `progress.timeout_s`, the guide first
  /// drives alone (the policy's share 0, the shield still on) for `recovery_s` (s): the policy
  /// can keep the robot circling in a pocket between obstacles, where its share is 1. If the
  /// path still does not get shorter in the next `progress.timeout_s`, the frontier is given
  /// up (a turn the robot cannot make beside a wall, a gap it does not fit through).
  mapping::FrontierProgressOptions progress;
  double recovery_s = 10.0;
  /// The guide's turn rate is gain × heading error to the waypoint (1/s), within ω's range.
  double heading_gain = 1.5;
  /// The policy's share of the action grows linearly from 0 to 1 as the free distance ahead
  /// (lidar returns inside a lane as wide as the robot plus `lane_margin_m` on each side, from
  /// the robot's front) falls from `policy_far_m` to `policy_near_m` (m); and it is 1 whenever
  /// any return is within `policy_all_around_m` of the robot's edge (m).
  double policy_far_m = 0.6;
  double policy_near_m = 0.3;
  double lane_margin_m = 0.0;
  double policy_all_around_m = 0.15;
  /// A safety shield on the blended command: it checks the arc the robot would drive in the
  /// next `shield_horizon_s` (s) against the latest lidar returns, and when the robot would come
  /// within its radius plus `shield_margin_m` (m) of one, it applies the nearest command (in v
  /// and ω) whose arc stays clear instead; with none clear, the one that keeps the most room.
  /// The robot cannot stop (v >= 0.1 m/s) but turns nearly on the spot at that speed.
  bool shield = true;
  double shield_horizon_s = 1.5;
  double shield_margin_m = 0.03;
  /// Moving obstacles: a return farther than `moving_point_m` (m) from every return of the
  /// scan `moving_history_steps` control steps ago (both placed in the map by the SLAM's pose)
  /// is taken as moving, and so is every return within `moving_cluster_m` (m) of one. Moving
  /// returns are taken to approach at up to `shield_obstacle_speed_mps` (m/s) for the first
  /// `shield_obstacle_horizon_s` (s) of the arc, so the room kept from them grows by up to
  /// speed × horizon. unknown.json's pedestrian walks at 0.4 m/s, its columns at 0.33 m/s.
  double moving_point_m = 0.08;
  int moving_history_steps = 2;
  double moving_cluster_m = 0.25;
  double moving_max_range_m = 4.0;  ///< farther returns are never taken as moving (m)
  double shield_obstacle_speed_mps = 0.5;
  double shield_obstacle_horizon_s = 1.5;
  /// End the session when no reachable frontier is left ("explored"), after this much time (s).
  bool stop_when_explored = true;
  double min_time_before_explored_s = 5.0;
};

/// Everything tunable of a session.
struct ActiveSlamOptions {
  /// The robot, its camera and the action mapping. A session never ends on a collision (the
  /// robot stops at the obstacle and the policy may turn away); collisions are counted.
  rl::ExplorationEnvOptions env;
  sim::LidarOptions lidar;  ///< the 2-D lidar on the top plate (360 beams, 12 m, σ 0.01 m)
  mapping::GMappingOptions slam = mapping::GMappingOptions::Turtlebot();
  double max_time_s = 300.0;  ///< stop after this much simulated time (s); 5 minutes
  /// Stop early when coverage grew by less than `min_coverage_gain` (a fraction) over the last
  /// `coverage_patience_s` (s); checked every `coverage_check_period_s` (s). Only while a
  /// policy drives: in teleop the user decides (standing still is not a stalled exploration).
  double coverage_check_period_s = 5.0;
  double coverage_patience_s = 60.0;
  double min_coverage_gain = 0.005;
  bool stochastic = false;           ///< sample actions instead of the mean action
  FrontierGuidanceOptions guidance;  ///< where to go; only while a policy drives
  /// Teleop (a session without a policy): Step(command) drives the simulator directly, with its
  /// command clamp widened from the policy's action range (v ∈ [0.1, 0.5] m/s) to
  /// v ∈ [-teleop_max_reverse_mps, teleop_max_forward_mps], |ω| ≤ teleop_max_omega_radps, so
  /// the robot can stand still and back up. The Kobuki tops out near 0.7 m/s and 3 rad/s.
  double teleop_max_forward_mps = 0.5;
  double teleop_max_reverse_mps = 0.3;       ///< a positive speed (m/s)
  double teleop_max_omega_radps = M_PI / 2;  ///< rad/s
  uint64_t seed = 1;  ///< spawn, obstacle phases, sensor noise, SLAM and action sampling
};

/// What one control step did.
struct ActiveSlamStep {
  double time_s = 0.0;
  sim::Pose2 X_WR;               ///< ground truth after the step
  sim::Pose2 odometry;           ///< noisy odometry after the step
  sim::VelocityCommand command;  ///< applied (v, ω)
  bool collision = false;        ///< touched something during the step
  bool scan_processed = false;   ///< the SLAM updated its particles with this step's scan
  /// Share of the applied action that was the policy's, [0, 1]; 1 without guidance.
  double policy_share = 1.0;
  bool shielded = false;  ///< the safety shield replaced the command
};

/// One robot exploring one world. Not thread-safe: one thread steps it; others receive copies
/// (MapSnapshot, ActiveSlamStep) from that thread.
class ActiveSlamSession {
 public:
  /// @param policy drives the robot in Step(); may be null (then only Step(command), teleop).
  /// @throws InputError when the policy's observations do not fit the env options, or the world
  /// has no spawn.
  ActiveSlamSession(const sim::WorldSpec& world, const sim::RobotModel& robot,
                    std::unique_ptr<rl::Policy> policy, const ActiveSlamOptions& options);
  ~ActiveSlamSession();
  ActiveSlamSession(const ActiveSlamSession&) = delete;
  ActiveSlamSession& operator=(const ActiveSlamSession&) = delete;

  /// One control step driven by the policy. @pre has_policy().
  ActiveSlamStep Step();
  /// One control step with a given command. Without a policy (teleop) any (v, ω) within the
  /// teleop limits of the options is applied as given (v < 0 backs up, (0, 0) stands still);
  /// with a policy the command is clamped to the policy's action range. The SLAM, steps() and
  /// the CSVs see the command applied.
  ActiveSlamStep Step(const sim::VelocityCommand& command);

  /// True once max_time_s passed or coverage stopped growing; see stop_reason().
  bool done() const { return !stop_reason_.empty(); }
  const std::string& stop_reason() const { return stop_reason_; }
  bool has_policy() const { return policy_ != nullptr; }

  /// The current map scored against the ground truth (a few ms on a 12 × 12 m world).
  MapScore Score() const;
  /// The frontier the guidance steers to (map frame), as of its last replanning.
  const mapping::FrontierGuidance& frontier() const { return frontier_; }
  /// The SLAM's best map, trajectory and particles, as a value.
  mapping::MapSnapshot Map() const;
  const sim::GroundTruthGrid& ground_truth() const { return truth_; }
  const rl::ExplorationEnv& env() const { return *env_; }
  const sim::LaserScan& last_scan() const { return scan_; }
  /// Every step so far, in order.
  const std::vector<ActiveSlamStep>& steps() const { return steps_; }
  int collisions() const { return collisions_; }

  /// The metrics of `asl explore` (coverage, explored_m2, map_iou, ate_rmse_m, collisions,
  /// mean_speed, ...).
  nlohmann::json Metrics() const;
  /// Writes map.pgm + map.yaml, map.png (estimated trajectory red, true blue),
  /// trajectory_estimated.csv, trajectory_true.csv, velocities.csv and metrics.json into
  /// `folder` (created if missing), each atomically. @throws InputError when not writable.
  void WriteOutputs(const std::filesystem::path& folder) const;

 private:
  ActiveSlamStep Advance(const rl::Action& action, double policy_share, bool shielded);
  /// What Guide did to an action.
  struct Guidance {
    double policy_share = 1.0;  ///< the policy's share of the blend, [0, 1]
    bool shielded = false;      ///< the shield replaced the blended command
  };
  /// Blends the policy's action with the frontier guide's and applies the shield.
  Guidance Guide(rl::Action& action);
  /// The continuous action the env maps to `command` (the inverse of its action mapping).
  rl::Action ActionFor(const sim::VelocityCommand& command) const;
  /// The shield of FrontierGuidanceOptions on `action`, given the lidar returns in the robot's
  /// frame (m). Returns whether it changed the action.
  /// `moving[i]`: whether points[i] belongs to a moving obstacle.
  bool Shield(const std::vector<Eigen::Vector2d>& points, const std::vector<uint8_t>& moving,
              rl::Action& action) const;
  void CheckStop();

  ActiveSlamOptions options_;
  std::unique_ptr<rl::Policy> policy_;
  std::unique_ptr<rl::ExplorationEnv> env_;
  std::unique_ptr<sim::Lidar> lidar_;
  std::unique_ptr<mapping::GMapping> slam_;
  sim::GroundTruthGrid truth_;
  std::vector<uint8_t> reference_free_;
  rl::Observation observation_;
  sim::LaserScan scan_;
  std::mt19937_64 action_rng_;
  std::vector<ActiveSlamStep> steps_;
  std::vector<sim::Pose2> true_poses_at_scans_;  ///< ground truth at each scan given to the SLAM
  std::vector<double> scan_times_s_;
  std::vector<std::pair<double, double>> coverage_history_;  ///< (time_s, coverage)
  double next_coverage_check_s_ = 0.0;
  mapping::FrontierGuidance frontier_;
  mapping::FrontierProgress frontier_progress_;
  /// The goal the guide last drove alone towards, and until when (s).
  std::optional<Eigen::Vector2d> recovery_goal_m_;
  double recovery_until_s_ = -1.0;
  std::vector<Eigen::Vector2d> given_up_frontiers_;  ///< map frame (m)
  /// The lidar returns of the last control steps in the map frame, oldest first (m).
  std::deque<std::vector<Eigen::Vector2d>> recent_scans_m_;
  double next_replan_s_ = 0.0;
  double robot_radius_m_ = 0.0;
  bool explored_ = false;  ///< the guidance found no reachable frontier at its last replanning
  int collisions_ = 0;
  bool was_colliding_ = false;
  std::string stop_reason_;
};

}  // namespace asl::app
