#include "app/core/active_slam_session.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "mapping/map_io.h"
#include "mapping/metrics.h"

namespace asl::app {
namespace {

mapping::Pose2 ToMapping(const sim::Pose2& pose) { return {pose.x, pose.y, pose.theta}; }

mapping::LaserScan ToMapping(const sim::LaserScan& scan) {
  mapping::LaserScan out;
  out.time_s = scan.time_s;
  out.ranges_m = scan.ranges_m;
  out.angle_min_rad = scan.angle_min_rad;
  out.angle_increment_rad = scan.angle_increment_rad;
  out.range_min_m = scan.range_min_m;
  out.range_max_m = scan.range_max_m;
  return out;
}

// The lidar's pose in the robot frame, as the SLAM wants it (planar).
mapping::Pose2 PlanarMount(const Eigen::Isometry3d& X_BL) {
  const Eigen::Vector3d x_axis = X_BL.linear().col(0);
  return {X_BL.translation().x(), X_BL.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

// An action component as the env applies it: clipped to [-1, 1], non-finite as 0.
double ClipAction(float a) { return std::isfinite(a) ? std::clamp(double(a), -1.0, 1.0) : 0.0; }

}  // namespace

ActiveSlamSession::ActiveSlamSession(const sim::WorldSpec& world, const sim::RobotModel& robot,
                                     std::unique_ptr<rl::Policy> policy,
                                     const ActiveSlamOptions& options)
    : options_(options),
      policy_(std::move(policy)),
      action_rng_(options.seed ^ 0xa5a5a5a5ULL),
      frontier_progress_(options.guidance.progress) {
  ThrowUnless(options_.max_time_s > 0.0, "active SLAM options: max_time_s must be > 0");
  ThrowUnless(options_.coverage_check_period_s > 0.0 && options_.coverage_patience_s > 0.0,
              "active SLAM options: coverage_check_period_s and coverage_patience_s must be > 0");
  const FrontierGuidanceOptions& g = options_.guidance;
  ThrowUnless(g.replan_period_s > 0.0 && std::isfinite(g.replan_period_s),
              "active SLAM options: guidance.replan_period_s must be > 0 (s)");
  ThrowUnless(g.recovery_s >= 0.0 && std::isfinite(g.recovery_s),
              "active SLAM options: guidance.recovery_s must be >= 0 (s)");
  ThrowUnless(g.frontier_reached_m >= 0.0 && std::isfinite(g.frontier_reached_m) &&
                  g.shield_horizon_s > 0.0 && std::isfinite(g.shield_horizon_s) &&
                  g.shield_margin_m >= 0.0 && g.shield_obstacle_speed_mps >= 0.0 &&
                  g.shield_obstacle_horizon_s >= 0.0,
              "active SLAM options: guidance needs frontier_reached_m >= 0, shield_horizon_s > 0 "
              "and shield_margin_m, shield_obstacle_speed_mps, shield_obstacle_horizon_s >= 0");
  ThrowUnless(g.moving_history_steps >= 1 && g.moving_point_m >= 0.0 && g.moving_cluster_m >= 0.0 &&
                  g.moving_max_range_m >= 0.0,
              "active SLAM options: guidance needs moving_history_steps >= 1 and "
              "moving_point_m, moving_cluster_m, moving_max_range_m >= 0 (m)");
  ThrowUnless(g.heading_gain > 0.0 && std::isfinite(g.heading_gain),
              "active SLAM options: guidance.heading_gain must be > 0 (1/s)");
  ThrowUnless(g.policy_near_m >= 0.0 && g.policy_far_m > g.policy_near_m &&
                  std::isfinite(g.policy_far_m) && g.lane_margin_m >= 0.0 &&
                  g.policy_all_around_m >= 0.0,
              "active SLAM options: guidance needs 0 <= policy_near_m < policy_far_m, "
              "lane_margin_m >= 0 and policy_all_around_m >= 0 (m)");

  // a session is one long run: no episode ends, no time limit of its own besides max_time_s
  options_.env.end_episode_on_collision = false;
  options_.env.max_steps = std::numeric_limits<int>::max();
  options_.env.simulator.seed = options_.seed;
  options_.env.camera.seed = options_.seed;
  if (policy_ == nullptr) {
    // teleop: the env's continuous action [-1, 1] spans the whole teleop range, and the
    // simulator's clamp is that range, so Step(command) inverts the mapping exactly
    ThrowUnless(std::isfinite(options_.teleop_max_forward_mps) &&
                    std::isfinite(options_.teleop_max_reverse_mps) &&
                    options_.teleop_max_forward_mps >= 0.0 &&
                    options_.teleop_max_reverse_mps >= 0.0 &&
                    options_.teleop_max_forward_mps + options_.teleop_max_reverse_mps > 0.0,
                "active SLAM options: teleop_max_forward_mps and teleop_max_reverse_mps must be "
                "finite, >= 0 and not both 0");
    ThrowUnless(
        std::isfinite(options_.teleop_max_omega_radps) && options_.teleop_max_omega_radps >= 0.0,
        "active SLAM options: teleop_max_omega_radps must be finite and >= 0");
    sim::SimulatorOptions& simulator = options_.env.simulator;
    simulator.v_min_mps = -options_.teleop_max_reverse_mps;
    simulator.v_max_mps = options_.teleop_max_forward_mps;
    simulator.omega_max_radps = options_.teleop_max_omega_radps;
    options_.env.v_center_mps =
        0.5 * (options_.teleop_max_forward_mps - options_.teleop_max_reverse_mps);
    options_.env.v_half_range_mps =
        0.5 * (options_.teleop_max_forward_mps + options_.teleop_max_reverse_mps);
    options_.env.omega_scale_radps = options_.teleop_max_omega_radps;
  }
  options_.lidar.seed = options_.seed + 1;
  options_.slam.seed = options_.seed + 2;
  env_ = std::make_unique<rl::ExplorationEnv>(world, robot, options_.env);
  if (policy_ != nullptr && !(policy_->env_spec() == env_->observation_spec())) {
    throw InputError("the policy expects " + rl::ToString(policy_->env_spec()) +
                     ", the environment gives " + rl::ToString(env_->observation_spec()) +
                     "; set the camera, depth, state and range-sector options to match how it "
                     "was trained");
  }
  lidar_ = std::make_unique<sim::Lidar>(world, robot, options_.lidar);
  options_.slam.X_RL = PlanarMount(lidar_->X_BL());
  options_.slam.max_range_m = options_.lidar.max_range_m;
  options_.slam.max_urange_m = std::min(options_.slam.max_urange_m, options_.lidar.max_range_m);
  options_.slam.matcher.max_urange_m = options_.slam.max_urange_m;
  slam_ = std::make_unique<mapping::GMapping>(options_.slam);

  observation_.Resize(env_->observation_spec());
  env_->Reset(options_.seed, observation_);
  if (policy_ != nullptr) policy_->Reset();

  sim::GroundTruthOptions truth_options;
  truth_options.resolution_m = options_.slam.delta_m;
  truth_options.scan_height_m = lidar_->height_m();
  truth_options.robot_radius_m = robot.footprint_radius_m;
  robot_radius_m_ = robot.footprint_radius_m;
  const sim::Pose2 spawn = env_->simulator().robot_pose();
  truth_options.spawn_m = Eigen::Vector2d(spawn.x, spawn.y);
  truth_ = sim::ComputeGroundTruth(world, truth_options);
  reference_free_ = ReferenceFreeSpace(truth_);
  next_coverage_check_s_ = options_.coverage_check_period_s;
}

ActiveSlamSession::~ActiveSlamSession() = default;

ActiveSlamStep ActiveSlamSession::Step() {
  ASL_DEMAND(policy_ != nullptr);
  rl::Action action = policy_->Act(observation_, options_.stochastic ? &action_rng_ : nullptr);
  const Guidance guidance = options_.guidance.enabled ? Guide(action) : Guidance{};
  return Advance(action, guidance.policy_share, guidance.shielded);
}

rl::Action ActiveSlamSession::ActionFor(const sim::VelocityCommand& command) const {
  const rl::ExplorationEnvOptions& o = env_->options();
  rl::Action action;
  action.continuous = {
      static_cast<float>((command.v_mps - o.v_center_mps) / std::max(o.v_half_range_mps, 1e-9)),
      static_cast<float>(command.omega_radps / std::max(o.omega_scale_radps, 1e-9))};
  return action;
}

ActiveSlamSession::Guidance ActiveSlamSession::Guide(rl::Action& action) {
  const FrontierGuidanceOptions& g = options_.guidance;
  // a discrete (d3qn) action as the continuous one the env maps to the same command, so that
  // the blend and the shield below act on it (the env would apply the discrete index instead)
  if (action.discrete >= 0) action = ActionFor(env_->CommandFor(action));
  const double now = env_->simulator().time_s();
  // the SLAM's estimate of the robot: the best particle's pose, in the map's frame
  const std::vector<mapping::Pose2> particles = slam_->ParticlePoses();
  if (particles.empty()) return {};
  const mapping::Pose2 pose = particles[size_t(slam_->BestParticleIndex())];
  if (now >= next_replan_s_) {
    next_replan_s_ = now + g.replan_period_s;
    const mapping::TrinaryMap map = mapping::ToTrinaryMap(slam_->Snapshot());
    const Eigen::Vector2d robot_m(pose.x, pose.y);
    frontier_ = mapping::GuideToFrontier(map, robot_m, g.frontier, given_up_frontiers_);
    // reached but still there: give it up and head for the next one
    for (int attempt = 0;
         frontier_.found && frontier_.path_length_m < g.frontier_reached_m && attempt < 8;
         ++attempt) {
      given_up_frontiers_.push_back(frontier_.waypoint_m);
      frontier_ = mapping::GuideToFrontier(map, robot_m, g.frontier, given_up_frontiers_);
    }
    // no closer for progress.timeout_s: the guide drives alone for a while; no closer after
    // that either: give it up, and start tracking the next one
    if (frontier_progress_.Stalled(frontier_, now)) {
      const bool recovered_before =
          recovery_goal_m_ &&
          (frontier_.goal_m - *recovery_goal_m_).norm() <= g.progress.same_goal_m;
      if (!recovered_before) {
        recovery_goal_m_ = frontier_.goal_m;
        recovery_until_s_ = now + g.recovery_s;
      } else {
        given_up_frontiers_.push_back(frontier_.goal_m);
        recovery_goal_m_.reset();
        frontier_ = mapping::GuideToFrontier(map, robot_m, g.frontier, given_up_frontiers_);
        frontier_progress_.Stalled(frontier_, now);
      }
    }
    explored_ = !frontier_.found;
  }
  // the lidar's returns in the robot's frame; how far the robot can drive straight on, and
  // how close anything is
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan_.ranges_m.size());
  double ahead = std::numeric_limits<double>::infinity();
  double around = std::numeric_limits<double>::infinity();
  const mapping::Pose2& mount = options_.slam.X_RL;
  const double lane = robot_radius_m_ + g.lane_margin_m;
  for (int i = 0; i < static_cast<int>(scan_.ranges_m.size()); ++i) {
    if (!scan_.IsValid(i)) continue;
    const double r = scan_.ranges_m[size_t(i)];
    const double a = mount.theta + scan_.Angle(i);
    const Eigen::Vector2d p(mount.x + r * std::cos(a), mount.y + r * std::sin(a));
    points.push_back(p);
    around = std::min(around, p.norm() - robot_radius_m_);
    if (p.x() > 0.0 && std::abs(p.y()) < lane) ahead = std::min(ahead, p.x() - robot_radius_m_);
  }
  // which returns move: far from every return of a few steps ago, both in the map frame
  std::vector<uint8_t> moving(points.size(), 0);
  {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    std::vector<Eigen::Vector2d> in_map;
    in_map.reserve(points.size());
    for (const Eigen::Vector2d& p : points) {
      in_map.emplace_back(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
    }
    if (static_cast<int>(recent_scans_m_.size()) >= g.moving_history_steps &&
        !recent_scans_m_.front().empty()) {
      const std::vector<Eigen::Vector2d>& before = recent_scans_m_.front();
      const double threshold2 = g.moving_point_m * g.moving_point_m;
      std::vector<size_t> seeds;
      for (size_t i = 0; i < in_map.size(); ++i) {
        if (points[i].norm() > g.moving_max_range_m) continue;
        double nearest2 = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& q : before) {
          nearest2 = std::min(nearest2, (in_map[i] - q).squaredNorm());
          if (nearest2 <= threshold2) break;
        }
        if (nearest2 > threshold2) seeds.push_back(i);
      }
      const double cluster2 = g.moving_cluster_m * g.moving_cluster_m;
      for (size_t i = 0; i < points.size(); ++i) {
        for (const size_t k : seeds) {
          if ((points[i] - points[k]).squaredNorm() <= cluster2) {
            moving[i] = 1;
            break;
          }
        }
      }
    }
    recent_scans_m_.push_back(std::move(in_map));
    while (static_cast<int>(recent_scans_m_.size()) > std::max(g.moving_history_steps, 1)) {
      recent_scans_m_.pop_front();
    }
  }
  if (!frontier_.found)
    return {.policy_share = 1.0, .shielded = g.shield && Shield(points, moving, action)};

  double share =
      std::clamp((g.policy_far_m - ahead) / (g.policy_far_m - g.policy_near_m), 0.0, 1.0);
  if (around < g.policy_all_around_m) share = 1.0;
  if (now < recovery_until_s_) share = 0.0;

  // the guide: turn towards the waypoint, slow down while the heading is far off
  const double error = std::remainder(
      std::atan2(frontier_.waypoint_m.y() - pose.y, frontier_.waypoint_m.x() - pose.x) - pose.theta,
      2.0 * M_PI);
  const rl::ExplorationEnvOptions& o = env_->options();
  const double guide_omega =
      std::clamp(g.heading_gain * error / std::max(o.omega_scale_radps, 1e-9), -1.0, 1.0);
  const double guide_v = std::clamp(2.0 * std::cos(error) - 1.0, -1.0, 1.0);
  action.continuous[0] =
      static_cast<float>(share * ClipAction(action.continuous[0]) + (1.0 - share) * guide_v);
  action.continuous[1] =
      static_cast<float>(share * ClipAction(action.continuous[1]) + (1.0 - share) * guide_omega);
  return {.policy_share = share, .shielded = g.shield && Shield(points, moving, action)};
}

bool ActiveSlamSession::Shield(const std::vector<Eigen::Vector2d>& points,
                               const std::vector<uint8_t>& moving, rl::Action& action) const {
  const FrontierGuidanceOptions& g = options_.guidance;
  const rl::ExplorationEnvOptions& o = env_->options();
  const double v_min = o.v_center_mps - o.v_half_range_mps;
  const double v_max = o.v_center_mps + o.v_half_range_mps;
  const double omega_max = o.omega_scale_radps;
  const sim::VelocityCommand want = env_->CommandFor(action);
  const double v_want = want.v_mps, omega_want = want.omega_radps;
  const double keep_out = robot_radius_m_ + g.shield_margin_m;
  constexpr double kDt = 0.1;  // s between the checked poses of an arc (≤ 5 cm apart)
  // the smallest distance (m) from the robot's centre to a return along the arc of (v, ω),
  // less how far a moving obstacle could have come by then
  const auto room = [&](double v, double omega, double obstacle_speed_mps, double horizon_s,
                        bool stop_at_contact) {
    double nearest = std::numeric_limits<double>::infinity();
    for (double t = kDt; t <= horizon_s + 1e-9; t += kDt) {
      const Eigen::Vector2d c = std::abs(omega) < 1e-6
                                    ? Eigen::Vector2d(v * t, 0.0)
                                    : Eigen::Vector2d(v / omega * std::sin(omega * t),
                                                      v / omega * (1.0 - std::cos(omega * t)));
      // the room left at t, beyond what an approaching obstacle could have closed by then
      const double closing = obstacle_speed_mps * std::min(t, g.shield_obstacle_horizon_s);
      for (size_t i = 0; i < points.size(); ++i) {
        nearest = std::min(nearest, (points[i] - c).norm() - (moving[i] ? closing : 0.0));
      }
      if (stop_at_contact && nearest <= keep_out) return nearest;
    }
    return nearest;
  };
  const double approach_mps = g.shield_obstacle_speed_mps;
  if (room(v_want, omega_want, approach_mps, g.shield_horizon_s, true) > keep_out) return false;

  // the candidates: a grid over the action range
  constexpr int kSpeeds = 5, kTurns = 15;
  std::vector<std::pair<double, double>> candidates;
  for (int i = 0; i < kSpeeds; ++i) {
    for (int j = 0; j < kTurns; ++j) {
      candidates.emplace_back(v_min + (v_max - v_min) * i / (kSpeeds - 1),
                              omega_max * (2.0 * j / (kTurns - 1) - 1.0));
    }
  }
  // the clear candidate nearest to the wanted command (keeping the turn matters more than
  // keeping the speed); first clear of moving obstacles too, then of the static scan alone
  const auto nearest_clear =
      [&](double obstacle_speed_mps) -> std::optional<std::pair<double, double>> {
    double best_cost = std::numeric_limits<double>::infinity();
    std::optional<std::pair<double, double>> best;
    for (const auto& [v, omega] : candidates) {
      const double cost = std::pow((v - v_want) / std::max(v_max - v_min, 1e-9), 2) +
                          2.0 * std::pow((omega - omega_want) / std::max(omega_max, 1e-9), 2);
      if (cost >= best_cost ||
          room(v, omega, obstacle_speed_mps, g.shield_horizon_s, true) <= keep_out) {
        continue;
      }
      best_cost = cost;
      best = std::make_pair(v, omega);
    }
    return best;
  };
  // with a moving return close, no arc may be clear of everywhere it could be by then: assume
  // it slower rather than ignore it at once
  std::optional<std::pair<double, double>> chosen;
  for (const double fraction : {1.0, 0.5, 0.25, 0.0}) {
    chosen = nearest_clear(fraction * approach_mps);
    if (chosen || approach_mps <= 0.0) break;
  }
  if (!chosen) {
    // boxed in: the command that keeps the most room in the next second
    double most_room = -std::numeric_limits<double>::infinity();
    for (const auto& [v, omega] : candidates) {
      const double r = room(v, omega, 0.0, std::min(1.0, g.shield_horizon_s), false);
      if (r > most_room) {
        most_room = r;
        chosen = std::make_pair(v, omega);
      }
    }
  }
  action = ActionFor({chosen->first, chosen->second});
  return true;
}

ActiveSlamStep ActiveSlamSession::Step(const sim::VelocityCommand& command) {
  // the env applies exactly this command (within the teleop limits, or the policy's action
  // range when there is a policy)
  return Advance(ActionFor(command), 1.0, false);
}

ActiveSlamStep ActiveSlamSession::Advance(const rl::Action& action, double policy_share,
                                          bool shielded) {
  const rl::StepResult result = env_->Step(action, observation_);
  const sim::Simulator& simulator = env_->simulator();

  ActiveSlamStep step;
  step.time_s = simulator.time_s();
  step.X_WR = simulator.robot_pose();
  step.odometry = simulator.odometry_pose();
  step.command = {result.info.v_mps, result.info.omega_radps};
  step.collision = result.collision;
  step.policy_share = policy_share;
  step.shielded = shielded;
  if (result.collision && !was_colliding_) ++collisions_;
  was_colliding_ = result.collision;

  // the lidar sees the world as it is now; the SLAM gets the scan with the noisy odometry
  lidar_->Scan(step.X_WR, simulator.obstacle_poses(), step.time_s, scan_);
  const mapping::Odometry odometry{.time_s = step.time_s, .X_OR = ToMapping(step.odometry)};
  step.scan_processed = slam_->ProcessScan(ToMapping(scan_), odometry);
  true_poses_at_scans_.push_back(step.X_WR);
  scan_times_s_.push_back(step.time_s);
  steps_.push_back(step);
  CheckStop();
  return step;
}

void ActiveSlamSession::CheckStop() {
  const double now = env_->simulator().time_s();
  if (policy_ != nullptr && now >= next_coverage_check_s_) {
    next_coverage_check_s_ += options_.coverage_check_period_s;
    coverage_history_.emplace_back(now, Score().coverage);
    // coverage now against coverage `patience` ago
    const auto& [time_now, coverage_now] = coverage_history_.back();
    for (auto it = coverage_history_.rbegin(); it != coverage_history_.rend(); ++it) {
      if (time_now - it->first >= options_.coverage_patience_s - 1e-9) {
        if (coverage_now - it->second < options_.min_coverage_gain) {
          std::ostringstream reason;
          reason << "coverage stopped growing (" << 100.0 * coverage_now << "% at " << time_now
                 << " s)";
          stop_reason_ = reason.str();
        }
        break;
      }
    }
  }
  if (stop_reason_.empty() && policy_ != nullptr && options_.guidance.enabled &&
      options_.guidance.stop_when_explored && explored_ &&
      now >= options_.guidance.min_time_before_explored_s) {
    std::ostringstream reason;
    reason << "explored: no reachable frontier left (" << 100.0 * Score().coverage << "% at " << now
           << " s)";
    stop_reason_ = reason.str();
  }
  if (stop_reason_.empty() && now >= options_.max_time_s - 1e-9) {
    stop_reason_ = "time limit reached";
  }
}

mapping::MapSnapshot ActiveSlamSession::Map() const { return slam_->Snapshot(); }

MapScore ActiveSlamSession::Score() const {
  return ScoreMap(mapping::ToTrinaryMap(slam_->Snapshot()), truth_, reference_free_);
}

nlohmann::json ActiveSlamSession::Metrics() const {
  const MapScore score = Score();
  std::vector<mapping::Pose2> estimate = slam_->BestTrajectory();
  std::vector<mapping::Pose2> reference;
  for (const sim::Pose2& pose : true_poses_at_scans_) reference.push_back(ToMapping(pose));
  const size_t n = std::min(estimate.size(), reference.size());
  estimate.resize(n);
  reference.resize(n);
  double speed_sum = 0.0, distance = 0.0, policy_share_sum = 0.0;
  int shielded = 0;
  for (size_t i = 0; i < steps_.size(); ++i) {
    speed_sum += steps_[i].command.v_mps;
    policy_share_sum += steps_[i].policy_share;
    shielded += steps_[i].shielded ? 1 : 0;
    if (i > 0) {
      distance += std::hypot(steps_[i].X_WR.x - steps_[i - 1].X_WR.x,
                             steps_[i].X_WR.y - steps_[i - 1].X_WR.y);
    }
  }
  const double ate = n >= 2 ? mapping::AbsoluteTrajectoryErrorRmse(estimate, reference) : 0.0;
  const double odom_ate = [&] {
    if (steps_.size() < 2) return 0.0;
    std::vector<mapping::Pose2> odom, truth;
    for (const ActiveSlamStep& s : steps_) {
      odom.push_back(ToMapping(s.odometry));
      truth.push_back(ToMapping(s.X_WR));
    }
    return mapping::AbsoluteTrajectoryErrorRmse(odom, truth);
  }();
  return {
      {"simulated_s", steps_.empty() ? 0.0 : steps_.back().time_s},
      {"steps", steps_.size()},
      {"coverage", score.coverage},
      {"explored_m2", score.explored_m2},
      {"reachable_m2", score.reachable_m2},
      {"map_iou", score.iou},
      {"occupied_precision", score.occupied_precision},
      {"occupied_recall", score.occupied_recall},
      {"ate_rmse_m", ate},
      {"odom_ate_rmse_m", odom_ate},
      {"collisions", collisions_},
      {"mean_speed", steps_.empty() ? 0.0 : speed_sum / steps_.size()},
      {"distance_m", distance},
      {"scans_processed", slam_->processed_scans()},
      {"guidance", policy_ == nullptr          ? "teleop"
                   : options_.guidance.enabled ? "frontier"
                                               : "none"},
      {"weights", policy_ == nullptr ? "none" : rl::ToString(policy_->weights())},
      {"policy_share", steps_.empty() ? 1.0 : policy_share_sum / steps_.size()},
      {"shielded_steps", shielded},
      {"stop_reason", stop_reason_},
  };
}

void ActiveSlamSession::WriteOutputs(const std::filesystem::path& folder) const {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    throw InputError(folder.string() + ": cannot create the output folder: " + error.message());
  }
  const mapping::MapSnapshot snapshot = slam_->Snapshot();
  const mapping::TrinaryMap map = mapping::ToTrinaryMap(snapshot);
  mapping::WritePgmYaml(map, folder / "map");
  std::vector<mapping::Pose2> truth;
  for (const sim::Pose2& pose : true_poses_at_scans_) truth.push_back(ToMapping(pose));
  mapping::WriteMapPng(map, slam_->BestTrajectory(), folder / "map.png", truth);
  mapping::WriteTrajectoryCsv(slam_->BestTrajectory(), scan_times_s_,
                              folder / "trajectory_estimated.csv");
  mapping::WriteTrajectoryCsv(truth, scan_times_s_, folder / "trajectory_true.csv");
  std::ostringstream velocities;
  velocities << "time_s,v_mps,omega_radps,collision,policy_share,shielded\n";
  for (const ActiveSlamStep& step : steps_) {
    velocities << step.time_s << ',' << step.command.v_mps << ',' << step.command.omega_radps << ','
               << (step.collision ? 1 : 0) << ',' << step.policy_share << ','
               << (step.shielded ? 1 : 0) << '\n';
  }
  WriteFileAtomically(folder / "velocities.csv", velocities.str());
  WriteFileAtomically(folder / "metrics.json", Metrics().dump(2) + "\n");
}

}  // namespace asl::app
