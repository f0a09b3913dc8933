#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/core/map_scoring.h"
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
  bool stochastic = false;  ///< sample actions instead of the mean action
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
  ActiveSlamStep Advance(const rl::Action& action);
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
  int collisions_ = 0;
  bool was_colliding_ = false;
  std::string stop_reason_;
};

}  // namespace asl::app
