#include "app/figures/run_curves.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"

namespace asl::figures {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

const char* kEpisodes =
    "episode,env_steps,update,env,return,length,collision,truncated,mean_v_mps,"
    "mean_abs_omega_radps\n"
    "0,10,0,0,-9,10,1,0,0.3,0.1\n"
    "1,40,0,1,20,400,0,1,0.4,0.2\n"
    "2,90,1,2,30,500,0,1,0.5,0.3\n"
    "3,95,1,3,-8,5,1,0,0.2,0.4\n";

TEST(RunCurvesTest, MovingAverageOfReturnsOverTheLastWindowEpisodes) {
  const CsvTable table = ReadCsv(WriteFile("asl_fig_episodes.csv", kEpisodes));
  const Curve c = EpisodeCurve(table, EpisodeQuantity::kReturn, EpisodeAxis::kEnvSteps, 2);
  ASSERT_EQ(c.x.size(), 4u);
  EXPECT_DOUBLE_EQ(c.x[3], 95);
  EXPECT_DOUBLE_EQ(c.y[0], -9);  // one episode so far
  EXPECT_DOUBLE_EQ(c.y[1], (-9 + 20) / 2.0);
  EXPECT_DOUBLE_EQ(c.y[2], (20 + 30) / 2.0);
  EXPECT_DOUBLE_EQ(c.y[3], (30 - 8) / 2.0);
  EXPECT_DOUBLE_EQ(FirstReach(c, 25), 90);
  EXPECT_LT(FirstReach(c, 26), 0);
}

TEST(RunCurvesTest, AverageRewardAndCollisionRate) {
  const CsvTable table = ReadCsv(WriteFile("asl_fig_episodes2.csv", kEpisodes));
  const Curve r = EpisodeCurve(table, EpisodeQuantity::kAverageReward, EpisodeAxis::kEpisode, 1);
  EXPECT_DOUBLE_EQ(r.x[2], 2);
  EXPECT_DOUBLE_EQ(r.y[1], 20.0 / 400.0);
  EXPECT_DOUBLE_EQ(r.y[2], 30.0 / 500.0);
  const Curve c = EpisodeCurve(table, EpisodeQuantity::kCollisionRate, EpisodeAxis::kEpisode, 4);
  EXPECT_DOUBLE_EQ(c.y[3], 0.5);
}

TEST(RunCurvesTest, ErrorsNameTheFileTheLineAndTheColumn) {
  const std::string bad = WriteFile("asl_fig_bad.csv", "episode,return\n0,1\n1,abc\n");
  try {
    ReadCsv(bad);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("asl_fig_bad.csv:3: column 'return' is 'abc'"),
              std::string::npos)
        << e.what();
  }
  const CsvTable table = ReadCsv(WriteFile("asl_fig_short.csv", "episode,return\n0,1\n"));
  try {
    EpisodeCurve(table, EpisodeQuantity::kAverageReward, EpisodeAxis::kEpisode, 1);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'length'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadCsv(WriteFile("asl_fig_ragged.csv", "a,b\n1\n")), InputError);
  EXPECT_THROW(ReadCsv("/nonexistent/episodes.csv"), InputError);
  EXPECT_THROW(ParseEpisodeQuantity("reward"), InputError);
}

}  // namespace
}  // namespace asl::figures
