#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <vector>

#include "mapping/motion_model.h"
#include "mapping/occupancy_grid.h"
#include "mapping/pose2.h"
#include "mapping/scan_matcher.h"
#include "mapping/sensor_data.h"

/// @file
/// A GMapping-style Rao-Blackwellized particle filter SLAM (Grisetti, Stachniss, Burgard,
/// "Improved Techniques for Grid Mapping with Rao-Blackwellized Particle Filters", 2007).
/// Each particle carries a pose, a weight, its own occupancy grid (copy-on-write patches shared
/// with its relatives) and its trajectory (a shared tree of nodes).

namespace asl::mapping {

/// Every tunable of the filter. The defaults are those of ROS slam_gmapping.
struct GMappingOptions {
  int particles = 30;               ///< particle count, usually 30..100
  double delta_m = 0.05;            ///< grid resolution (m)
  ScanMatcherOptions matcher;       ///< sigma, kernelSize, lstep, astep, iterations, lsigma, lskip
  double ogain = 3.0;               ///< gain smoothing the weights: w ∝ exp(l / (ogain·N))
  double minimum_score = 0.0;       ///< keep the odometry pose when the match scores below this
  MotionModelOptions motion;        ///< srr, srt, str, stt
  double linear_update_m = 1.0;     ///< process a scan after this much travel (m)
  double angular_update_rad = 0.5;  ///< ... or this much rotation (rad)
  double temporal_update_s = -1.0;  ///< ... or this much time (s); < 0 turns it off
  double resample_threshold = 0.5;  ///< resample when N_eff < threshold · N
  double max_range_m = 80.0;        ///< maxRange: longer readings are dropped (m)
  double max_urange_m = 80.0;       ///< maxUrange: readings are used up to this range (m)
  Pose2 X_RL;                       ///< laser pose in the robot frame (m, m, rad)
  /// What a processed scan writes into each particle's own map (the one it matches against).
  /// true: every cell a beam passes gets a visit and the endpoint cell a hit, so a cell is
  /// occupied while hits/visits > 0.1. false: only the endpoint cells get a hit, so every cell
  /// ever hit stays occupied; this is what slam_gmapping does (setgenerateMap(false)), which
  /// draws its published map separately along the best trajectory (see RenderMap()).
  bool particle_maps_trace_free_space = true;
  /// Improved proposal with K samples around the scan-matched mode (Gaussian fit, paper §IV);
  /// 0 keeps GMapping's own behaviour (the particle moves to the mode).
  int proposal_samples = 0;
  double proposal_range_m = 0.01;     ///< half-width of the sampling box around the mode (m)
  double proposal_range_rad = 0.005;  ///< half-width in heading (rad)
  /// Publish a snapshot for LatestSnapshot() after every this many processed scans (0: never).
  int snapshot_every = 0;
  uint64_t seed = 1;  ///< seeds the filter's random numbers; one seed reproduces a run

  /// A preset for a Turtlebot2 with a Kinect-like 2D scan (turtlebot_navigation's gmapping).
  static GMappingOptions Turtlebot();
};

/// The filter. Non-copyable; feed it from one thread, read LatestSnapshot() from any thread.
class GMapping {
 public:
  /// @throws InputError naming the option when an option is out of range.
  explicit GMapping(const GMappingOptions& options);
  ~GMapping();
  GMapping(const GMapping&) = delete;
  GMapping& operator=(const GMapping&) = delete;

  /// Moves every particle by the odometry increment since the last reading (motion model).
  void AddOdometry(const Odometry& odometry);

  /// Adds a scan taken at the last odometry pose; processes it (scan matching, weights,
  /// resampling, map update) when the robot moved or turned enough since the last processed
  /// scan, or on the first scan. Returns true when the scan was processed.
  bool AddScan(const LaserScan& scan);

  /// AddOdometry then AddScan.
  bool ProcessScan(const LaserScan& scan, const Odometry& odometry);

  /// The particle with the highest accumulated log-likelihood.
  int BestParticleIndex() const;
  /// Its map (a cheap copy sharing patches; keep it on this thread).
  OccupancyGrid BestMap() const;
  /// Its trajectory: one pose per scan given to AddScan (m, m, rad).
  std::vector<Pose2> BestTrajectory() const;
  /// The current pose of every particle.
  std::vector<Pose2> ParticlePoses() const;
  /// Normalised weights of the particles.
  std::vector<double> Weights() const;

  /// A snapshot of the best map, trajectory and particles, built now on the calling thread.
  /// With `particle_maps_trace_free_space` false the map holds only beam endpoints (no free
  /// cells); RenderMap() draws the full map along the trajectory.
  MapSnapshot Snapshot() const;
  /// The last snapshot published every `snapshot_every` processed scans; thread-safe (the lock
  /// only guards the pointer), null before the first one.
  std::shared_ptr<const MapSnapshot> LatestSnapshot() const;

  int scans() const { return scans_; }
  int processed_scans() const { return processed_scans_; }
  int resamplings() const { return resamplings_; }
  /// N_eff of the last processed scan's weights.
  double last_effective_sample_size() const { return last_neff_; }
  /// Distinct patch bytes referenced by all particles' maps (shared patches counted once).
  size_t MapMemoryBytes() const;
  const GMappingOptions& options() const { return options_; }

 private:
  struct TrajectoryNode;
  struct Particle;

  void ProcessCurrentScan(const LaserScan& scan);
  void RegisterScan(Particle& particle, const LaserScan& scan) const;
  void SampleAroundMode(Particle& particle, const PreparedScan& prepared, const Pose2& prior_mean,
                        const MotionNoiseSigmas& prior_sigmas);

  GMappingOptions options_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::optional<Pose2> last_odometry_;
  Pose2 odometry_at_last_processed_;
  double time_of_last_processed_s_ = 0.0;
  double linear_since_processed_m_ = 0.0;
  double angular_since_processed_rad_ = 0.0;
  int scans_ = 0;
  int processed_scans_ = 0;
  int resamplings_ = 0;
  double last_neff_ = 0.0;

  mutable std::mutex snapshot_mutex_;
  std::shared_ptr<const MapSnapshot> latest_snapshot_;
};

/// Draws a map from scratch with free space traced: scan i registered at robot pose X_WR[i]
/// with the range limits, laser pose and resolution of `options` (the map slam_gmapping
/// publishes, drawn along the best trajectory). @throws InputError when the sizes differ.
OccupancyGrid RenderMap(const std::vector<LaserScan>& scans, const std::vector<Pose2>& X_WR,
                        const GMappingOptions& options);

}  // namespace asl::mapping
