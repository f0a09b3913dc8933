#pragma once

#include <memory>
#include <vector>

#include "rl/env.h"
#include "rl/exploration_reward.h"
#include "rl/ground_coverage.h"
#include "sim/camera.h"
#include "sim/lidar.h"
#include "sim/robot_model.h"
#include "sim/simulator.h"
#include "sim/world_spec.h"

/// @file
/// The paper's exploration task over one sim::Simulator: the robot sees its Kinect image and
/// earns α·v·cos ω per step for driving on without colliding (eq. (2), rl/exploration_reward.h).

namespace asl::rl {

/// Everything tunable of an ExplorationEnv; validated by its constructor.
struct ExplorationEnvOptions {
  sim::SimulatorOptions simulator;  ///< drive model, control period (α follows it), noise
  /// The camera. The image is downscaled only by choosing a small resolution: the policy's
  /// default is 80 × 60, as rendered.
  sim::KinectOptions camera;
  bool use_depth = false;      ///< RGB-D (4 channels; depth / max_depth_m, invalid = 0) or RGB (3)
  bool include_state = false;  ///< a state vector (last v, ω), each scaled to [-1, 1]
  /// Beyond the paper's camera-only observation: the robot's lidar (`laser_link`, a level
  /// scan at its height) split into this many equal sectors around the robot, each giving its
  /// nearest range / range_max_m in [0, 1] (nothing within range_max_m: 1), appended to the
  /// state vector after (v, ω). Sector i is centred on bearing i·360°/N counter-clockwise from
  /// straight ahead (0: ahead, N/4: left, N/2: behind). 0: none, the paper's observation.
  int range_sectors = 0;
  double range_max_m = 2.0;  ///< ranges are scaled by and clipped to this (m)
  /// The sectors of this many scans, newest first, one control period apart (1: the last
  /// scan only). With more, the state says which way a moving obstacle goes, as a stack of
  /// frames does for the image; a new episode starts with every slot the first scan.
  int range_history = 1;
  int max_steps = 500;  ///< MAX_T: an episode is truncated after this many steps
  /// Training ends an episode on a collision (terminated). Active SLAM keeps going instead:
  /// the robot stays where it stopped and the policy may turn away (the step still pays r_c).
  bool end_episode_on_collision = true;
  RewardOptions reward;  ///< eq. (2); reward.alpha is set to the control period
  /// Continuous actions: v = v_center + v_half_range · clip(a₀), ω = omega_scale · clip(a₁),
  /// clip to [-1, 1]. The defaults map [-1, 1]² onto the paper's v ∈ [0.1, 0.5], |ω| ≤ π/3.
  double v_center_mps = 0.3;
  double v_half_range_mps = 0.2;
  double omega_scale_radps = M_PI / 3.0;
  /// Discrete actions (D3QN): the (v, ω) of each index. Empty: the default 3 × 5 grid,
  /// v ∈ {0.1, 0.3, 0.5} m/s × ω ∈ {-π/3, -π/6, 0, π/6, π/3} rad/s.
  std::vector<sim::VelocityCommand> discrete_actions;
};

/// The range sectors' bounds (ExplorationEnvOptions::range_sectors; up to one per 5°).
inline constexpr int kMaxRangeSectors = 72;
/// Lidar beams per range sector: a sector reads the nearest of them.
inline constexpr int kBeamsPerRangeSector = 4;
/// The most scans ExplorationEnvOptions::range_history keeps.
inline constexpr int kMaxRangeHistory = 8;

/// The length of the state vector these options give: 2 with include_state, plus the sectors
/// of every scan kept.
int StateSize(const ExplorationEnvOptions& options);

/// Counters over the env's lifetime (diagnostics; thread-compatible like the env).
struct ExplorationEnvCounters {
  int64_t episodes = 0;
  int64_t steps = 0;
  int64_t collisions = 0;
  int64_t spins = 0;               ///< steps that got r_s
  int64_t numerical_failures = 0;  ///< simulator failures (non-finite or flipped), episode cut
};

/// One robot in one world. Owns its Simulator, scene and camera: one per thread.
class ExplorationEnv final : public Env {
 public:
  /// `world` and `robot` are copied by the simulator. @throws InputError for bad options or a
  /// world without a collision-free spawn.
  ExplorationEnv(const sim::WorldSpec& world, const sim::RobotModel& robot,
                 const ExplorationEnvOptions& options);
  ~ExplorationEnv() override;

  ObservationSpec observation_spec() const override;
  int num_discrete_actions() const override;
  /// A new episode: random collision-free spawn and moving-obstacle phases, all from `seed`.
  void Reset(uint64_t seed, Observation& obs) override;
  /// One control period. A collision ends the episode (terminated, r_c); MAX_T truncates it; a
  /// numerical failure of the simulator is counted and truncates it (no reward).
  StepResult Step(const Action& action, Observation& obs) override;
  /// EnvOptionsToJson(options()): what run.json stores of the env (rl/exploration_run.h).
  nlohmann::json recorded_options() const override;

  /// The (v, ω) an action is applied as (after clipping or table look-up).
  sim::VelocityCommand CommandFor(const Action& action) const;

  const sim::Simulator& simulator() const { return *simulator_; }
  /// The last image the camera captured (for display).
  const sim::RgbdImage& last_image() const { return *last_image_; }
  const ExplorationEnvCounters& counters() const { return counters_; }
  const ExplorationEnvOptions& options() const { return options_; }

 private:
  void Observe(const sim::VelocityCommand& last_command, Observation& obs);
  /// Fills info.collided_with and collision_bearing_deg from the simulator's contact.
  void DescribeCollision(const sim::StepResult& physics, const sim::Pose2& pose,
                         StepInfo& info) const;

  ExplorationEnvOptions options_;
  std::unique_ptr<sim::Simulator> simulator_;
  std::unique_ptr<sim::RenderScene> scene_;
  std::unique_ptr<sim::KinectCamera> camera_;
  std::unique_ptr<sim::Lidar> lidar_;  ///< only with range_sectors > 0
  sim::LaserScan scan_;                ///< the last scan, reused
  /// range_history scans' sectors, newest first (range_sectors each)
  std::vector<float> sector_history_;
  bool fill_history_ = true;  ///< the next observation starts an episode: fill every slot
  const sim::RgbdImage* last_image_ = nullptr;
  SpinDetector spin_detector_;
  GroundCoverage ground_;  ///< this episode's squares, for reward.new_ground_reward
  int steps_in_episode_ = 0;
  ExplorationEnvCounters counters_;
};

/// Makes env i with simulator seed `base_seed + i` (episodes are then seeded by the trainer).
EnvFactory MakeExplorationEnvFactory(const sim::WorldSpec& world, const sim::RobotModel& robot,
                                     const ExplorationEnvOptions& options);

}  // namespace asl::rl
