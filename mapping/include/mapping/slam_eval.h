#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mapping/gmapping.h"
#include "mapping/pose2.h"

/// @file
/// The whole SLAM evaluation on a recorded log (the engine of `asl slam-eval`): the log's
/// poses are the reference, odometry is made from the reference increments with seeded noise,
/// the SLAM runs on scans + noisy odometry, and its trajectory is scored against the reference.

namespace asl::mapping {

/// Odometry noise levels of the evaluation. Per increment (dx, dy, dθ) in the earlier pose's
/// frame, d = √(dx²+dy²), k = 1 (default) or 2 (strong), 0 (none):
///   dx' = dx·(1 + 0.02k) + N(0, (0.05k·d)²),  dy' = dy + N(0, (0.02k·d)²),
///   dθ' = dθ + 0.005k·d + N(0, (k·(0.02|dθ| + 0.01d))²).
enum class OdometryNoise { kNone, kDefault, kStrong };

/// "none" | "default" | "strong". @throws InputError for anything else.
OdometryNoise ParseOdometryNoise(const std::string& name);

/// Odometry starting at reference[0] and integrating the noisy increments.
std::vector<Pose2> MakeNoisyOdometry(const std::vector<Pose2>& reference, OdometryNoise noise,
                                     uint64_t seed);

/// The filter settings of the evaluation: ROS defaults, but every scan is processed
/// (linear_update 0, angular_update 0), as in the GMapping runs we compare against; the
/// matcher's sub-cell refinement is on (5 rounds); the free-in-front rule is off, as it is in
/// effect in openslam_gmapping (Intel seeds 1 / 2 / 3: ATE 0.096 / 0.124 / 0.111 m with it,
/// 0.078 / 0.057 / 0.078 m without); and the rotation noise of the motion model is half of
/// ROS's (srt = stt = 0.1 instead of 0.2; srr = str = 0.1 as ROS): with ROS's, ~13% of the
/// particles' matches on Intel end in a wrong optimum, the filter resamples twice as often,
/// and ATE is 0.078 / 0.057 / 0.078 m instead of 0.046 / 0.065 / 0.078 m (docs/BENCHMARKS.md).
GMappingOptions SlamEvalFilterOptions();

struct SlamEvalOptions {
  std::filesystem::path log_path;  ///< CARMEN log, plain or gzip
  OdometryNoise noise = OdometryNoise::kDefault;
  uint64_t seed = 1;                               ///< seeds the odometry noise and the filter
  int max_scans = 0;                               ///< use only the first N scans (0: all)
  GMappingOptions slam = SlamEvalFilterOptions();  ///< seed and X_RL are set by the evaluation
  /// Readings at or beyond this are "no return" (m); below ACES's 50.0 m marker.
  float no_return_range_m = 49.9f;
  std::filesystem::path out_dir;         ///< map files go here (empty: none written)
  std::string map_name = "map";          ///< stem of the map files in out_dir
  std::filesystem::path noisy_log_path;  ///< write the exact noisy input here (empty: no)
  std::function<void(int done, int total)> progress;  ///< called after every scan (optional)
};

struct SlamEvalResult {
  int scans = 0;            ///< scans given to the filter
  int processed_scans = 0;  ///< scans that updated it
  int resamplings = 0;
  double ate_rmse_m = 0.0;       ///< SLAM trajectory vs reference, after SE(2) alignment
  double odom_ate_rmse_m = 0.0;  ///< noisy odometry vs reference, after SE(2) alignment
  double rpe_1m_m = 0.0;         ///< relative pose error RMSE over 1 m of travel
  double rpe_5m_m = 0.0;         ///< ... over 5 m
  double odom_rpe_1m_m = 0.0;
  double odom_rpe_5m_m = 0.0;
  double log_duration_s = 0.0;   ///< last minus first scan timestamp
  double processing_s = 0.0;     ///< wall time spent in the filter
  double ms_per_scan = 0.0;      ///< processing_s / scans, in ms
  double realtime_factor = 0.0;  ///< log_duration_s / processing_s
  /// CPU time of the filter's thread (s): the wall time without other processes' share of the
  /// core, for machines that are busy with something else
  double processing_cpu_s = 0.0;
  double realtime_factor_cpu = 0.0;  ///< log_duration_s / processing_cpu_s
  double peak_rss_mb = 0.0;          ///< peak resident memory of the process (MiB)
  /// peak_rss_mb minus the resident memory when the evaluation started (MiB): what the log,
  /// the filter and its maps add, without the program's own code and libraries
  double peak_rss_growth_mb = 0.0;
  double peak_map_mb = 0.0;      ///< peak distinct map patch memory of all particles (MiB)
  double best_map_mb = 0.0;      ///< patch memory of the best particle's final map alone (MiB)
  std::vector<Pose2> reference;  ///< per scan
  std::vector<Pose2> odometry;   ///< per scan, noisy
  std::vector<Pose2> estimate;   ///< per scan, best particle at the end
  std::vector<std::string> files_written;
};

/// Runs the evaluation. @throws InputError for a bad log or option.
SlamEvalResult RunSlamEval(const SlamEvalOptions& options);

/// Peak resident set size of this process (MiB), from /proc/self/status; 0 if unknown.
double PeakResidentMegabytes();
/// Current resident set size of this process (MiB), from /proc/self/status; 0 if unknown.
double ResidentMegabytes();

}  // namespace asl::mapping
