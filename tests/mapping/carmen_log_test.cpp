#include "mapping/carmen_log.h"

#include <cstring>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const char* kLog =
    "# message formats defined: PARAM SYNC ODOM FLASER\n"
    "PARAM robot_frontlaser_offset 0.1 nohost 0\n"
    "ODOM 1.5 2.5 0.25 0.3 0.1 0 12.5 host 12.6\n"
    "FLASER 3 1.0 2.5 81.9 4.0 5.0 0.5 4.1 5.1 0.6 13.0 host 13.1\n"
    "NEFF 30\n"
    "ROBOTLASER1 0 -1.5708 3.14159 0.0174533 30 0.01 0 2 1.5 2.5 0 0.1 0.2 0.3 0.4 0.5 0.6 0 0 "
    "0 0 0 14.0 host 14.1\n";

TEST(CarmenLogTest, ParsesEveryMessageType) {
  const CarmenLog log = ParseCarmenLog(kLog, "test.log");
  ASSERT_EQ(log.params.size(), 1u);
  EXPECT_EQ(log.params[0].first, "robot_frontlaser_offset");
  EXPECT_EQ(log.params[0].second, "0.1");
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_DOUBLE_EQ(log.odometry[0].X_OR.x, 1.5);
  EXPECT_DOUBLE_EQ(log.odometry[0].time_s, 12.5);
  ASSERT_EQ(log.scans.size(), 2u);
  const CarmenScan& f = log.scans[0];
  EXPECT_EQ(f.line, 4);
  EXPECT_EQ(f.scan.ranges_m, (std::vector<float>{1.0f, 2.5f, 81.9f}));
  EXPECT_DOUBLE_EQ(f.X_WL.theta, 0.5);
  EXPECT_DOUBLE_EQ(f.X_OR.x, 4.1);
  EXPECT_DOUBLE_EQ(f.scan.time_s, 13.0);
  EXPECT_NEAR(f.scan.angle_min_rad, -M_PI / 2, 1e-6);
  EXPECT_NEAR(f.scan.angle_increment_rad, M_PI / 2, 1e-6);  // 3 beams over 180°
  EXPECT_NEAR(FlaserAngleIncrement(180), M_PI / 180, 1e-7);
  EXPECT_NEAR(FlaserAngleIncrement(181), M_PI / 180, 1e-7);
  EXPECT_NEAR(FlaserAngleIncrement(361), M_PI / 360, 1e-7);
  EXPECT_FLOAT_EQ(f.scan.range_max_m, 50.0f);
  const CarmenScan& r = log.scans[1];
  EXPECT_EQ(r.scan.ranges_m, (std::vector<float>{1.5f, 2.5f}));
  EXPECT_NEAR(r.scan.angle_increment_rad, 0.0174533, 1e-6);
  EXPECT_FLOAT_EQ(r.scan.range_max_m, 30.0f);
  EXPECT_DOUBLE_EQ(r.X_OR.theta, 0.6);
  EXPECT_DOUBLE_EQ(r.scan.time_s, 14.0);
}

TEST(CarmenLogTest, ErrorsNameTheLineAndTheProblem) {
  EXPECT_THAT([] { ParseCarmenLog("PARAM a 1 h 0\nFLASER 3 1 2 3 0 0 0 0 0 0 5 h\n", "x.log"); },
              ThrowsMessage<InputError>(HasSubstr("x.log:2: FLASER: expected 14 fields")));
  EXPECT_THAT([] { ParseCarmenLog("\n\nODOM 1 2 abc 0 0 0 5 h 5\n", "y.log"); },
              ThrowsMessage<InputError>(
                  HasSubstr("y.log:3: ODOM: theta (field 3) is not a number: 'abc'")));
  EXPECT_THAT(
      [] { ParseCarmenLog("FLASER -2 1 2\n", "z.log"); },
      ThrowsMessage<InputError>(HasSubstr("z.log:1: FLASER: beam count (field 1) must be")));
  EXPECT_THAT([] { ParseCarmenLog("PARAM lonely\n", "p.log"); },
              ThrowsMessage<InputError>(HasSubstr("p.log:1: PARAM: expected PARAM name value")));
  EXPECT_THAT([] { ReadCarmenLog("/nonexistent/dir/none.log"); },
              ThrowsMessage<InputError>(HasSubstr("/nonexistent/dir/none.log: cannot open")));
}

TEST(CarmenLogTest, ReadsPlainAndGzipFilesAndWritesWhatItReads) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("asl_carmen_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "plain.log", kLog);
  gzFile gz = gzopen((dir / "packed.log.gz").c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  gzwrite(gz, kLog, unsigned(std::strlen(kLog)));
  gzclose(gz);
  const CarmenLog plain = ReadCarmenLog(dir / "plain.log");
  const CarmenLog packed = ReadCarmenLog(dir / "packed.log.gz");
  EXPECT_EQ(packed.scans.size(), plain.scans.size());
  EXPECT_EQ(packed.scans[0].scan.ranges_m, plain.scans[0].scan.ranges_m);

  // FLASER-only round trip through the writer keeps every number exactly
  CarmenLog only_flaser = plain;
  only_flaser.scans.resize(1);
  only_flaser.scans[0].X_OR = {0.1234567890123, -7.000000001, 3.1};
  WriteCarmenLog(dir / "out.log", only_flaser);
  const CarmenLog back = ReadCarmenLog(dir / "out.log");
  ASSERT_EQ(back.scans.size(), 1u);
  ASSERT_EQ(back.odometry.size(), 1u);
  EXPECT_EQ(back.scans[0].scan.ranges_m, only_flaser.scans[0].scan.ranges_m);
  EXPECT_DOUBLE_EQ(back.scans[0].X_OR.x, 0.1234567890123);
  EXPECT_DOUBLE_EQ(back.scans[0].X_OR.y, -7.000000001);
  EXPECT_DOUBLE_EQ(back.odometry[0].X_OR.theta, 0.25);
  EXPECT_EQ(back.params, only_flaser.params);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asl::mapping
