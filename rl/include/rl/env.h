#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

/// @file
/// The environment contract between the trainer and a task (the exploration environment over
/// the simulator, or the synthetic test tasks). Torch-free and sim-free.
///
/// How the trainer uses an Env (implementers can rely on this):
/// - The trainer builds N environments through an `EnvFactory`, each on the worker thread that
///   will step it, and afterwards touches environment `i` only from that same thread. An Env
///   therefore needs no locking, but must not share mutable state with other Env instances
///   (one `sim::Simulator` each).
/// - `Reset(seed, obs)` starts an episode; `seed` is drawn from a per-environment
///   `std::mt19937_64` seeded from the run's seed, so one run seed reproduces every episode.
///   The Env must derive all randomness of the episode (spawn pose, obstacle phases, sensor
///   noise) from `seed` alone.
/// - `Step(action, obs)` applies one control period and writes the next observation. When the
///   returned result has `terminated` or `truncated` set, `obs` must hold the *final*
///   observation of the episode (it is used to bootstrap the value of a time-limit truncation),
///   and the trainer then calls `Reset` before the next `Step`.
/// - Observations are written into the caller's buffers, which keep their size between calls
///   (`image.size() == spec.image_size()`, `state.size() == spec.state_size`), so an Env can
///   fill them without allocating.

namespace asl::rl {

/// Shape of what an Env observes. One frame; frame stacking is done by the trainer
/// (ObservationOptions::frame_stack), so an Env never stacks frames itself.
struct ObservationSpec {
  int channels = 3;    ///< image channels: 3 for RGB, 4 for RGB-D
  int height = 60;     ///< image rows, pixels (the Kinect image downscaled: 60)
  int width = 80;      ///< image columns, pixels (80)
  int state_size = 0;  ///< length of the optional state vector (e.g. 2 for last v, ω); 0: none

  /// Number of floats in one image, channels·height·width.
  int image_size() const { return channels * height * width; }
  bool operator==(const ObservationSpec&) const = default;
};

/// "CxHxW images and S state values", for errors about mismatched observations.
inline std::string ToString(const ObservationSpec& spec) {
  return std::to_string(spec.channels) + "x" + std::to_string(spec.height) + "x" +
         std::to_string(spec.width) + " images and " + std::to_string(spec.state_size) +
         " state values";
}

/// One observation. Values should be normalised (images in [0, 1], state roughly in [-1, 1]).
struct Observation {
  /// Channel-major image: value of channel c, row y, column x at `image[(c·height + y)·width + x]`,
  /// size `channels·height·width`. Row 0 is the top of the image.
  std::vector<float> image;
  /// The small state vector, size `state_size` (empty when the spec has none).
  std::vector<float> state;

  /// Sizes both buffers for `spec` (contents zeroed).
  void Resize(const ObservationSpec& spec) {
    image.assign(static_cast<size_t>(spec.image_size()), 0.0f);
    state.assign(static_cast<size_t>(spec.state_size), 0.0f);
  }
};

/// One action. Continuous policies (PPO, RPPO) set `continuous`; discrete ones (D3QN) set
/// `discrete`.
struct Action {
  /// The raw 2-D Gaussian sample (a₀, a₁), *unclipped*. The Env clips it to [-1, 1] and scales
  /// it itself; for the exploration env v = 0.3 + 0.2·a₀ m/s and ω = (π/3)·a₁ rad/s.
  std::array<float, 2> continuous{};
  /// Index in [0, Env::num_discrete_actions()), or -1 when the action is continuous.
  int discrete = -1;
};

/// Diagnostics of one step, for the per-episode statistics (not used for learning).
struct StepInfo {
  double v_mps = 0.0;            ///< forward velocity command actually applied, m/s
  double omega_radps = 0.0;      ///< yaw-rate command actually applied, rad/s
  bool simple_rotation = false;  ///< the step was a "simple rotation" (r_s was given)
  /// The part of StepResult::reward that is training shaping rather than the task's reward;
  /// episode returns (training statistics, evaluation) are summed without it.
  double shaping_reward = 0.0;
  /// The robot's true position after the step (m, world frame), for reports of where it went
  /// (EvaluatedEpisode::visited_area_m2). NaN when the env has no position.
  double x_m = std::numeric_limits<double>::quiet_NaN();
  double y_m = std::numeric_limits<double>::quiet_NaN();
  /// On a collision: what the robot hit, for reports (e.g. "column 2 (moving)"; empty when the
  /// env does not say).
  std::string collided_with;
  /// On a collision: where on the robot it was hit, as a bearing in the robot's frame (deg;
  /// 0 = straight ahead, ±180 = from behind, positive to the left). NaN when unknown.
  double collision_bearing_deg = std::numeric_limits<double>::quiet_NaN();
};

/// The outcome of one `Env::Step`.
struct StepResult {
  double reward = 0.0;  ///< reward of this transition
  bool terminated =
      false;  ///< a true terminal state (collision, goal): value of the next state is 0
  bool truncated = false;  ///< cut by the time limit (MAX_T): the trainer bootstraps V(final obs)
  bool collision = false;  ///< the robot collided in this step (usually also `terminated`)
  StepInfo info;
};

/// A task the trainer can learn. See the file comment for the threading and reset contract.
class Env {
 public:
  virtual ~Env() = default;

  /// Shape of the observations this Env writes. Must not change over the Env's lifetime.
  virtual ObservationSpec observation_spec() const = 0;

  /// Number of discrete actions for a discrete agent; 0 when only continuous actions exist.
  virtual int num_discrete_actions() const { return 0; }

  /// Starts a new episode whose randomness is derived from `seed`, and writes the first
  /// observation into `obs` (already sized for `observation_spec()`).
  virtual void Reset(uint64_t seed, Observation& obs) = 0;

  /// Applies `action` for one control period and writes the next observation into `obs`.
  /// @pre `Reset` was called since the last step that ended an episode.
  virtual StepResult Step(const Action& action, Observation& obs) = 0;

  /// The env's options as a checkpoint records them, so that a policy file carried away from
  /// its run folder still acts in the env it was trained in (the exploration env: the "env"
  /// object of its run.json, camera field of view and rewards included). Null, the default:
  /// the checkpoint records none. A wrapping Env must pass its inner Env's on.
  virtual nlohmann::json recorded_options() const { return nullptr; }
};

/// Makes the environment with index `env_index` in [0, N). Called on the worker thread that
/// will own and step it (so thread-local resources of a simulator are created there).
using EnvFactory = std::function<std::unique_ptr<Env>(int env_index)>;

}  // namespace asl::rl
