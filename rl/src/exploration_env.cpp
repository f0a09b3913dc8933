#include "rl/exploration_env.h"

#include <algorithm>
#include <cmath>

#include "common/assert.h"
#include "common/error.h"
#include "rl/exploration_run.h"

namespace asl::rl {
namespace {

std::vector<sim::VelocityCommand> DefaultDiscreteActions() {
  std::vector<sim::VelocityCommand> actions;
  for (double v : {0.1, 0.3, 0.5}) {
    for (double omega : {-M_PI / 3.0, -M_PI / 6.0, 0.0, M_PI / 6.0, M_PI / 3.0}) {
      actions.push_back({v, omega});
    }
  }
  return actions;
}

ExplorationEnvOptions Validated(ExplorationEnvOptions options) {
  const auto fail = [](const std::string& message) {
    throw InputError("exploration env options: " + message);
  };
  if (options.max_steps < 1) fail("max_steps must be >= 1 (the paper's MAX_T is 500)");
  if (!(options.v_half_range_mps >= 0.0) || !(options.omega_scale_radps >= 0.0) ||
      !std::isfinite(options.v_center_mps)) {
    fail("v_center_mps must be finite, v_half_range_mps and omega_scale_radps >= 0");
  }
  if (options.discrete_actions.empty()) options.discrete_actions = DefaultDiscreteActions();
  for (const sim::VelocityCommand& command : options.discrete_actions) {
    if (!std::isfinite(command.v_mps) || !std::isfinite(command.omega_radps)) {
      fail("discrete_actions must be finite");
    }
  }
  const SpinDetectorOptions& spin = options.reward.spin;
  if (!(spin.window_s > 0.0) || !(spin.min_turn_rad > 0.0) || !(spin.max_extent_m > 0.0)) {
    fail("spin_window_s, spin_min_turn_rad and spin_max_extent_m must be > 0");
  }
  // a detector that cannot fire would silently drop r_s from eq. (2)
  double fastest_turn_radps = options.omega_scale_radps;
  for (const sim::VelocityCommand& command : options.discrete_actions) {
    fastest_turn_radps = std::max(fastest_turn_radps, std::abs(command.omega_radps));
  }
  if (spin.window_s * fastest_turn_radps <= spin.min_turn_rad) {
    fail("spin_window_s = " + std::to_string(spin.window_s) + " s can never see a turn of " +
         std::to_string(spin.min_turn_rad) + " rad at the fastest turn rate, " +
         std::to_string(fastest_turn_radps) + " rad/s; make the window longer than " +
         std::to_string(spin.min_turn_rad / std::max(fastest_turn_radps, 1e-9)) + " s");
  }
  if (!std::isfinite(options.reward.new_ground_reward) ||
      !(options.reward.new_ground_cell_m > 0.0)) {
    fail("new_ground_reward must be finite and new_ground_cell_m > 0");
  }
  if (options.range_sectors < 0 || options.range_sectors > kMaxRangeSectors) {
    fail("range_sectors must be in [0, " + std::to_string(kMaxRangeSectors) +
         "] (0: no ranges in the state; e.g. 16)");
  }
  if (!(options.range_max_m >= 0.5 && options.range_max_m <= 12.0)) {
    fail("range_max_m must be in [0.5, 12] m (the lidar's reach; e.g. 2)");
  }
  if (options.range_history < 1 || options.range_history > kMaxRangeHistory) {
    fail("range_history must be in [1, " + std::to_string(kMaxRangeHistory) +
         "] scans (1: the last one only)");
  }
  if (options.range_history > 1 && options.range_sectors == 0) {
    fail("range_history > 1 keeps scans of the range sectors: set range_sectors too (e.g. 16)");
  }
  // α is the control period, so that Σ α·v is the distance driven
  options.reward.alpha = options.simulator.control_period_s;
  return options;
}

}  // namespace

ExplorationEnv::ExplorationEnv(const sim::WorldSpec& world, const sim::RobotModel& robot,
                               const ExplorationEnvOptions& options)
    : options_(Validated(options)),
      spin_detector_(options_.reward.spin),
      ground_(options_.reward.new_ground_cell_m) {
  simulator_ = std::make_unique<sim::Simulator>(world, robot, options_.simulator);
  scene_ = std::make_unique<sim::RenderScene>(world);
  camera_ = std::make_unique<sim::KinectCamera>(robot, options_.camera);
  if (options_.range_sectors > 0) {
    // beams evenly around the circle, kBeamsPerRangeSector of them centred in each sector,
    // sector 0 centred straight ahead
    sim::LidarOptions lidar;
    lidar.num_beams = options_.range_sectors * kBeamsPerRangeSector;
    lidar.fov_rad = 2.0 * M_PI;
    const double sector_rad = 2.0 * M_PI / options_.range_sectors;
    const double beam_rad = 2.0 * M_PI / lidar.num_beams;
    lidar.angle_min_rad = -0.5 * sector_rad + 0.5 * beam_rad;
    lidar.max_range_m = options_.range_max_m;
    lidar.seed = options_.camera.seed ^ 0x5851f42d4c957f2dULL;
    lidar_ = std::make_unique<sim::Lidar>(world, robot, lidar);
    sector_history_.assign(
        static_cast<size_t>(options_.range_sectors) * static_cast<size_t>(options_.range_history),
        1.0f);
  }
}

int StateSize(const ExplorationEnvOptions& options) {
  return (options.include_state ? 2 : 0) +
         std::max(options.range_sectors, 0) * std::max(options.range_history, 1);
}

ExplorationEnv::~ExplorationEnv() = default;

nlohmann::json ExplorationEnv::recorded_options() const { return EnvOptionsToJson(options_); }

ObservationSpec ExplorationEnv::observation_spec() const {
  return {.channels = options_.use_depth ? 4 : 3,
          .height = options_.camera.height,
          .width = options_.camera.width,
          .state_size = StateSize(options_)};
}

int ExplorationEnv::num_discrete_actions() const {
  return static_cast<int>(options_.discrete_actions.size());
}

sim::VelocityCommand ExplorationEnv::CommandFor(const Action& action) const {
  if (action.discrete >= 0) {
    ASL_DEMAND(action.discrete < num_discrete_actions());
    return options_.discrete_actions[static_cast<size_t>(action.discrete)];
  }
  const auto clip = [](float a) {
    return std::isfinite(a) ? std::clamp(static_cast<double>(a), -1.0, 1.0) : 0.0;
  };
  return {options_.v_center_mps + options_.v_half_range_mps * clip(action.continuous[0]),
          options_.omega_scale_radps * clip(action.continuous[1])};
}

void ExplorationEnv::Reset(uint64_t seed, Observation& obs) {
  simulator_->Reset(seed);
  camera_->Reseed(seed ^ 0x9e3779b97f4a7c15ULL);
  if (lidar_) lidar_->Reseed(seed ^ 0xd1b54a32d192ed03ULL);
  fill_history_ = true;
  spin_detector_.Reset();
  const sim::Pose2 pose = simulator_->robot_pose();
  spin_detector_.Update(0.0, pose.x, pose.y, pose.theta);
  ground_.Clear();
  if (options_.reward.new_ground_reward != 0.0) ground_.Add(pose.x, pose.y);
  steps_in_episode_ = 0;
  ++counters_.episodes;
  Observe({0.0, 0.0}, obs);
}

StepResult ExplorationEnv::Step(const Action& action, Observation& obs) {
  const sim::VelocityCommand command = CommandFor(action);
  const sim::StepResult physics = simulator_->Step(command);
  ++steps_in_episode_;
  ++counters_.steps;

  StepResult result;
  result.info.v_mps = command.v_mps;
  result.info.omega_radps = command.omega_radps;
  if (physics.failure) {
    // a numerical blow-up is not the policy's fault: no reward, cut the episode, count it
    ++counters_.numerical_failures;
    result.truncated = true;
    Observe(command, obs);
    return result;
  }
  const sim::Pose2 pose = simulator_->robot_pose();
  const bool spinning = spin_detector_.Update(simulator_->time_s(), pose.x, pose.y, pose.theta);
  const StepReward reward = ComputeReward(options_.reward, command.v_mps, command.omega_radps,
                                          physics.collision, spinning);
  result.reward = reward.reward;
  // the optional shaping: new ground pays (a collision step keeps its r_c alone); off, the
  // squares are not tracked at all
  if (options_.reward.new_ground_reward != 0.0 && ground_.Add(pose.x, pose.y) &&
      !physics.collision) {
    result.reward += options_.reward.new_ground_reward;
    result.info.shaping_reward = options_.reward.new_ground_reward;
  }
  result.collision = physics.collision;
  if (physics.collision) DescribeCollision(physics, pose, result.info);
  result.terminated = physics.collision && options_.end_episode_on_collision;
  result.info.simple_rotation = reward.kind == RewardCase::kSpin;
  result.info.x_m = pose.x;
  result.info.y_m = pose.y;
  result.truncated = !result.terminated && steps_in_episode_ >= options_.max_steps;
  counters_.collisions += physics.collision ? 1 : 0;
  counters_.spins += result.info.simple_rotation ? 1 : 0;
  Observe(command, obs);
  return result;
}

void ExplorationEnv::DescribeCollision(const sim::StepResult& physics, const sim::Pose2& pose,
                                       StepInfo& info) const {
  if (!physics.contact) return;
  const sim::Contact& contact = *physics.contact;
  const sim::WorldSpec& world = simulator_->world();
  if (contact.obstacle_index >= 0) {
    const sim::Obstacle& obstacle = world.obstacles[static_cast<size_t>(contact.obstacle_index)];
    info.collided_with =
        (obstacle.name.empty() ? "obstacle " + std::to_string(contact.obstacle_index)
                               : obstacle.name) +
        (obstacle.motion ? " (moving)" : "");
  } else if (contact.wall_index >= 0) {
    info.collided_with = "wall " + std::to_string(contact.wall_index);
  }
  const Eigen::Vector2d to_contact = contact.point_W - Eigen::Vector2d(pose.x, pose.y);
  info.collision_bearing_deg =
      sim::WrapAngle(std::atan2(to_contact.y(), to_contact.x()) - pose.theta) * 180.0 / M_PI;
}

void ExplorationEnv::Observe(const sim::VelocityCommand& last_command, Observation& obs) {
  scene_->SetObstaclePoses(simulator_->obstacle_poses());
  const sim::RgbdImage& image = camera_->Capture(*scene_, simulator_->robot_pose_3d());
  last_image_ = &image;

  // interleaved 8-bit RGB -> channel-major floats in [0, 1]
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  ASL_ASSERT(obs.image.size() == pixels * (options_.use_depth ? 4 : 3));
  constexpr float kScale = 1.0f / 255.0f;
  float* red = obs.image.data();
  float* green = red + pixels;
  float* blue = green + pixels;
  const uint8_t* rgb = image.rgb.data();
  for (size_t i = 0; i < pixels; ++i) {
    red[i] = rgb[3 * i] * kScale;
    green[i] = rgb[3 * i + 1] * kScale;
    blue[i] = rgb[3 * i + 2] * kScale;
  }
  if (options_.use_depth) {
    float* depth = blue + pixels;
    const float inverse_range = 1.0f / static_cast<float>(options_.camera.max_depth_m);
    for (size_t i = 0; i < pixels; ++i) {
      const float d = image.depth_m[i];
      depth[i] = std::isfinite(d) ? std::clamp(d * inverse_range, 0.0f, 1.0f) : 0.0f;
    }
  }
  if (options_.include_state) {
    const double v_range = std::max(options_.v_half_range_mps, 1e-9);
    const double omega_range = std::max(options_.omega_scale_radps, 1e-9);
    obs.state[0] = static_cast<float>(
        std::clamp((last_command.v_mps - options_.v_center_mps) / v_range, -1.0, 1.0));
    obs.state[1] =
        static_cast<float>(std::clamp(last_command.omega_radps / omega_range, -1.0, 1.0));
  }
  if (lidar_) {
    lidar_->Scan(simulator_->robot_pose(), simulator_->obstacle_poses(), simulator_->time_s(),
                 scan_);
    // nearest per sector over its beams; no return (+inf) reads the range's end (1), too close
    // (-inf, nearer than the lidar's 0.15 m minimum) reads 0
    const float inverse_range = 1.0f / static_cast<float>(options_.range_max_m);
    const size_t sectors = static_cast<size_t>(options_.range_sectors);
    // the older scans move one slot back; the newest goes first
    std::copy_backward(sector_history_.begin(), sector_history_.end() - sectors,
                       sector_history_.end());
    for (size_t i = 0; i < sectors; ++i) {
      float nearest = 1.0f;
      for (size_t j = 0; j < kBeamsPerRangeSector; ++j) {
        const float range = scan_.ranges_m[i * kBeamsPerRangeSector + j];
        nearest = std::min(nearest, std::isnan(range) ? 1.0f : range * inverse_range);
      }
      sector_history_[i] = std::clamp(nearest, 0.0f, 1.0f);
    }
    if (fill_history_) {
      for (size_t slot = sectors; slot < sector_history_.size(); slot += sectors) {
        std::copy_n(sector_history_.begin(), sectors, sector_history_.begin() + slot);
      }
      fill_history_ = false;
    }
    std::copy(sector_history_.begin(), sector_history_.end(),
              obs.state.begin() + (options_.include_state ? 2 : 0));
  }
}

EnvFactory MakeExplorationEnvFactory(const sim::WorldSpec& world, const sim::RobotModel& robot,
                                     const ExplorationEnvOptions& options) {
  // the factory owns its copies, so the caller's world and robot may go away
  auto shared_world = std::make_shared<const sim::WorldSpec>(world);
  auto shared_robot = std::make_shared<const sim::RobotModel>(robot);
  return [shared_world, shared_robot, options](int env_index) -> std::unique_ptr<Env> {
    ExplorationEnvOptions env_options = options;
    env_options.simulator.seed = options.simulator.seed + static_cast<uint64_t>(env_index);
    env_options.camera.seed = options.camera.seed + static_cast<uint64_t>(env_index);
    return std::make_unique<ExplorationEnv>(*shared_world, *shared_robot, env_options);
  };
}

}  // namespace asl::rl
