// How far from the right pose can the scan matcher start and still end there? Builds a map
// with the slam-eval filter on the first scans of a CARMEN log, then re-matches scans against
// the best particle's map from start poses offset by Gaussian noise of the motion model's size
// and counts the matches that end more than 0.1 m or 0.05 rad from the particle's pose.
//
//   match_basin LOG [SCANS=400] [SEED=1] [STARTS=40]
//
// The σ pairs are those of the filter's motion model for a 1 m straight move: ROS's
// (σxy 0.1 m, σθ 0.2 rad), half of its rotation, half of its translation, half of both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "mapping/carmen_log.h"
#include "mapping/gmapping.h"
#include "mapping/scan_matcher.h"
#include "mapping/slam_eval.h"

int main(int argc, char** argv) {
  using namespace asl::mapping;
  if (argc < 2) {
    std::fprintf(stderr, "usage: match_basin LOG [SCANS=400] [SEED=1] [STARTS=40]\n");
    return 2;
  }
  const size_t max_scans = argc > 2 ? size_t(std::atoi(argv[2])) : 400;
  const uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const int starts = argc > 4 ? std::atoi(argv[4]) : 40;

  CarmenLog log = ReadCarmenLog(argv[1], {.flaser_range_max_m = 49.9f});
  if (log.scans.size() > max_scans) log.scans.resize(max_scans);
  std::vector<Pose2> reference;
  for (const CarmenScan& scan : log.scans) reference.push_back(scan.X_OR);
  const std::vector<Pose2> odometry = MakeNoisyOdometry(reference, OdometryNoise::kDefault, seed);
  GMappingOptions options = SlamEvalFilterOptions();
  options.seed = seed;
  GMapping filter(options);
  for (size_t i = 0; i < log.scans.size(); ++i) {
    filter.ProcessScan(log.scans[i].scan,
                       {.time_s = log.scans[i].scan.time_s, .X_OR = odometry[i]});
  }
  const OccupancyGrid map = filter.BestMap();
  const std::vector<Pose2> poses = filter.BestTrajectory();

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::printf("%zu scans of %s, seed %llu, %d starts per scan\n", log.scans.size(), argv[1],
              (unsigned long long)seed, starts);
  std::printf("sigma_xy_m sigma_theta_rad  failed  of  converged_rms_m converged_rms_rad\n");
  const double sigmas[4][2] = {{0.1, 0.2}, {0.1, 0.1}, {0.05, 0.2}, {0.05, 0.1}};
  for (const auto& sigma : sigmas) {
    int failed = 0, converged = 0;
    double sum_d2 = 0.0, sum_t2 = 0.0;
    for (size_t i = 50; i < poses.size(); i += 25) {
      const PreparedScan prepared = PrepareScan(
          log.scans[i].scan, options.X_RL, options.max_range_m, options.matcher, options.delta_m);
      for (int k = 0; k < starts; ++k) {
        const Pose2 start{poses[i].x + sigma[0] * normal(rng), poses[i].y + sigma[0] * normal(rng),
                          NormalizeAngle(poses[i].theta + sigma[1] * normal(rng))};
        const MatchResult match = OptimizePose(map, start, prepared, options.matcher);
        const double d = std::hypot(match.X_WR.x - poses[i].x, match.X_WR.y - poses[i].y);
        const double t = std::abs(NormalizeAngle(match.X_WR.theta - poses[i].theta));
        if (d > 0.1 || t > 0.05) {
          ++failed;
          continue;
        }
        ++converged;
        sum_d2 += d * d;
        sum_t2 += t * t;
      }
    }
    std::printf("%10.2f %15.2f  %6d  %4d  %15.4f %17.4f\n", sigma[0], sigma[1], failed,
                failed + converged, std::sqrt(sum_d2 / std::max(converged, 1)),
                std::sqrt(sum_t2 / std::max(converged, 1)));
  }
  return 0;
}
