// Replays every file of tests/fuzz_corpus/<target>/ through the asl::fuzz function that the
// libFuzzer target of the same name runs (fuzz/fuzz_inputs.h), in the normal build: a reader
// that crashes, trips a sanitizer or throws anything but asl::InputError on a saved input fails
// here, without clang. Also checks that the valid seeds really get through their reader, so the
// fuzzers start from inputs that reach deep into the parsers.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "mapping/carmen_log.h"
#include "mapping/map_io.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

#include "fuzz_inputs.h"
#ifdef ASL_REPLAY_CHECKPOINTS
#include "rl/checkpoint.h"
#endif

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(ASL_SOURCE_DIR) / "tests" / "fuzz_corpus";

struct Target {
  std::string name;
  void (*run)(const uint8_t*, size_t);
};

std::vector<Target> Targets() {
  std::vector<Target> targets = {{"world", asl::fuzz::FuzzWorld},
                                 {"urdf", asl::fuzz::FuzzUrdf},
                                 {"carmen", asl::fuzz::FuzzCarmen},
                                 {"pgm_yaml", asl::fuzz::FuzzPgmYaml}};
#ifdef ASL_REPLAY_CHECKPOINTS
  targets.push_back({"checkpoint", asl::fuzz::FuzzCheckpoint});
#endif
  return targets;
}

std::vector<fs::path> CorpusFiles(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpus / target)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class CorpusReplayTest : public testing::TestWithParam<Target> {};

TEST_P(CorpusReplayTest, EveryInputIsReadOrRejectedWithInputError) {
  const Target& target = GetParam();
  const std::vector<fs::path> files = CorpusFiles(target.name);
  ASSERT_GE(files.size(), 3u) << "tests/fuzz_corpus/" << target.name
                              << " needs its seeds (see fuzz/README.md)";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const std::string bytes = asl::ReadFile(file);
    EXPECT_NO_THROW(target.run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()))
        << "the reader threw something other than asl::InputError";
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, CorpusReplayTest, testing::ValuesIn(Targets()),
                         [](const testing::TestParamInfo<Target>& param_info) {
                           return param_info.param.name;
                         });

// The valid seeds parse, with the content they were written with.
TEST(CorpusSeedsTest, ValidSeedsAreAccepted) {
  EXPECT_NO_THROW(asl::sim::ParseWorld(asl::ReadFile(kCorpus / "world" / "simple.json"),
                                       "simple.json", kCorpus / "world"));
  const asl::sim::RobotModel robot = asl::sim::LoadRobotModel(kCorpus / "urdf" / "mini.urdf");
  EXPECT_NEAR(robot.TotalMass(), 1.2, 1e-12);
  const asl::mapping::CarmenLog log =
      asl::mapping::ParseCarmenLog(asl::ReadFile(kCorpus / "carmen" / "small.log"), "small.log");
  EXPECT_EQ(log.scans.size(), 2u);
  EXPECT_EQ(log.odometry.size(), 2u);
}

TEST(CorpusSeedsTest, PgmYamlSeedsSplitIntoAMap) {
  const std::string bytes = asl::ReadFile(kCorpus / "pgm_yaml" / "small_p5");
  const auto [yaml, pgm] = asl::fuzz::SplitAt(bytes, "---PGM---\n");
  const fs::path dir = asl::fuzz::ScratchDir() / "seed";
  fs::create_directories(dir);
  asl::fuzz::WriteScratch(dir / "map.yaml", yaml);
  asl::fuzz::WriteScratch(dir / "map.pgm", pgm);
  const asl::mapping::TrinaryMap map = asl::mapping::ReadPgmYaml(dir / "map.yaml");
  EXPECT_EQ(map.width, 4);
  EXPECT_EQ(map.height, 3);
  EXPECT_NEAR(map.resolution_m, 0.05, 1e-12);
  EXPECT_EQ(std::count(map.cells.begin(), map.cells.end(), int8_t{100}), 4);
  EXPECT_EQ(std::count(map.cells.begin(), map.cells.end(), int8_t{-1}), 4);
}

#ifdef ASL_REPLAY_CHECKPOINTS
TEST(CorpusSeedsTest, CheckpointSeedLoads) {
  const asl::rl::Checkpoint c = asl::rl::LoadCheckpoint(kCorpus / "checkpoint" / "small.ckpt");
  ASSERT_EQ(c.tensors.size(), 2u);
  EXPECT_EQ(c.tensors[0].values, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}
#endif

}  // namespace
