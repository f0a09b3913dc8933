#include "mapping/map_io.h"

#include <filesystem>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::mapping {
namespace {

using ::testing::HasSubstr;

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("asl_map_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static TrinaryMap RandomMap() {
    TrinaryMap map;
    map.width = 37;
    map.height = 23;
    map.resolution_m = 0.05;
    map.origin = {-1.25, 3.5, 0.0};
    std::mt19937_64 rng(5);
    const int8_t values[3] = {-1, 0, 100};
    for (int i = 0; i < map.width * map.height; ++i) map.cells.push_back(values[rng() % 3]);
    return map;
  }

  std::filesystem::path dir_;
};

TEST_F(MapIoTest, PgmYamlRoundTrip) {
  const TrinaryMap map = RandomMap();
  WritePgmYaml(map, dir_ / "room");
  const std::string yaml = ReadFile(dir_ / "room.yaml");
  EXPECT_THAT(yaml, HasSubstr("image: room.pgm"));
  EXPECT_THAT(yaml, HasSubstr("occupied_thresh: 0.65"));
  EXPECT_THAT(yaml, HasSubstr("free_thresh: 0.196"));
  EXPECT_THAT(yaml, HasSubstr("origin: [-1.25, 3.5, 0]"));
  const TrinaryMap back = ReadPgmYaml(dir_ / "room.yaml");
  EXPECT_EQ(back.width, map.width);
  EXPECT_EQ(back.height, map.height);
  EXPECT_DOUBLE_EQ(back.resolution_m, map.resolution_m);
  EXPECT_DOUBLE_EQ(back.origin.x, map.origin.x);
  EXPECT_DOUBLE_EQ(back.origin.y, map.origin.y);
  EXPECT_EQ(back.cells, map.cells);
}

TEST_F(MapIoTest, PgmUsesMapServerValuesWithTheTopRowFirst) {
  TrinaryMap map;
  map.width = 3;
  map.height = 2;
  map.cells = {0,   100, -1,  // bottom row (lowest y)
               100, 100, 0};
  WritePgmYaml(map, dir_ / "tiny");
  const std::string pgm = ReadFile(dir_ / "tiny.pgm");
  ASSERT_GE(pgm.size(), 6u);
  const std::string pixels = pgm.substr(pgm.size() - 6);
  EXPECT_EQ((unsigned char)pixels[0], 0);    // top row: occupied
  EXPECT_EQ((unsigned char)pixels[2], 254);  // free
  EXPECT_EQ((unsigned char)pixels[3], 254);  // bottom row: free
  EXPECT_EQ((unsigned char)pixels[4], 0);
  EXPECT_EQ((unsigned char)pixels[5], 205);  // unknown
}

TEST_F(MapIoTest, SnapshotThresholds) {
  MapSnapshot snapshot;
  snapshot.width = 4;
  snapshot.height = 1;
  snapshot.occupancy = {-1.0f, 0.0f, 0.2f, 0.3f};
  const TrinaryMap map = ToTrinaryMap(snapshot);
  EXPECT_EQ(map.cells, (std::vector<int8_t>{-1, 0, 0, 100}));
}

TEST_F(MapIoTest, ReaderErrorsNameTheFileAndTheProblem) {
  WriteFileAtomically(dir_ / "bad.yaml", "image: missing.pgm\nresolution: 0.05\norigin: [0, 0]\n");
  EXPECT_THAT([&] { ReadPgmYaml(dir_ / "bad.yaml"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("bad.yaml:3: origin must have 3")));
  WriteFileAtomically(dir_ / "typo.yaml", "image: a.pgm\nresolutoin: 0.05\n");
  EXPECT_THAT(
      [&] { ReadPgmYaml(dir_ / "typo.yaml"); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("typo.yaml:2: unknown key 'resolutoin'")));
  WriteFileAtomically(dir_ / "ok.yaml", "image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_THAT([&] { ReadPgmYaml(dir_ / "ok.yaml"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("gone.pgm")));
  WriteFileAtomically(dir_ / "short.pgm", "P5\n4 4\n255\nabc");
  WriteFileAtomically(dir_ / "short.yaml",
                      "image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_THAT([&] { ReadPgmYaml(dir_ / "short.yaml"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("truncated")));
}

TEST_F(MapIoTest, PngAndCsvAreWritten) {
  const TrinaryMap map = RandomMap();
  WriteMapPng(map, {{-1.0, 3.6, 0}, {0.0, 4.0, 0}}, dir_ / "map.png", {{-1.0, 3.7, 0}});
  const std::string png = ReadFile(dir_ / "map.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  WriteTrajectoryCsv({{1, 2, 0.5}, {3, 4, -0.5}}, {10.0, 10.5}, dir_ / "t.csv");
  EXPECT_EQ(ReadFile(dir_ / "t.csv"),
            "index,time_s,x_m,y_m,theta_rad\n0,10,1,2,0.5\n1,10.5,3,4,-0.5\n");
}

}  // namespace
}  // namespace asl::mapping
