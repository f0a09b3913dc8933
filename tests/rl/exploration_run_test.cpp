#include "rl/exploration_run.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "rl/checkpoint.h"
#include "rl/policy.h"
#include "sim/robot_model.h"

namespace asl::rl {
namespace {

std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("exploration_run_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A run.json of default options, to be spoiled by a test.
nlohmann::json DefaultRunJson() {
  return {{"version", 1},
          {"world", "w.json"},
          {"env", EnvOptionsToJson(ExplorationEnvOptions{})},
          {"trainer", ToJson(TrainerOptions{})}};
}

// Writes `json` as a run folder's run.json and loads it: the InputError's message, or "" when
// it loaded.
std::string LoadError(const nlohmann::json& json, const std::string& dir_name) {
  const std::filesystem::path dir = FreshDir(dir_name);
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  try {
    LoadExplorationRun(dir);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// Every field run.json stores, away from its default.
ExplorationRun NonDefaultRun() {
  ExplorationRun run;
  run.world_path = "assets/worlds/complex.json";
  run.env.simulator.drive_model = sim::DriveModel::kWheeled;
  run.env.simulator.control_period_s = 0.2;
  run.env.camera.width = 64;
  run.env.camera.height = 48;
  run.env.camera.horizontal_fov_deg = 87.0;
  run.env.camera.vertical_fov_deg = 58.0;
  run.env.camera.depth_noise_stddev_m = 0.015;
  run.env.camera.color_noise_stddev = 3.5;
  run.env.use_depth = true;
  run.env.include_state = true;
  run.env.range_sectors = 12;
  run.env.range_max_m = 3.5;
  run.env.range_history = 3;
  run.env.max_steps = 321;
  run.env.reward.collision_reward = -7.0;
  run.env.reward.spin_reward = -0.25;
  run.env.reward.spin = {.window_s = 30.0, .min_turn_rad = 7.0, .max_extent_m = 4.0};
  run.env.simulator.odometry_noise = {0.05, 0.01, 0.07, 0.04};
  run.trainer.seed = 99;
  run.trainer.num_envs = 3;
  run.trainer.actor_threads = 1;
  run.trainer.network.algo = Algo::kConv;
  return run;
}

TEST(ExplorationRunTest, RunJsonRoundTripsEverythingAResumeNeeds) {
  const std::filesystem::path dir = FreshDir("round_trip");
  const ExplorationRun saved = NonDefaultRun();
  SaveExplorationRun(dir, saved);
  const ExplorationRun loaded = LoadExplorationRun(dir);
  EXPECT_EQ(loaded.world_path, saved.world_path);
  EXPECT_EQ(EnvOptionsToJson(loaded.env), EnvOptionsToJson(saved.env));
  EXPECT_EQ(ToJson(loaded.trainer), ToJson(saved.trainer));
  // spot checks that the comparison above is not between two defaults
  EXPECT_EQ(loaded.env.simulator.drive_model, sim::DriveModel::kWheeled);
  EXPECT_EQ(loaded.env.camera.width, 64);
  EXPECT_DOUBLE_EQ(loaded.env.camera.horizontal_fov_deg, 87.0);
  EXPECT_TRUE(loaded.env.use_depth);
  EXPECT_EQ(loaded.env.max_steps, 321);
  EXPECT_EQ(loaded.env.range_sectors, 12);
  EXPECT_DOUBLE_EQ(loaded.env.range_max_m, 3.5);
  EXPECT_EQ(loaded.env.range_history, 3);
  EXPECT_DOUBLE_EQ(loaded.env.simulator.odometry_noise.rotation_per_rad, 0.07);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.window_s, 30.0);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.max_extent_m, 4.0);
  EXPECT_EQ(loaded.trainer.seed, 99u);
  EXPECT_EQ(loaded.trainer.network.algo, Algo::kConv);
}

TEST(ExplorationRunTest, UnknownEnvKeyIsAnErrorNamingFileAndKey) {
  nlohmann::json json = DefaultRunJson();
  json["env"]["camera_fov"] = 1.0;
  const std::string message = LoadError(json, "unknown_key");
  EXPECT_NE(message.find("run.json"), std::string::npos) << message;
  EXPECT_NE(message.find("camera_fov"), std::string::npos) << message;
}

TEST(ExplorationRunTest, ARunJsonWithoutTheSpinDetectorKeysGetsTheDefaults) {
  // run folders written before the detector was configurable keep their meaning
  const std::filesystem::path dir = FreshDir("old_env");
  nlohmann::json json = DefaultRunJson();
  for (const char* key : {"spin_window_s", "spin_min_turn_rad", "spin_max_extent_m"}) {
    ASSERT_EQ(json["env"].erase(key), 1u) << key;
  }
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  const ExplorationRun loaded = LoadExplorationRun(dir);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.window_s, SpinDetectorOptions{}.window_s);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.max_extent_m, SpinDetectorOptions{}.max_extent_m);
}

TEST(ExplorationRunTest, ARunJsonWithoutTheFieldOfViewKeysHasTheKinectsView) {
  // run folders written before the field of view was configurable were trained with it
  const std::filesystem::path dir = FreshDir("old_camera");
  nlohmann::json json = DefaultRunJson();
  for (const char* key : {"camera_horizontal_fov_deg", "camera_vertical_fov_deg"}) {
    ASSERT_EQ(json["env"].erase(key), 1u) << key;
  }
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  const ExplorationRun loaded = LoadExplorationRun(dir);
  EXPECT_DOUBLE_EQ(loaded.env.camera.horizontal_fov_deg, 57.0);
  EXPECT_DOUBLE_EQ(loaded.env.camera.vertical_fov_deg, 43.0);
}

TEST(ExplorationRunTest, ARunJsonWithoutTheRangeKeysHasNoRangesInTheState) {
  // run folders written before the lidar's ranges could join the state had none
  const std::filesystem::path dir = FreshDir("old_state");
  nlohmann::json json = DefaultRunJson();
  json["env"]["include_state"] = true;
  for (const char* key : {"range_sectors", "range_max_m", "range_history"}) {
    ASSERT_EQ(json["env"].erase(key), 1u) << key;
  }
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  const ExplorationRun loaded = LoadExplorationRun(dir);
  EXPECT_EQ(loaded.env.range_sectors, 0);
  EXPECT_EQ(StateSize(loaded.env), 2);
}

TEST(ExplorationRunTest, RangeSectorsOutOfRangeAreAnErrorNamingTheKey) {
  nlohmann::json json = DefaultRunJson();
  json["env"]["range_sectors"] = 73;
  std::string message = LoadError(json, "bad_sectors");
  EXPECT_NE(message.find("range_sectors"), std::string::npos) << message;
  EXPECT_NE(message.find("[0, 72]"), std::string::npos) << message;
  json = DefaultRunJson();
  json["env"]["range_max_m"] = 0.1;
  message = LoadError(json, "bad_range_max");
  EXPECT_NE(message.find("range_max_m"), std::string::npos) << message;
  json = DefaultRunJson();
  json["env"]["range_history"] = 0;
  message = LoadError(json, "bad_range_history");
  EXPECT_NE(message.find("range_history"), std::string::npos) << message;
}

TEST(ExplorationRunTest, AnObservationLayoutKeepsAStateTheOptionsGiveAndElseGuessesIt) {
  ExplorationEnvOptions sectors_only;
  sectors_only.range_sectors = 16;
  ApplyObservationLayout(3, 60, 80, 16, sectors_only);  // the options' own state: kept
  EXPECT_FALSE(sectors_only.include_state);
  EXPECT_EQ(sectors_only.range_sectors, 16);
  EXPECT_FALSE(sectors_only.use_depth);

  ExplorationEnvOptions two_scans;  // 2 + 8 sectors of 2 scans: kept
  two_scans.include_state = true;
  two_scans.range_sectors = 8;
  two_scans.range_history = 2;
  ApplyObservationLayout(3, 60, 80, 18, two_scans);
  EXPECT_EQ(two_scans.range_sectors, 8);
  EXPECT_EQ(two_scans.range_history, 2);

  ExplorationEnvOptions guessed;  // no state in the options, 18 values in the layout
  ApplyObservationLayout(4, 48, 64, 18, guessed);
  EXPECT_TRUE(guessed.use_depth);
  EXPECT_EQ(guessed.camera.width, 64);
  EXPECT_EQ(guessed.camera.height, 48);
  EXPECT_TRUE(guessed.include_state);
  EXPECT_EQ(guessed.range_sectors, 16);
  EXPECT_EQ(StateSize(guessed), 18);

  ApplyObservationLayout(3, 60, 80, 0, guessed);  // a network without a state input
  EXPECT_FALSE(guessed.include_state);
  EXPECT_EQ(guessed.range_sectors, 0);
}

TEST(ExplorationRunTest, AFieldOfViewOutOfRangeIsAnErrorNamingTheKey) {
  nlohmann::json json = DefaultRunJson();
  json["env"]["camera_horizontal_fov_deg"] = 180.0;
  const std::string message = LoadError(json, "bad_fov");
  EXPECT_NE(message.find("camera_horizontal_fov_deg"), std::string::npos) << message;
  EXPECT_NE(message.find("[10, 170]"), std::string::npos) << message;
}

TEST(ExplorationRunTest, ANonPositiveSpinExtentIsAnErrorNamingTheKey) {
  nlohmann::json json = DefaultRunJson();
  json["env"]["spin_max_extent_m"] = 0.0;
  const std::string message = LoadError(json, "bad_spin");
  EXPECT_NE(message.find("spin_max_extent_m"), std::string::npos) << message;
}

TEST(ExplorationRunTest, APositiveCollisionRewardIsAnErrorNamingTheKey) {
  // a "reward" for colliding would silently train the opposite of exploration
  nlohmann::json json = DefaultRunJson();
  json["env"]["collision_reward"] = 5.0;
  const std::string message = LoadError(json, "bad_collision_reward");
  EXPECT_NE(message.find("collision_reward"), std::string::npos) << message;
  EXPECT_NE(message.find("<= 0"), std::string::npos) << message;
}

TEST(ExplorationRunTest, OtherVersionsAndBadDriveModelsAreRejected) {
  nlohmann::json json = DefaultRunJson();
  json["version"] = 2;
  EXPECT_NE(LoadError(json, "bad_version").find("version"), std::string::npos);
  json["version"] = 1;
  json["env"]["drive_model"] = "hover";
  const std::string message = LoadError(json, "bad_drive");
  EXPECT_NE(message.find("drive_model"), std::string::npos) << message;
}

TEST(ExplorationRunTest, APolicysOwnEnvRecordComesBeforeARunJsonBesideIt) {
  // the shipped policy's network with an 87 x 58 degree camera recorded in the file, put in a
  // folder whose run.json has the Kinect's 57 x 43: the file's own record wins
  const std::filesystem::path shipped =
      sim::DefaultAssetsDir() / "policies" / "rppo_simple_to_complex.ckpt";
  const std::filesystem::path dir = FreshDir("own_env");
  Checkpoint checkpoint = LoadCheckpoint(shipped);
  ExplorationEnvOptions wide = EnvOptionsForPolicy(*Policy::Load(shipped), shipped);
  wide.camera.horizontal_fov_deg = 87.0;
  wide.camera.vertical_fov_deg = 58.0;
  checkpoint.env = EnvOptionsToJson(wide);
  SaveCheckpoint(dir / "policy.ckpt", checkpoint);
  WriteFileAtomically(dir / ExplorationRun::kFileName, DefaultRunJson().dump());
  PolicyEnvSource source = PolicyEnvSource::kObservationLayout;
  const ExplorationEnvOptions used =
      EnvOptionsForPolicy(*Policy::Load(dir / "policy.ckpt"), dir / "policy.ckpt", &source);
  EXPECT_EQ(source, PolicyEnvSource::kCheckpoint);
  EXPECT_DOUBLE_EQ(used.camera.horizontal_fov_deg, 87.0);
  EXPECT_DOUBLE_EQ(used.camera.vertical_fov_deg, 58.0);

  // a file without a record (written before checkpoints carried one) takes the run.json's
  ExplorationRun narrow;
  narrow.env = wide;
  narrow.env.camera.horizontal_fov_deg = 60.0;
  narrow.env.camera.vertical_fov_deg = 45.0;
  SaveExplorationRun(dir, narrow);
  checkpoint.env = nullptr;
  SaveCheckpoint(dir / "older.ckpt", checkpoint);
  const ExplorationEnvOptions older =
      EnvOptionsForPolicy(*Policy::Load(dir / "older.ckpt"), dir / "older.ckpt", &source);
  EXPECT_EQ(source, PolicyEnvSource::kRunJson);
  EXPECT_DOUBLE_EQ(older.camera.horizontal_fov_deg, 60.0);
  EXPECT_DOUBLE_EQ(older.camera.vertical_fov_deg, 45.0);

  // away from any run.json: the default env with the observations the policy expects, and the
  // caller is told that the camera is a guess
  const std::filesystem::path away = FreshDir("own_env_away") / "older.ckpt";
  std::filesystem::copy_file(dir / "older.ckpt", away);
  const ExplorationEnvOptions guessed = EnvOptionsForPolicy(*Policy::Load(away), away, &source);
  EXPECT_EQ(source, PolicyEnvSource::kObservationLayout);
  EXPECT_STREQ(ToString(source), "observation layout");
  EXPECT_DOUBLE_EQ(guessed.camera.horizontal_fov_deg,
                   ExplorationEnvOptions{}.camera.horizontal_fov_deg);
  EXPECT_TRUE(guessed.use_depth);
  EXPECT_TRUE(guessed.include_state);
}

}  // namespace
}  // namespace asl::rl
