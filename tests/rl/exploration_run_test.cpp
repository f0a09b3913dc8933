#include "rl/exploration_run.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::rl {
namespace {

std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("exploration_run_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Every field run.json stores, away from its default.
ExplorationRun NonDefaultRun() {
  ExplorationRun run;
  run.world_path = "assets/worlds/complex.json";
  run.env.simulator.drive_model = sim::DriveModel::kWheeled;
  run.env.simulator.control_period_s = 0.2;
  run.env.camera.width = 64;
  run.env.camera.height = 48;
  run.env.camera.depth_noise_stddev_m = 0.015;
  run.env.camera.color_noise_stddev = 3.5;
  run.env.use_depth = true;
  run.env.include_state = true;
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
  EXPECT_TRUE(loaded.env.use_depth);
  EXPECT_EQ(loaded.env.max_steps, 321);
  EXPECT_DOUBLE_EQ(loaded.env.simulator.odometry_noise.rotation_per_rad, 0.07);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.window_s, 30.0);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.max_extent_m, 4.0);
  EXPECT_EQ(loaded.trainer.seed, 99u);
  EXPECT_EQ(loaded.trainer.network.algo, Algo::kConv);
}

TEST(ExplorationRunTest, UnknownEnvKeyIsAnErrorNamingFileAndKey) {
  const std::filesystem::path dir = FreshDir("unknown_key");
  nlohmann::json json = {{"version", 1},
                         {"world", "w.json"},
                         {"env", EnvOptionsToJson(ExplorationEnvOptions{})},
                         {"trainer", ToJson(TrainerOptions{})}};
  json["env"]["camera_fov"] = 1.0;
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  try {
    LoadExplorationRun(dir);
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("run.json"), std::string::npos) << message;
    EXPECT_NE(message.find("camera_fov"), std::string::npos) << message;
  }
}

TEST(ExplorationRunTest, ARunJsonWithoutTheSpinDetectorKeysGetsTheDefaults) {
  // run folders written before the detector was configurable keep their meaning
  const std::filesystem::path dir = FreshDir("old_env");
  nlohmann::json json = {{"version", 1},
                         {"world", "w.json"},
                         {"env", EnvOptionsToJson(ExplorationEnvOptions{})},
                         {"trainer", ToJson(TrainerOptions{})}};
  for (const char* key : {"spin_window_s", "spin_min_turn_rad", "spin_max_extent_m"}) {
    ASSERT_EQ(json["env"].erase(key), 1u) << key;
  }
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  const ExplorationRun loaded = LoadExplorationRun(dir);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.window_s, SpinDetectorOptions{}.window_s);
  EXPECT_DOUBLE_EQ(loaded.env.reward.spin.max_extent_m, SpinDetectorOptions{}.max_extent_m);
}

TEST(ExplorationRunTest, ANonPositiveSpinExtentIsAnErrorNamingTheKey) {
  const std::filesystem::path dir = FreshDir("bad_spin");
  nlohmann::json json = {{"version", 1},
                         {"world", "w.json"},
                         {"env", EnvOptionsToJson(ExplorationEnvOptions{})},
                         {"trainer", ToJson(TrainerOptions{})}};
  json["env"]["spin_max_extent_m"] = 0.0;
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  try {
    LoadExplorationRun(dir);
    FAIL() << "spin_max_extent_m = 0 was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("spin_max_extent_m"), std::string::npos)
        << error.what();
  }
}

TEST(ExplorationRunTest, OtherVersionsAndBadDriveModelsAreRejected) {
  const std::filesystem::path dir = FreshDir("bad_values");
  nlohmann::json json = {{"version", 2},
                         {"world", "w.json"},
                         {"env", EnvOptionsToJson(ExplorationEnvOptions{})},
                         {"trainer", ToJson(TrainerOptions{})}};
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  EXPECT_THROW(LoadExplorationRun(dir), InputError);
  json["version"] = 1;
  json["env"]["drive_model"] = "hover";
  WriteFileAtomically(dir / ExplorationRun::kFileName, json.dump());
  try {
    LoadExplorationRun(dir);
    FAIL() << "drive_model \"hover\" was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("drive_model"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace asl::rl
