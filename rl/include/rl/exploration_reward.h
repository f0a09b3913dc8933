#pragma once

#include <deque>

/// @file
/// The paper's reward, eq. (2), and the "simple rotation" detector it needs. Torch-free and
/// sim-free so that it is tested alone:
///
///     r = r_c              on collision (the episode ends)
///         r_s              when the robot is circling ("simple rotation")
///         α · v · cos ω    otherwise
///
/// With α = the control period (0.2 s) and v ≤ 0.5 m/s a step is worth at most 0.1, so a
/// perfect 500-step episode is worth 50: the scale of the paper's Table 2.

namespace asl::rl {

/// How circling on the spot is caught. With |ω| ≤ π/3 rad/s a full turn takes at least 6 s, so
/// the window must be longer than that for the detector to be able to fire at all (the env
/// refuses a window that cannot). The defaults catch circling on the spot but let a wide,
/// gentle loop through: the 2.3 m loop at 0.5 m/s that PPO policies settle into on
/// simple.json takes 14.6 s per turn (docs/RESULTS.md, "What the policies learned");
/// window_s = 30 with max_extent_m = 4 catches it (`--spin-window 30 --spin-extent 4`).
struct SpinDetectorOptions {
  double window_s = 10.0;  ///< sliding window length (s); must exceed 2π / ω_max
  double min_turn_rad = 2.0 * 3.14159265358979323846;  ///< net heading change that counts
  double max_extent_m =
      1.0;  ///< the robot stayed within this distance of the window's first position
};

/// Detects circling: over the last `window_s` seconds the net (signed, unwrapped) heading
/// change exceeded `min_turn_rad` in magnitude while every position stayed within
/// `max_extent_m` of the oldest one. After it fires the window is cleared, so a robot that keeps
/// circling is caught once per full turn, not on every step.
class SpinDetector {
 public:
  explicit SpinDetector(const SpinDetectorOptions& options = {});

  /// Adds one control step's pose (m, m, rad) at time `time_s`; returns true when it fires.
  bool Update(double time_s, double x_m, double y_m, double theta_rad);
  /// Forgets the history (call on episode reset).
  void Reset();

 private:
  struct Sample {
    double time_s;
    double x_m;
    double y_m;
    double turn_rad;  // heading change since the previous sample, wrapped to (-π, π]
  };
  SpinDetectorOptions options_;
  std::deque<Sample> window_;
  double last_theta_rad_ = 0.0;
  bool has_last_ = false;
};

/// The constants of eq. (2).
struct RewardOptions {
  double collision_reward = -10.0;  ///< r_c, given once; the episode ends
  double spin_reward = -0.5;        ///< r_s, given on each step the spin detector fires
  double alpha = 0.2;  ///< α (s): the control period, so Σ α·v is the distance driven (m)
  SpinDetectorOptions spin;
  /// Optional training shaping, not part of eq. (2) (0: the paper's reward). Paid on each step
  /// that takes the robot's centre into a square of side `new_ground_cell_m` it has not been
  /// in during the episode, so that covering ground pays and driving a loop does not. The
  /// trainers learn from it; episode returns in episodes.csv and `asl eval` leave it out
  /// (StepInfo::shaping_reward), so shaped and unshaped runs are scored alike.
  double new_ground_reward = 0.0;
  double new_ground_cell_m = 0.5;  ///< (m) about the robot's diameter
};

/// Which case of eq. (2) a step fell into.
enum class RewardCase { kMotion, kSpin, kCollision };

struct StepReward {
  double reward = 0.0;
  RewardCase kind = RewardCase::kMotion;
};

/// Eq. (2) for one step: the applied command (v, ω) and what happened.
StepReward ComputeReward(const RewardOptions& options, double v_mps, double omega_radps,
                         bool collision, bool spinning);

}  // namespace asl::rl
