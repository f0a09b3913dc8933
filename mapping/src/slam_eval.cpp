#include "mapping/slam_eval.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

#include <time.h>

#include "common/error.h"
#include "mapping/carmen_log.h"
#include "mapping/map_io.h"
#include "mapping/metrics.h"

namespace asl::mapping {

OdometryNoise ParseOdometryNoise(const std::string& name) {
  if (name == "none") return OdometryNoise::kNone;
  if (name == "default") return OdometryNoise::kDefault;
  if (name == "strong") return OdometryNoise::kStrong;
  throw InputError("odometry noise must be none, default or strong (got '" + name + "')");
}

std::vector<Pose2> MakeNoisyOdometry(const std::vector<Pose2>& reference, OdometryNoise noise,
                                     uint64_t seed) {
  std::vector<Pose2> odometry;
  if (reference.empty()) return odometry;
  const double k =
      noise == OdometryNoise::kNone ? 0.0 : (noise == OdometryNoise::kDefault ? 1.0 : 2.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  odometry.reserve(reference.size());
  odometry.push_back(reference.front());
  for (size_t i = 1; i < reference.size(); ++i) {
    const Pose2 d = Between(reference[i - 1], reference[i]);
    const double dist = std::hypot(d.x, d.y);
    // draw all three every step (even for k = 0) so the streams of the levels line up
    const double nx = normal(rng), ny = normal(rng), nt = normal(rng);
    Pose2 noisy;
    noisy.x = d.x * (1.0 + 0.02 * k) + 0.05 * k * dist * nx;
    noisy.y = d.y + 0.02 * k * dist * ny;
    noisy.theta = d.theta + 0.005 * k * dist + k * (0.02 * std::abs(d.theta) + 0.01 * dist) * nt;
    odometry.push_back(Compose(odometry.back(), noisy));
  }
  return odometry;
}

GMappingOptions SlamEvalFilterOptions() {
  GMappingOptions options;
  options.linear_update_m = 0.0;
  options.angular_update_rad = 0.0;
  options.matcher.refine_iterations = 5;
  options.matcher.require_free_in_front = false;
  // half of ROS's rotation noise: srt = stt = 0.2 spread the particles' headings by ~11° per
  // metre, beyond what the hill climbing pulls back into the right optimum
  options.motion.srt = 0.1;
  options.motion.stt = 0.1;
  return options;
}

namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

namespace {

// A "Vm...:" line of /proc/self/status in MiB; 0 if unknown.
double StatusMegabytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;
  }
  return 0.0;
}

}  // namespace

double PeakResidentMegabytes() { return StatusMegabytes("VmHWM:"); }

double ResidentMegabytes() { return StatusMegabytes("VmRSS:"); }

SlamEvalResult RunSlamEval(const SlamEvalOptions& options) {
  ThrowUnless(options.max_scans >= 0, "slam-eval: max_scans must be >= 0");
  const double rss_at_start_mb = ResidentMegabytes();
  CarmenLog log =
      ReadCarmenLog(options.log_path, {.flaser_range_max_m = options.no_return_range_m});
  const std::string source = options.log_path.string();
  ThrowUnless(log.scans.size() >= 2, source +
                                         ": needs at least 2 FLASER or ROBOTLASER1 scans, found " +
                                         std::to_string(log.scans.size()));
  if (options.max_scans > 0 && log.scans.size() > size_t(options.max_scans)) {
    log.scans.resize(size_t(options.max_scans));
  }

  // the laser offset from the log's parameters (CARMEN: forward offset in m)
  GMappingOptions slam = options.slam;
  for (const auto& [name, value] : log.params) {
    if (name == "robot_frontlaser_offset")
      slam.X_RL = {std::strtod(value.c_str(), nullptr), 0.0, 0.0};
  }
  slam.seed = options.seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;

  // reference (paired by scan index, never by time) and noisy odometry
  SlamEvalResult result;
  result.reference.reserve(log.scans.size());
  for (const CarmenScan& scan : log.scans) result.reference.push_back(scan.X_OR);
  result.odometry = MakeNoisyOdometry(result.reference, options.noise, options.seed);

  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);
  if (!options.noisy_log_path.empty()) {
    CarmenLog noisy;
    noisy.params = log.params;
    for (size_t i = 0; i < log.scans.size(); ++i) {
      CarmenScan scan = log.scans[i];
      scan.X_OR = result.odometry[i];
      scan.X_WL = Compose(result.odometry[i], slam.X_RL);
      CarmenOdometry odometry;
      odometry.line = scan.line;
      odometry.time_s = scan.scan.time_s;
      odometry.X_OR = scan.X_OR;
      noisy.odometry.push_back(odometry);
      noisy.scans.push_back(std::move(scan));
    }
    WriteCarmenLog(options.noisy_log_path, noisy);
    result.files_written.push_back(options.noisy_log_path.string());
  }

  // run the filter
  GMapping filter(slam);
  double peak_map_bytes = 0.0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LaserScan& scan = log.scans[i].scan;
    filter.ProcessScan(scan, {.time_s = scan.time_s, .X_OR = result.odometry[i]});
    if ((i & 31) == 0 || i + 1 == log.scans.size()) {
      peak_map_bytes = std::max(peak_map_bytes, double(filter.MapMemoryBytes()));
    }
    if (options.progress) options.progress(int(i + 1), int(log.scans.size()));
  }
  const auto stop = std::chrono::steady_clock::now();
  result.processing_cpu_s = ThreadCpuSeconds() - cpu_start;

  // score
  result.scans = filter.scans();
  result.processed_scans = filter.processed_scans();
  result.resamplings = filter.resamplings();
  result.estimate = filter.BestTrajectory();
  ThrowUnless(result.estimate.size() == result.reference.size(),
              "slam-eval: internal: trajectory and reference differ in length");
  result.ate_rmse_m = AbsoluteTrajectoryErrorRmse(result.estimate, result.reference);
  result.odom_ate_rmse_m = AbsoluteTrajectoryErrorRmse(result.odometry, result.reference);
  result.rpe_1m_m =
      ComputeRelativePoseError(result.estimate, result.reference, 1.0).translation_rmse_m;
  result.rpe_5m_m =
      ComputeRelativePoseError(result.estimate, result.reference, 5.0).translation_rmse_m;
  result.odom_rpe_1m_m =
      ComputeRelativePoseError(result.odometry, result.reference, 1.0).translation_rmse_m;
  result.odom_rpe_5m_m =
      ComputeRelativePoseError(result.odometry, result.reference, 5.0).translation_rmse_m;
  result.processing_s = std::chrono::duration<double>(stop - start).count();
  result.log_duration_s = log.scans.back().scan.time_s - log.scans.front().scan.time_s;
  result.ms_per_scan = 1000.0 * result.processing_s / double(result.scans);
  result.realtime_factor =
      result.processing_s > 0 ? result.log_duration_s / result.processing_s : 0;
  result.realtime_factor_cpu =
      result.processing_cpu_s > 0 ? result.log_duration_s / result.processing_cpu_s : 0;
  result.peak_map_mb = peak_map_bytes / (1024.0 * 1024.0);
  result.best_map_mb = double(filter.BestMap().PatchBytes()) / (1024.0 * 1024.0);
  result.peak_rss_mb = PeakResidentMegabytes();
  result.peak_rss_growth_mb = result.peak_rss_mb - rss_at_start_mb;

  // map files: PGM+YAML, PNG (SLAM red, reference aligned onto it in blue), trajectory CSV
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    MapSnapshot snapshot = filter.Snapshot();
    if (!slam.particle_maps_trace_free_space) {
      // the particles' maps hold only endpoints: draw the map along the best trajectory
      std::vector<LaserScan> scans;
      scans.reserve(log.scans.size());
      for (const CarmenScan& scan : log.scans) scans.push_back(scan.scan);
      snapshot = RenderMap(scans, result.estimate, slam).Snapshot();
    }
    const TrinaryMap map = ToTrinaryMap(snapshot);
    const std::filesystem::path stem = options.out_dir / options.map_name;
    WritePgmYaml(map, stem);
    const Pose2 T = AlignSE2(result.reference, result.estimate);
    std::vector<Pose2> aligned_reference;
    for (const Pose2& p : result.reference) aligned_reference.push_back(Compose(T, p));
    WriteMapPng(map, result.estimate, stem.string() + ".png", aligned_reference);
    std::vector<double> times;
    for (const CarmenScan& scan : log.scans) times.push_back(scan.scan.time_s);
    WriteTrajectoryCsv(result.estimate, times, stem.string() + "_trajectory.csv");
    for (const char* suffix : {".pgm", ".yaml", ".png", "_trajectory.csv"}) {
      result.files_written.push_back(stem.string() + suffix);
    }
  }
  return result;
}

}  // namespace asl::mapping
