// asl slam-eval: runs the GMapping-style SLAM on a CARMEN log with seeded odometry noise and
// scores it against the log's reference poses (mapping/slam_eval.h does the work).
//
// Built into two programs: asl-slam (mapping only) runs it; asl, which links libtorch (and,
// through Debian's libtorch, OpenCV and Qt 5: ~160 MiB resident before main), hands the
// invocation on to asl-slam beside it (ASL_SLAM_EVAL_IN_ASL_SLAM), so that the evaluation's
// time and peak memory are the filter's, not those of libraries it never uses.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/cli/cli.h"
#include "mapping/slam_eval.h"

namespace {

#ifdef ASL_SLAM_EVAL_IN_ASL_SLAM
// Replaces this process by `asl-slam slam-eval <flags>` from asl's own folder.
int RunInAslSlam(asl::cli::Arguments& args) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path program = self.parent_path() / "asl-slam";
  if (error || !std::filesystem::exists(program)) {
    throw asl::InputError("asl slam-eval: runs in " + program.string() +
                          ", which is missing (build it: cmake --build <build folder> --target "
                          "asl-slam)");
  }
  std::vector<std::string> words = {program.string(), "slam-eval"};
  words.insert(words.end(), args.given().begin(), args.given().end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  execv(program.c_str(), argv.data());
  throw asl::InputError("asl slam-eval: cannot run " + program.string() + ": " +
                        std::strerror(errno));
}
#else
int RunSlamEvalCommand(asl::cli::Arguments& args) {
  asl::mapping::SlamEvalOptions options;
  options.log_path = args.String("--log", "a CARMEN log, plain or .gz");
  const std::string noise = args.Choice("--noise", {"default", "none", "strong"}, "default");
  options.noise = asl::mapping::ParseOdometryNoise(noise);
  const long long seed = args.Integer("--seed", 1);
  const long long particles = args.Integer("--particles", options.slam.particles);
  const long long max_scans = args.Integer("--max-scans", 0);
  options.slam.proposal_samples =
      int(args.Integer("--proposal-samples", options.slam.proposal_samples));
  options.slam.matcher.refine_iterations =
      int(args.Integer("--refine", options.slam.matcher.refine_iterations));
  const double astep_rad = args.Number("--astep", options.slam.matcher.astep_rad);
  asl::mapping::MotionModelOptions& motion = options.slam.motion;
  motion.srr = args.Number("--srr", motion.srr);
  motion.srt = args.Number("--srt", motion.srt);
  motion.str = args.Number("--str", motion.str);
  motion.stt = args.Number("--stt", motion.stt);
  const long long free_check =
      args.Integer("--free-check", options.slam.matcher.require_free_in_front ? 1 : 0);
  const long long trace_free =
      args.Integer("--trace-free", options.slam.particle_maps_trace_free_space ? 1 : 0);
  if (auto out = args.Optional("--out")) options.out_dir = *out;
  if (auto noisy = args.Optional("--write-noisy-log")) options.noisy_log_path = *noisy;
  options.map_name = args.String("--map-name", "map", "stem of the map files in --out");
  const bool json = args.Switch("--json");
  args.Finish();
  asl::ThrowUnless(seed >= 0, "asl slam-eval: --seed must be >= 0");
  asl::ThrowUnless(particles >= 1 && particles <= 10000,
                   "asl slam-eval: --particles must be in [1, 10000]");
  asl::ThrowUnless(max_scans >= 0, "asl slam-eval: --max-scans must be >= 0 (0: all)");
  asl::ThrowUnless(free_check == 0 || free_check == 1,
                   "asl slam-eval: --free-check must be 0 or 1");
  options.slam.matcher.require_free_in_front = free_check == 1;
  asl::ThrowUnless(trace_free == 0 || trace_free == 1,
                   "asl slam-eval: --trace-free must be 0 or 1");
  options.slam.particle_maps_trace_free_space = trace_free == 1;
  asl::ThrowUnless(astep_rad > 0 && astep_rad < 1, "asl slam-eval: --astep must be in (0, 1) rad");
  options.slam.matcher.astep_rad = astep_rad;
  asl::ThrowUnless(motion.srr >= 0 && motion.srt >= 0 && motion.str >= 0 && motion.stt >= 0,
                   "asl slam-eval: --srr, --srt, --str and --stt must be >= 0");
  options.seed = uint64_t(seed);
  options.slam.particles = int(particles);
  options.max_scans = int(max_scans);

  asl::cli::ProgressBar progress("slam-eval", 1.0);
  options.progress = [&](int done, int total) { progress.Update(double(done) / total); };
  const asl::mapping::SlamEvalResult r = asl::mapping::RunSlamEval(options);
  progress.Finish();

  if (json) {
    asl::cli::PrintJson({{"log", options.log_path.string()},
                         {"noise", noise},
                         {"seed", seed},
                         {"particles", particles},
                         {"proposal_samples", options.slam.proposal_samples},
                         {"refine_iterations", options.slam.matcher.refine_iterations},
                         {"astep_rad", options.slam.matcher.astep_rad},
                         {"srr", motion.srr},
                         {"srt", motion.srt},
                         {"str", motion.str},
                         {"stt", motion.stt},
                         {"free_check", options.slam.matcher.require_free_in_front},
                         {"scans", r.scans},
                         {"processed_scans", r.processed_scans},
                         {"resamplings", r.resamplings},
                         {"ate_rmse_m", r.ate_rmse_m},
                         {"odom_ate_rmse_m", r.odom_ate_rmse_m},
                         {"rpe_1m_m", r.rpe_1m_m},
                         {"rpe_5m_m", r.rpe_5m_m},
                         {"odom_rpe_1m_m", r.odom_rpe_1m_m},
                         {"odom_rpe_5m_m", r.odom_rpe_5m_m},
                         {"ms_per_scan", r.ms_per_scan},
                         {"processing_s", r.processing_s},
                         {"log_duration_s", r.log_duration_s},
                         {"realtime_factor", r.realtime_factor},
                         {"processing_cpu_s", r.processing_cpu_s},
                         {"realtime_factor_cpu", r.realtime_factor_cpu},
                         {"peak_rss_mb", r.peak_rss_mb},
                         {"peak_rss_growth_mb", r.peak_rss_growth_mb},
                         {"trace_free", options.slam.particle_maps_trace_free_space},
                         {"peak_map_mb", r.peak_map_mb},
                         {"files", r.files_written}});
  } else {
    std::printf("%s: %d scans (%d processed, %d resamplings)\n", options.log_path.c_str(), r.scans,
                r.processed_scans, r.resamplings);
    std::printf("ATE RMSE  slam %.3f m   odometry %.3f m\n", r.ate_rmse_m, r.odom_ate_rmse_m);
    std::printf("RPE 1 m   slam %.3f m   odometry %.3f m\n", r.rpe_1m_m, r.odom_rpe_1m_m);
    std::printf("RPE 5 m   slam %.3f m   odometry %.3f m\n", r.rpe_5m_m, r.odom_rpe_5m_m);
    std::printf(
        "%.2f ms/scan, %.1fx real time, peak RSS %.1f MiB (+%.1f MiB during the run, maps "
        "%.1f MiB)\n",
        r.ms_per_scan, r.realtime_factor, r.peak_rss_mb, r.peak_rss_growth_mb, r.peak_map_mb);
    for (const std::string& file : r.files_written) std::printf("wrote %s\n", file.c_str());
  }
  return 0;
}
#endif

const bool registered = asl::cli::RegisterCommand({
    .name = "slam-eval",
    .summary = "run the SLAM on a CARMEN log with seeded odometry noise and score it",
    .usage =
        "asl slam-eval --log L [--noise default|none|strong] [--seed S] [--particles N]\n"
        "              [--max-scans N] [--proposal-samples K] [--refine R] [--free-check 0|1]\n"
        "              [--trace-free 0|1] [--astep RAD] [--srr A] [--srt B] [--str C] [--stt D]\n"
        "              [--out DIR] [--map-name NAME] [--write-noisy-log F] [--json]\n"
        "  The log's scan poses are the reference; odometry is made from their increments\n"
        "  with seeded noise (docs/slam.md). Prints ATE/RPE of SLAM and odometry, ms per\n"
        "  scan, real-time factor and peak memory; --out writes <name>.pgm/.yaml/.png and\n"
        "  <name>_trajectory.csv. --free-check 1 makes the matcher require the cell in front\n"
        "  of a matched cell to be free (the paper's rule; off by default, as openslam_gmapping).\n"
        "  --trace-free 0 keeps only beam endpoints in each particle's map, as slam_gmapping\n"
        "  does (the map files are then drawn along the best trajectory); 1 (default) also\n"
        "  traces free space along every beam. --astep sets the matcher's first rotation step\n"
        "  (rad). --srr/--srt/--str/--stt set the filter's motion noise (defaults 0.1, 0.1,\n"
        "  0.1, 0.1: ROS's srr and str, half of ROS's srt and stt; --srt 0.2 --stt 0.2 is ROS).",
#ifdef ASL_SLAM_EVAL_IN_ASL_SLAM
    .run = RunInAslSlam,
#else
    .run = RunSlamEvalCommand,
#endif
});

}  // namespace
