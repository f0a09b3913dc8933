// The `asl` binary run as a subprocess on bad input at every boundary: malformed flags, missing
// files, unwritable output folders, a world where the robot cannot spawn, a URDF with a missing
// mesh, damaged checkpoints, a malformed CARMEN log. Each must exit non-zero (never by a
// signal), print one error on stderr naming the file or flag and the fix, and leave no output
// file behind.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

#include "asl_process.h"

namespace {

namespace fs = std::filesystem;
using testing::AllOf;
using testing::HasSubstr;

const fs::path kSource = ASL_SOURCE_DIR;
const fs::path kCorpus = kSource / "tests" / "fuzz_corpus";
const fs::path kSimpleWorld = kSource / "assets" / "worlds" / "simple.json";

using asl::cli_test::Result;
using asl::cli_test::RunAsl;
using asl::cli_test::TempDir;

/// Runs asl in a fresh folder holding `inputs`, and checks the failure contract: a normal
/// exit with a non-zero code, stderr matching `message`, and no file created.
template <typename Matcher>
void ExpectRejected(const std::vector<std::string>& args, const Matcher& message,
                    const TempDir& dir) {
  const std::set<std::string> before = dir.Entries();
  const Result r = RunAsl(args, dir.path());
  EXPECT_TRUE(r.exited) << "asl was killed by signal " << r.signal << "\nstderr: " << r.err;
  EXPECT_NE(r.exit_code, 0) << "stderr: " << r.err;
  EXPECT_THAT(r.err, message);
  EXPECT_THAT(r.err, testing::EndsWith("\n"));
  EXPECT_EQ(dir.Entries(), before) << "asl left output files behind";
}

std::string BlockedWorld() {
  // the simple world with its spawn region covered by a 2 m cabinet
  nlohmann::json world = nlohmann::json::parse(asl::ReadFile(kSimpleWorld));
  world["obstacles"] = nlohmann::json::parse(R"([{"name": "block", "kind": "cabinet",
      "shape": {"type": "box", "size": [2.0, 2.0, 1.0]}, "pose": {"x": 0, "y": 0, "yaw": 0}}])");
  world["robot_start"] = nlohmann::json::parse(
      R"({"region": {"min": [-0.2, -0.2], "max": [0.2, 0.2]}, "min_clearance": 0.3})");
  return world.dump(2);
}

TEST(CliTest, TheBinaryRunsAndSucceedsOnGoodInput) {
  // the contract checks below are meaningful only if the same commands succeed on good input
  const TempDir dir;
  const Result r = RunAsl({"render", "--world", kSimpleWorld.string(), "--pose", "0,0,0", "--width",
                           "32", "--height", "24", "--out", "ok.png"},
                          dir.path());
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "ok.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "ok_depth.png"));
}

// A CARMEN log of a robot driving 1.9 m along the x axis of an empty 4 m x 4 m room, one
// 180-beam FLASER scan (1 deg apart, from -90 deg) every 0.1 m.
std::string SquareRoomLog() {
  std::ostringstream log;
  for (int i = 0; i < 20; ++i) {
    const double x = -1.0 + 0.1 * i, y = 0.0;
    log << "FLASER 180";
    for (int b = 0; b < 180; ++b) {
      const double angle = (-90.0 + b) * M_PI / 180.0;
      const double c = std::cos(angle), s = std::sin(angle);
      // distance to the first wall of the square [-2, 2]^2 along the beam
      double range = 1e9;
      if (c > 1e-9) range = std::min(range, (2.0 - x) / c);
      if (c < -1e-9) range = std::min(range, (-2.0 - x) / c);
      if (s > 1e-9) range = std::min(range, (2.0 - y) / s);
      if (s < -1e-9) range = std::min(range, (-2.0 - y) / s);
      log << ' ' << range;
    }
    log << ' ' << x << ' ' << y << " 0 " << x << ' ' << y << " 0 " << i << " host " << i << '\n';
  }
  return log.str();
}

TEST(CliTest, SlamEvalRunsInALeanProcess) {
  // asl links libtorch (~160 MiB resident before main); slam-eval hands over to asl-slam, so
  // the peak memory it reports is the filter's
  const TempDir dir;
  dir.Write("room.log", SquareRoomLog());
  const Result r = RunAsl({"slam-eval", "--log", "room.log", "--json"}, dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out.at("processed_scans").get<int>(), 20);
  EXPECT_LT(out.at("ate_rmse_m").get<double>(), 0.05);
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_LT(out.at("peak_rss_mb").get<double>(), 100.0);
#endif
}

TEST(CliTest, EvalReportsWhatEachCollisionHit) {
  // the shipped policy in complex.json, 12 short episodes of evaluation seed 3000: two of them
  // end on a collision, both with a moving column (episodes 9 and 12, after 19 and 23 steps)
  const TempDir dir;
  const Result r =
      RunAsl({"eval", "--policy",
              (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string(), "--world",
              (kSource / "assets" / "worlds" / "complex.json").string(), "--episodes", "12",
              "--max-steps", "60", "--seed", "3000", "--csv", "episodes.csv", "--json"},
             dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  // the shipped policy is the final checkpoint of the 4M-step fine-tuning run (docs/RESULTS.md)
  EXPECT_EQ(out.at("policy_trained").at("env_steps").get<int64_t>(), 4'000'768);
  int collisions = 0;
  for (const nlohmann::json& episode : out.at("episodes")) {
    if (!episode.at("collision").get<bool>()) continue;
    ++collisions;
    EXPECT_EQ(episode.at("collision_step").get<int>(), episode.at("length").get<int>());
    EXPECT_FALSE(episode.at("collided_with").get<std::string>().empty());
    const double bearing = episode.at("collision_bearing_deg").get<double>();
    EXPECT_GE(bearing, -180.0);
    EXPECT_LE(bearing, 180.0);
  }
  ASSERT_GE(collisions, 1) << "the seed no longer gives a collision: pick another";
  EXPECT_EQ(out.at("collision_rate").get<double>(), collisions / 12.0);
  int counted = 0;
  for (const auto& [what, count] : out.at("collisions_by_what").items()) {
    EXPECT_FALSE(what.empty());
    counted += count.get<int>();
  }
  EXPECT_EQ(counted, collisions);
  // the ground each episode covered: at least the spawn's 0.5 m square, at most one new
  // square per 0.1 m step; the overall figure is their mean
  double area_sum = 0.0;
  for (const nlohmann::json& episode : out.at("episodes")) {
    const double area = episode.at("visited_area_m2").get<double>();
    EXPECT_GE(area, 0.25);
    EXPECT_LE(area, 0.25 * (1 + episode.at("length").get<int>()));
    area_sum += area;
  }
  EXPECT_NEAR(out.at("mean_visited_area_m2").get<double>(), area_sum / 12.0, 1e-9);
  // turning and simple rotations, the signs of a circling policy: their means too
  double omega_sum = 0.0, rotations_sum = 0.0;
  for (const nlohmann::json& episode : out.at("episodes")) {
    omega_sum += episode.at("mean_abs_omega_radps").get<double>();
    rotations_sum += episode.at("simple_rotations").get<int>();
  }
  EXPECT_NEAR(out.at("mean_abs_omega_radps").get<double>(), omega_sum / 12.0, 1e-9);
  EXPECT_NEAR(out.at("mean_simple_rotations").get<double>(), rotations_sum / 12.0, 1e-9);
  EXPECT_GT(omega_sum, 0.0);
  // the actions before the env's clip: per episode, and their means over the episodes
  double a0_sum = 0.0, a1_sum = 0.0, beyond_sum = 0.0;
  for (const nlohmann::json& episode : out.at("episodes")) {
    a0_sum += episode.at("mean_action").at(0).get<double>();
    a1_sum += episode.at("mean_action").at(1).get<double>();
    const double beyond = episode.at("beyond_clip_fraction").get<double>();
    EXPECT_GE(beyond, 0.0);
    EXPECT_LE(beyond, 1.0);
    beyond_sum += beyond;
  }
  EXPECT_NEAR(out.at("mean_action").at(0).get<double>(), a0_sum / 12.0, 1e-9);
  EXPECT_NEAR(out.at("mean_action").at(1).get<double>(), a1_sum / 12.0, 1e-9);
  EXPECT_NEAR(out.at("beyond_clip_fraction").get<double>(), beyond_sum / 12.0, 1e-9);
  // the CSV has the same collisions, one row per episode with the same fourteen columns
  std::istringstream csv(asl::ReadFile(dir.path() / "episodes.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "episode,return,length,collision,mean_v_mps,mean_abs_omega_radps,simple_rotations,"
            "visited_area_m2,collision_step,collided_with,collision_bearing_deg,mean_action_0,"
            "mean_action_1,beyond_clip_fraction");
  int rows = 0, csv_collisions = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 13) << line;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (fields.size() > 3 && fields[3] == "1") ++csv_collisions;
  }
  EXPECT_EQ(rows, 12);
  EXPECT_EQ(csv_collisions, collisions);
}

TEST(CliTest, UnknownCommand) {
  const TempDir dir;
  ExpectRejected({"rendr"}, AllOf(HasSubstr("unknown command 'rendr'"), HasSubstr("asl help")),
                 dir);
}

TEST(CliTest, MalformedFlags) {
  const TempDir dir;
  const std::string world = kSimpleWorld.string();
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--bogus", "1"},
                 AllOf(HasSubstr("unknown flag --bogus"), HasSubstr("this command takes")), dir);
  ExpectRejected({"render", "--world"}, HasSubstr("--world needs a value"), dir);
  ExpectRejected({"render", "--world", world}, HasSubstr("--pose is required"), dir);
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--width", "abc"},
                 HasSubstr("--width must be a whole number, got 'abc'"), dir);
  ExpectRejected({"render", "--world", world, "--pose", "1,2"},
                 HasSubstr("--pose must be 3 comma-separated numbers, got '1,2'"), dir);
  ExpectRejected({"render", "--world", world, "--pose", "0,0,nan"},
                 HasSubstr("--pose must be 3 comma-separated numbers"), dir);
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--width", "0"},
                 HasSubstr("--width and --height must be in [1, 8192]"), dir);
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--camera", "fisheye"},
                 HasSubstr("--camera"), dir);
  ExpectRejected({"slam-eval", "--log", "x.log", "--noise", "loud"}, HasSubstr("--noise"), dir);
  ExpectRejected(
      {"explore", "--world", world, "--policy", "p.ckpt", "--out", "out", "--guidance", "sideways"},
      HasSubstr("--guidance must be frontier or none, not 'sideways'"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--action-bound", "-1"},
      HasSubstr("ppo.action_bound_coef: must be >= 0"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--frame-stack", "0"},
      HasSubstr("--frame-stack must be in [1, 16] (got 0)"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--lr-warmup", "-5"},
      HasSubstr("--lr-warmup must be in [0, 1000000] updates (got -5)"), dir);
  const std::string policy =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  for (const char* weight : {"0", "1.5", "-0.2"}) {
    ExpectRejected({"finetune", "--from", policy, "--world", world, "--steps", "1000", "--out",
                    "run", "--source-weight", weight},
                   HasSubstr("--source-weight must be in (0, 1]"), dir);
  }
  ExpectRejected({"finetune", "--from", policy, "--world", world, "--steps", "1000", "--out", "run",
                  "--freeze-trunk", "-3"},
                 HasSubstr("--freeze-trunk must be in [0, 1000000] updates (got -3)"), dir);
  ExpectRejected({"finetune", "--from", policy, "--world", world, "--steps", "1000", "--out", "run",
                  "--critic-warmup", "-1"},
                 HasSubstr("--critic-warmup must be in [0, 1000000] updates (got -1)"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--critic-warmup", "10"},
      HasSubstr("unknown flag --critic-warmup"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--source-weight", "0.8"},
      HasSubstr("unknown flag --source-weight"), dir);
  ExpectRejected(
      {"train", "--world", world, "--steps", "1000", "--out", "run", "--collision-reward", "5"},
      HasSubstr("--collision-reward must be a number <= 0"), dir);
  for (const char* fov : {"200", "87y58", "87x5", "wide", "87x58x1"}) {
    ExpectRejected(
        {"train", "--world", world, "--steps", "1000", "--out", "run", "--camera-fov", fov},
        HasSubstr("--camera-fov must be H or HxV in degrees"), dir);
  }
}

TEST(CliTest, CollisionRewardFlagIsTheRunsAndAResumeKeepsIt) {
  const TempDir dir;
  const Result r = RunAsl({"train", "--world", kSimpleWorld.string(), "--collision-reward", "-20",
                           "--envs", "2", "--steps", "256", "--actor-threads", "1",
                           "--learner-threads", "1", "--out", "run", "--json"},
                          dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("env").at("collision_reward").get<double>(), -20.0);
  ExpectRejected(
      {"train", "--out", "run", "--resume", "--collision-reward", "-10", "--steps", "512"},
      HasSubstr("the environment flags differ"), dir);
}

TEST(CliTest, CameraFieldOfViewIsTheRunsAndTravelsWithItsPolicy) {
  const TempDir dir;
  const Result r = RunAsl(
      {"train", "--world", kSimpleWorld.string(), "--camera-fov", "87x58", "--envs", "2", "--steps",
       "256", "--actor-threads", "1", "--learner-threads", "1", "--out", "run", "--json"},
      dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("env").at("camera_horizontal_fov_deg").get<double>(), 87.0);
  EXPECT_EQ(run.at("env").at("camera_vertical_fov_deg").get<double>(), 58.0);
  ExpectRejected({"train", "--out", "run", "--resume", "--camera-fov", "57", "--steps", "512"},
                 HasSubstr("the environment flags differ"), dir);
  // a fine-tuning sees through its source's camera
  const Result ft = RunAsl(
      {"finetune", "--from", "run/checkpoint.ckpt", "--world", kSimpleWorld.string(), "--envs", "2",
       "--steps", "256", "--actor-threads", "1", "--learner-threads", "1", "--out", "ft"},
      dir.path());
  ASSERT_TRUE(ft.exited);
  ASSERT_EQ(ft.exit_code, 0) << ft.err;
  const nlohmann::json ft_run =
      nlohmann::json::parse(asl::ReadFile(dir.path() / "ft" / "run.json"));
  EXPECT_EQ(ft_run.at("env").at("camera_horizontal_fov_deg").get<double>(), 87.0);
  // an exported policy, away from its run.json, carries the camera with it: eval sees through
  // it, and so does a fine-tuning from it
  const Result exported =
      RunAsl({"export-policy", "--from", "run/checkpoint.ckpt", "--out", "policy.ckpt", "--json"},
             dir.path());
  ASSERT_TRUE(exported.exited);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const Result evaluated = RunAsl({"eval", "--policy", "policy.ckpt", "--world",
                                   kSimpleWorld.string(), "--episodes", "1", "--json"},
                                  dir.path());
  ASSERT_TRUE(evaluated.exited);
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  const nlohmann::json eval_env = nlohmann::json::parse(evaluated.out).at("env");
  EXPECT_EQ(nlohmann::json::parse(evaluated.out).at("env_source"), "checkpoint");
  EXPECT_THAT(evaluated.err, testing::Not(HasSubstr("records no env")));
  EXPECT_EQ(eval_env.at("camera_horizontal_fov_deg").get<double>(), 87.0);
  EXPECT_EQ(eval_env.at("camera_vertical_fov_deg").get<double>(), 58.0);
  // so does the training checkpoint itself, copied away from its run folder (a kept
  // checkpoint_u<N>.ckpt gathered for evaluation elsewhere), and into another run's folder,
  // whose run.json has the Kinect's 57 x 43 camera
  nlohmann::json narrow = run;
  narrow["env"]["camera_horizontal_fov_deg"] = 57.0;
  narrow["env"]["camera_vertical_fov_deg"] = 43.0;
  std::filesystem::create_directories(dir.path() / "other");
  asl::WriteFileAtomically(dir.path() / "other" / "run.json", narrow.dump());
  std::filesystem::copy_file(dir.path() / "run" / "checkpoint.ckpt", dir.path() / "away.ckpt");
  std::filesystem::copy_file(dir.path() / "run" / "checkpoint.ckpt",
                             dir.path() / "other" / "copied.ckpt");
  for (const char* copied : {"away.ckpt", "other/copied.ckpt"}) {
    const Result copied_eval = RunAsl(
        {"eval", "--policy", copied, "--world", kSimpleWorld.string(), "--episodes", "1", "--json"},
        dir.path());
    ASSERT_TRUE(copied_eval.exited);
    ASSERT_EQ(copied_eval.exit_code, 0) << copied << ": " << copied_eval.err;
    const nlohmann::json copied_env = nlohmann::json::parse(copied_eval.out).at("env");
    EXPECT_EQ(copied_env.at("camera_horizontal_fov_deg").get<double>(), 87.0) << copied;
    EXPECT_EQ(copied_env.at("camera_vertical_fov_deg").get<double>(), 58.0) << copied;
  }
  const Result from_exported =
      RunAsl({"finetune", "--from", "policy.ckpt", "--world", kSimpleWorld.string(), "--envs", "2",
              "--steps", "256", "--actor-threads", "1", "--learner-threads", "1", "--out", "ft2"},
             dir.path());
  ASSERT_TRUE(from_exported.exited);
  ASSERT_EQ(from_exported.exit_code, 0) << from_exported.err;
  EXPECT_EQ(nlohmann::json::parse(asl::ReadFile(dir.path() / "ft2" / "run.json"))
                .at("env")
                .at("camera_horizontal_fov_deg")
                .get<double>(),
            87.0);
}

// The value of `column` in the first update's row of run_dir/updates.csv.
double FirstUpdateValue(const std::filesystem::path& run_dir, const std::string& column) {
  std::istringstream updates(asl::ReadFile(run_dir / "updates.csv"));
  const auto next_row = [&updates] {
    std::string line, cell;
    std::getline(updates, line);
    std::vector<std::string> cells;
    for (std::istringstream in(line); std::getline(in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> columns = next_row();
  const std::vector<std::string> values = next_row();
  EXPECT_EQ(columns.size(), values.size());
  const auto at = std::find(columns.begin(), columns.end(), column) - columns.begin();
  if (at >= static_cast<long>(std::min(columns.size(), values.size()))) {
    ADD_FAILURE() << "no " << column << " in the first row of " << run_dir / "updates.csv";
    return std::nan("");
  }
  return std::stod(values[at]);
}

TEST(CliTest, LrWarmupIsTheRunsAndAResumeKeepsIt) {
  // the shipped policy fine-tuned with a 50-update warm-up: the run stores it, its first update
  // takes a fiftieth of the step size (3e-4 at the start of the schedule), a resume keeps it
  const TempDir dir;
  const std::string policy =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  const Result r = RunAsl({"finetune", "--from", policy, "--world", kSimpleWorld.string(),
                           "--lr-warmup", "50", "--envs", "2", "--steps", "256", "--actor-threads",
                           "1", "--learner-threads", "1", "--out", "run"},
                          dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("trainer").at("ppo").at("learning_rate_warmup_updates").get<int>(), 50);
  EXPECT_NEAR(FirstUpdateValue(dir.path() / "run", "learning_rate"), 3e-4 / 50, 1e-8);
  ExpectRejected({"finetune", "--out", "run", "--resume", "--lr-warmup", "10", "--steps", "512"},
                 HasSubstr("was started with --lr-warmup 50; drop --lr-warmup"), dir);
  ExpectRejected({"finetune", "--out", "run", "--resume", "--freeze-trunk", "5", "--steps", "512"},
                 HasSubstr("was started with --freeze-trunk 0; drop --freeze-trunk"), dir);
}

TEST(CliTest, EmaDecayKeepsAnAverageThatEvalAndExportPolicyActWith) {
  const TempDir dir;
  const Result r =
      RunAsl({"train", "--world", kSimpleWorld.string(), "--ema-decay", "0.9", "--envs", "2",
              "--steps", "512", "--actor-threads", "1", "--learner-threads", "1", "--out", "run"},
             dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("trainer").at("ppo").at("ema_decay").get<double>(), 0.9);
  const auto eval = [&](const std::string& policy, bool average) {
    std::vector<std::string> args = {
        "eval", "--policy", policy, "--world", kSimpleWorld.string(), "--episodes", "2", "--json"};
    if (average) args.push_back("--ema");
    const Result e = RunAsl(args, dir.path());
    EXPECT_EQ(e.exit_code, 0) << e.err;
    return nlohmann::json::parse(e.out);
  };
  const nlohmann::json averaged = eval("run/checkpoint.ckpt", true);
  EXPECT_EQ(averaged.at("weights"), "moving average");
  EXPECT_EQ(eval("run/checkpoint.ckpt", false).at("weights"), "trained");
  // the exported average is a plain policy that acts as the average did
  const Result exported = RunAsl({"export-policy", "--from", "run/checkpoint.ckpt", "--out",
                                  "average.ckpt", "--ema", "--json"},
                                 dir.path());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(nlohmann::json::parse(exported.out).at("weights"), "moving average");
  const nlohmann::json from_export = eval("average.ckpt", false);
  EXPECT_EQ(from_export.at("episodes"), averaged.at("episodes"));
  // explore's metrics say which weights drove
  for (const bool average : {true, false}) {
    std::vector<std::string> args = {"explore", "--world", kSimpleWorld.string(), "--seconds", "1"};
    args.insert(args.end(), {"--policy", "run/checkpoint.ckpt", "--out", "explored", "--json"});
    if (average) args.push_back("--ema");
    const Result explored = RunAsl(args, dir.path());
    ASSERT_EQ(explored.exit_code, 0) << explored.err;
    EXPECT_EQ(nlohmann::json::parse(explored.out).at("weights"),
              average ? "moving average" : "trained");
  }

  ExpectRejected({"train", "--out", "run", "--resume", "--ema-decay", "0.5", "--steps", "1024"},
                 HasSubstr("was started with --ema-decay 0.9; drop --ema-decay"), dir);
  ExpectRejected({"train", "--world", kSimpleWorld.string(), "--ema-decay", "1", "--steps", "512",
                  "--out", "other"},
                 HasSubstr("--ema-decay must be in [0, 1)"), dir);
  ExpectRejected(
      {"eval", "--policy", "average.ckpt", "--world", kSimpleWorld.string(), "--ema"},
      AllOf(HasSubstr("average.ckpt: keeps no moving average"), HasSubstr("--ema-decay")), dir);
  ExpectRejected({"export-policy", "--from", "average.ckpt", "--out", "again.ckpt", "--ema"},
                 HasSubstr("keeps no moving average of its weights"), dir);
}

TEST(CliTest, ResetLogStdStartsTheActionNoiseAtItsInitialValue) {
  // the shipped policy has narrowed its action noise in training (its two-dimensional Gaussian's
  // entropy is about 0.6 nats): fine-tuned with --reset-log-std, the first update's entropy is
  // that of the initial log-std, 2 * (0.5 * ln(2 pi e) - 0.5) = 1.8379 nats, to within what one
  // update's few gradient steps at 3e-4 can move it
  const TempDir dir;
  const std::string policy =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  const std::string world = kSimpleWorld.string();
  const auto finetune = [&](const std::string& out, bool reset) {
    std::vector<std::string> arguments{
        "finetune", "--from",          policy, "--world",           world, "--envs", "2", "--steps",
        "256",      "--actor-threads", "1",    "--learner-threads", "1",   "--out",  out, "--json"};
    if (reset) arguments.push_back("--reset-log-std");
    const Result r = RunAsl(arguments, dir.path());
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const nlohmann::json copied = finetune("copied", false);
  const nlohmann::json reset = finetune("reset", true);
  const double initial_entropy =
      2.0 * (0.5 * std::log(2.0 * std::numbers::pi * std::exp(1.0)) - 0.5);
  EXPECT_NEAR(FirstUpdateValue(dir.path() / "reset", "entropy"), initial_entropy, 0.01);
  EXPECT_LT(FirstUpdateValue(dir.path() / "copied", "entropy"), initial_entropy - 0.5);
  EXPECT_TRUE(reset.at("transfer_reset_log_std").get<bool>());
  EXPECT_FALSE(copied.at("transfer_reset_log_std").get<bool>());
  EXPECT_EQ(reset.at("transfer_copied").get<int>(), copied.at("transfer_copied").get<int>() - 1);
  EXPECT_EQ(reset.at("transfer_skipped").get<int>(), copied.at("transfer_skipped").get<int>() + 1);
  const nlohmann::json run =
      nlohmann::json::parse(asl::ReadFile(dir.path() / "reset" / "run.json"));
  EXPECT_TRUE(run.at("trainer").at("transfer").at("reset_log_std").get<bool>());
  // part of the run: a resume cannot turn it on for a run started without it
  ExpectRejected({"finetune", "--out", "copied", "--resume", "--reset-log-std", "--steps", "512"},
                 HasSubstr("was started with --reset-log-std false; drop --reset-log-std"), dir);
}

TEST(CliTest, APolicyWithoutAnEnvRecordSaysWhereItsEnvCameFrom) {
  // the shipped policy was exported before checkpoints recorded their env, and has no run.json
  // beside it: eval and explore run it in the default env and say so, naming the flags to give
  const TempDir dir;
  const std::string shipped =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  const Result alone = RunAsl(
      {"eval", "--policy", shipped, "--world", kSimpleWorld.string(), "--episodes", "1", "--json"},
      dir.path());
  ASSERT_TRUE(alone.exited);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(nlohmann::json::parse(alone.out).at("env_source"), "observation layout");
  EXPECT_THAT(alone.err,
              testing::AllOf(HasSubstr("asl eval: note: " + shipped + " runs in the default env"),
                             HasSubstr("records no env of its own"),
                             HasSubstr("RGB-D 80x60 with state, camera 57x43 degrees"),
                             HasSubstr("--camera-fov 87")));
  // a malformed env flag's error comes alone
  ExpectRejected(
      {"eval", "--policy", shipped, "--world", kSimpleWorld.string(), "--camera-fov", "wide"},
      AllOf(HasSubstr("--camera-fov must be H or HxV"), testing::Not(HasSubstr("note:"))), dir);
  const Result explored = RunAsl({"explore", "--policy", shipped, "--world", kSimpleWorld.string(),
                                  "--seconds", "2", "--out", "explored", "--json"},
                                 dir.path());
  ASSERT_TRUE(explored.exited);
  ASSERT_EQ(explored.exit_code, 0) << explored.err;
  EXPECT_EQ(nlohmann::json::parse(explored.out).at("env_source"), "observation layout");
  EXPECT_THAT(explored.err, HasSubstr("asl explore: note: "));
  // beside a run.json, it runs in that run's env, without a note
  const Result trained =
      RunAsl({"train", "--world", kSimpleWorld.string(), "--depth", "--state", "--camera-fov",
              "87x58", "--envs", "2", "--steps", "256", "--actor-threads", "1", "--learner-threads",
              "1", "--out", "its_run"},
             dir.path());
  ASSERT_TRUE(trained.exited);
  ASSERT_EQ(trained.exit_code, 0) << trained.err;
  std::filesystem::copy_file(shipped, dir.path() / "its_run" / "policy.ckpt");
  const Result beside = RunAsl({"eval", "--policy", "its_run/policy.ckpt", "--world",
                                kSimpleWorld.string(), "--episodes", "1", "--json"},
                               dir.path());
  ASSERT_TRUE(beside.exited);
  ASSERT_EQ(beside.exit_code, 0) << beside.err;
  const nlohmann::json out = nlohmann::json::parse(beside.out);
  EXPECT_EQ(out.at("env_source"), "run.json");
  EXPECT_EQ(out.at("env").at("camera_horizontal_fov_deg").get<double>(), 87.0);
  EXPECT_THAT(beside.err, testing::Not(HasSubstr("records no env")));
}

TEST(CliTest, RangeSectorsAreTheRunsAndTravelWithItsPolicy) {
  const TempDir dir;
  const std::vector<std::string> small = {"--envs",          "2", "--steps",           "256",
                                          "--actor-threads", "1", "--learner-threads", "1"};
  std::vector<std::string> train = {
      "train", "--world", kSimpleWorld.string(), "--state", "--range-sectors", "16", "--out",
      "run",   "--json"};
  train.insert(train.end(), small.begin(), small.end());
  const Result r = RunAsl(train, dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("env").at("range_sectors").get<int>(), 16);
  EXPECT_EQ(run.at("env").at("range_max_m").get<double>(), 2.0);
  ExpectRejected({"train", "--out", "run", "--resume", "--range-sectors", "8", "--steps", "512"},
                 HasSubstr("the environment flags differ"), dir);
  // a fine-tuning senses as its source did: every tensor copies, the heads' first layers too
  std::vector<std::string> finetune = {
      "finetune", "--from", "run/checkpoint.ckpt", "--world", kSimpleWorld.string(), "--out",
      "ft",       "--json"};
  finetune.insert(finetune.end(), small.begin(), small.end());
  const Result ft = RunAsl(finetune, dir.path());
  ASSERT_TRUE(ft.exited);
  ASSERT_EQ(ft.exit_code, 0) << ft.err;
  const nlohmann::json ft_run =
      nlohmann::json::parse(asl::ReadFile(dir.path() / "ft" / "run.json"));
  EXPECT_EQ(ft_run.at("env").at("range_sectors").get<int>(), 16);
  EXPECT_EQ(ft_run.at("env").at("include_state").get<bool>(), true);
  EXPECT_EQ(nlohmann::json::parse(ft.out).at("transfer_skipped").get<int>(), 0);
  // eval runs it with its sectors; without them the policy would miss 16 of its inputs
  const Result evaluated = RunAsl({"eval", "--policy", "run/checkpoint.ckpt", "--world",
                                   kSimpleWorld.string(), "--episodes", "1", "--json"},
                                  dir.path());
  ASSERT_TRUE(evaluated.exited);
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
  EXPECT_EQ(nlohmann::json::parse(evaluated.out).at("env").at("range_sectors").get<int>(), 16);
  ExpectRejected({"eval", "--policy", "run/checkpoint.ckpt", "--world", kSimpleWorld.string(),
                  "--episodes", "1", "--range-sectors", "0"},
                 HasSubstr("expects 3x60x80 images and 18 state values, this environment "
                           "gives 3x60x80 images and 2 state values"),
                 dir);
  for (const char* sectors : {"-1", "73", "many"}) {
    ExpectRejected({"train", "--world", kSimpleWorld.string(), "--steps", "1000", "--out", "bad",
                    "--range-sectors", sectors},
                   HasSubstr("--range-sectors"), dir);
  }
  ExpectRejected({"train", "--world", kSimpleWorld.string(), "--steps", "1000", "--out", "bad",
                  "--range-max", "0.1"},
                 HasSubstr("--range-max must be in [0.5, 12] m"), dir);
  ExpectRejected({"train", "--world", kSimpleWorld.string(), "--steps", "1000", "--out", "bad",
                  "--range-sectors", "16", "--range-history", "9"},
                 HasSubstr("--range-history must be in [1, 8] scans"), dir);
  ExpectRejected({"train", "--world", kSimpleWorld.string(), "--steps", "1000", "--out", "bad",
                  "--range-history", "3"},
                 HasSubstr("give --range-sectors N too"), dir);
}

TEST(CliTest, FreshKeepsTheNamedModulesAtTheirInitialisation) {
  const TempDir dir;
  const std::string policy =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  const std::string world = kSimpleWorld.string();
  const auto finetune = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> arguments{
        "finetune", "--from",          policy, "--world",           world, "--envs", "2", "--steps",
        "256",      "--actor-threads", "1",    "--learner-threads", "1",   "--out",  out, "--json"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return RunAsl(arguments, dir.path());
  };
  const Result copied = finetune("copied", {});
  const Result fresh =
      finetune("fresh", {"--fresh", "net.actor.4, net.log_std", "--fresh-only", "1"});
  ASSERT_EQ(copied.exit_code, 0) << copied.err;
  ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
  const nlohmann::json c = nlohmann::json::parse(copied.out);
  const nlohmann::json f = nlohmann::json::parse(fresh.out);
  // the output layer's weight and bias, and the log-std: three tensors fewer copied
  EXPECT_EQ(f.at("transfer_copied").get<int>(), c.at("transfer_copied").get<int>() - 3);
  EXPECT_EQ(f.at("transfer_skipped").get<int>(), c.at("transfer_skipped").get<int>() + 3);
  const std::vector<std::string> names = {"net.actor.4", "net.log_std"};
  EXPECT_EQ(f.at("transfer_fresh_tensors").get<std::vector<std::string>>(), names);
  EXPECT_TRUE(c.at("transfer_fresh_tensors").empty());
  const nlohmann::json run =
      nlohmann::json::parse(asl::ReadFile(dir.path() / "fresh" / "run.json"));
  EXPECT_EQ(run.at("trainer").at("transfer").at("fresh_tensors").get<std::vector<std::string>>(),
            names);
  EXPECT_EQ(run.at("trainer").at("transfer").at("fresh_only_updates").get<int>(), 1);
  // the fresh-only first stage needs a fresh tensor to train
  ExpectRejected({"finetune", "--from", policy, "--world", world, "--fresh-only", "5", "--steps",
                  "256", "--out", "nofresh"},
                 HasSubstr("transfer.fresh_only_updates: there is no fresh tensor to train"), dir);

  // a name that is no module of the network: refused with the modules there are, no folder made
  ExpectRejected({"finetune", "--from", policy, "--world", world, "--fresh", "net.actr.4",
                  "--steps", "256", "--out", "typo"},
                 testing::AllOf(HasSubstr("'net.actr.4' names no tensor of this network"),
                                HasSubstr("net.actor.4, net.conv1")),
                 dir);
  ExpectRejected({"finetune", "--from", policy, "--world", world, "--fresh", " ,", "--steps", "256",
                  "--out", "x"},
                 HasSubstr("--fresh needs one or more tensor or module names"), dir);
  // part of the run: a resume cannot change it
  ExpectRejected(
      {"finetune", "--out", "fresh", "--resume", "--fresh", "net.actor", "--steps", "512"},
      HasSubstr("was started with --fresh [\"net.actor.4\",\"net.log_std\"]; drop --fresh"), dir);
}

TEST(CliTest, FinetuneOntoMoreFramesInflatesTheFirstConvolution) {
  // the shipped one-frame policy fine-tuned with three frames: every tensor transfers, the
  // first convolution onto the newest frame
  const TempDir dir;
  const std::string policy =
      (kSource / "assets" / "policies" / "rppo_simple_to_complex.ckpt").string();
  const Result r = RunAsl({"finetune", "--from", policy, "--world", kSimpleWorld.string(),
                           "--frame-stack", "3", "--envs", "2", "--steps", "256", "--actor-threads",
                           "1", "--learner-threads", "1", "--out", "run", "--json"},
                          dir.path());
  ASSERT_TRUE(r.exited);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out.at("transfer_inflated"), nlohmann::json::array({"net.conv1.weight"}));
  EXPECT_EQ(out.at("transfer_skipped").get<int>(), 0);
  const nlohmann::json run = nlohmann::json::parse(asl::ReadFile(dir.path() / "run" / "run.json"));
  EXPECT_EQ(run.at("trainer").at("observation").at("frame_stack").get<int>(), 3);
  // and a resume keeps the run's frames
  ExpectRejected({"finetune", "--out", "run", "--resume", "--frame-stack", "2", "--steps", "512"},
                 HasSubstr("was started with --frame-stack 3; drop --frame-stack"), dir);
  // and reports what the first start copied
  const Result resumed = RunAsl({"finetune", "--out", "run", "--resume", "--steps", "512",
                                 "--actor-threads", "1", "--learner-threads", "1", "--json"},
                                dir.path());
  ASSERT_TRUE(resumed.exited);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const nlohmann::json again = nlohmann::json::parse(resumed.out);
  EXPECT_TRUE(again.at("resumed").get<bool>());
  EXPECT_EQ(again.at("transfer_copied"), out.at("transfer_copied"));
  EXPECT_GT(again.at("transfer_copied").get<int>(), 0);
  EXPECT_EQ(again.at("transfer_inflated"), nlohmann::json::array({"net.conv1.weight"}));
}

TEST(CliTest, MissingInputFiles) {
  const TempDir dir;
  ExpectRejected({"render", "--world", "absent.json", "--pose", "0,0,0"},
                 AllOf(HasSubstr("absent.json"), HasSubstr("check the path")), dir);
  ExpectRejected({"slam-eval", "--log", "absent.log"},
                 AllOf(HasSubstr("absent.log"), HasSubstr("check the path")), dir);
  ExpectRejected(
      {"render", "--world", kSimpleWorld.string(), "--pose", "0,0,0", "--urdf", "absent.urdf"},
      HasSubstr("absent.urdf"), dir);
}

TEST(CliTest, UnwritableOutputFolders) {
  const TempDir dir;
  dir.Write("file", "a regular file, not a folder\n");
  const std::string world = kSimpleWorld.string();
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--out", "missing/x.png"},
                 AllOf(HasSubstr("missing/x.png"), HasSubstr("folder 'missing' does not exist"),
                       HasSubstr("create it first")),
                 dir);
  ExpectRejected({"render", "--world", world, "--pose", "0,0,0", "--out", "file/x.png"},
                 AllOf(HasSubstr("file/x.png"), HasSubstr("create it first")), dir);
  ExpectRejected(
      {"render", "--world", world, "--pose", "0,0,0", "--out", "x.png", "--ground-truth",
       "file/gt.png"},
      AllOf(HasSubstr("file/gt.png: cannot write --ground-truth"), HasSubstr("create it first")),
      dir);
}

TEST(CliTest, MalformedWorlds) {
  const TempDir dir;
  dir.Write("bad.json", "not json");
  std::string no_kind = asl::ReadFile(kSimpleWorld);
  no_kind.replace(no_kind.find("\"kind\""), 6, "\"kinds\"");
  dir.Write("no_kind.json", no_kind);
  ExpectRejected({"render", "--world", "bad.json", "--pose", "0,0,0"},
                 AllOf(HasSubstr("bad.json: line 1, column"), HasSubstr("invalid JSON")), dir);
  ExpectRejected({"render", "--world", "no_kind.json", "--pose", "0,0,0"},
                 AllOf(HasSubstr("no_kind.json: obstacles[0].kind: missing required key")), dir);
}

TEST(CliTest, WorldWhereTheRobotCannotSpawn) {
  const TempDir dir;
  dir.Write("blocked.json", BlockedWorld());
  ExpectRejected({"bench", "sim", "--world", "blocked.json", "--seconds", "0.1"},
                 AllOf(HasSubstr("robot_start"), HasSubstr("no collision-free spawn"),
                       HasSubstr("enlarge the region")),
                 dir);
  // the frame could be drawn, but the ground truth cannot: nothing may be written
  ExpectRejected({"render", "--world", "blocked.json", "--pose", "0,0,0", "--width", "32",
                  "--height", "24", "--ground-truth", "gt.png"},
                 AllOf(HasSubstr("spawn region"), HasSubstr("enlarge robot_start.region")), dir);
}

TEST(CliTest, UrdfWithAMissingMesh) {
  const TempDir dir;
  const fs::path urdf = kCorpus / "urdf" / "missing_mesh.urdf";
  ExpectRejected(
      {"render", "--world", kSimpleWorld.string(), "--pose", "0,0,0", "--urdf", urdf.string()},
      AllOf(HasSubstr("missing_mesh.urdf"), HasSubstr("link 'base'"),
            HasSubstr("meshes/missing.obj' not found"), HasSubstr("relative to the URDF's folder")),
      dir);
  const fs::path broken = kCorpus / "urdf" / "broken.urdf";
  ExpectRejected(
      {"render", "--world", kSimpleWorld.string(), "--pose", "0,0,0", "--urdf", broken.string()},
      AllOf(HasSubstr("broken.urdf"), HasSubstr("not a valid URDF")), dir);
}

TEST(CliTest, MalformedCarmenLog) {
  const TempDir dir;
  dir.Write("short.log", "ODOM 0 0 0 0 0 0 1.0 nohost 1.0\nFLASER 3 1 2\n");
  ExpectRejected({"slam-eval", "--log", "short.log"},
                 AllOf(HasSubstr("short.log:2: FLASER: expected 14 fields"), HasSubstr("got 4")),
                 dir);
  dir.Write("word.log", "ODOM 0.0 x 0.0 0 0 0 1.0 nohost 1.0\n");
  ExpectRejected({"slam-eval", "--log", "word.log"}, HasSubstr("word.log:1"), dir);
}

#ifdef ASL_CLI_HAS_RL
TEST(CliTest, DamagedCheckpoints) {
  const TempDir dir;
  const std::string world = kSimpleWorld.string();
  const std::string truncated = (kCorpus / "checkpoint" / "truncated.ckpt").string();
  const std::string bad_crc = (kCorpus / "checkpoint" / "bad_crc.ckpt").string();
  dir.Write("text.ckpt", "hello\n");
  ExpectRejected({"eval", "--policy", truncated, "--world", world, "--episodes", "1"},
                 AllOf(HasSubstr("truncated.ckpt"), HasSubstr("the header announces"),
                       HasSubstr("truncated or damaged"), HasSubstr("use an earlier checkpoint")),
                 dir);
  ExpectRejected({"eval", "--policy", bad_crc, "--world", world, "--episodes", "1"},
                 AllOf(HasSubstr("bad_crc.ckpt"), HasSubstr("checksum mismatch")), dir);
  ExpectRejected(
      {"eval", "--policy", "text.ckpt", "--world", world, "--episodes", "1"},
      AllOf(HasSubstr("text.ckpt"), HasSubstr("not an Active SLAM Studio RL checkpoint")), dir);
  ExpectRejected({"explore", "--policy", truncated, "--world", world, "--out", "map"},
                 HasSubstr("truncated.ckpt"), dir);
}
#endif

}  // namespace
