#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mapping/pose2.h"
#include "mapping/sensor_data.h"

/// @file
/// A reader (and writer) of CARMEN robot logs: FLASER, ROBOTLASER1, ODOM and PARAM lines, plain
/// text or gzip. Other message types and comments are skipped.

namespace asl::mapping {

/// One laser message (FLASER or ROBOTLASER1).
struct CarmenScan {
  int line = 0;    ///< 1-based line number in the log
  LaserScan scan;  ///< ranges and angles; time_s is the message's ipc_timestamp
  Pose2 X_WL;      ///< laser pose recorded with the scan (m, m, rad)
  Pose2 X_OR;      ///< robot (odometry) pose recorded with the scan
  std::string hostname;
  double logger_time_s = 0.0;
};

/// One ODOM message.
struct CarmenOdometry {
  int line = 0;
  double time_s = 0.0;    ///< ipc_timestamp (s)
  Pose2 X_OR;             ///< odometry pose
  double tv_mps = 0.0;    ///< translational velocity (m/s)
  double rv_radps = 0.0;  ///< rotational velocity (rad/s)
  double accel_mps2 = 0.0;
};

/// The messages of a log that mapping/ uses, in file order per type.
struct CarmenLog {
  std::vector<std::pair<std::string, std::string>> params;  ///< PARAM name value
  std::vector<CarmenScan> scans;
  std::vector<CarmenOdometry> odometry;
};

/// How to interpret the laser readings.
struct CarmenReadOptions {
  /// FLASER lines carry no range limit: readings at or beyond this are "no return" (m).
  /// SICK scanners log 81.9 m (Intel, CSAIL) or 50.0 m (ACES) there; keep it <= 50.
  float flaser_range_max_m = 50.0f;
};

/// Angle between FLASER beams (rad), which CARMEN does not record: beam i is at
/// -90° + i·increment. 180 or 181 beams are 1° apart, 360 or 361 beams 0.5° (likewise 540/541,
/// 720/721), as in GMapping's CARMEN reader; other counts spread evenly over 180°. (For the
/// 180-beam Intel log this matches the reference poses: with 180°/179 spacing instead, SLAM on
/// noise-free odometry scores ATE 0.095 m on the first 300 scans, with 1° spacing 0.053 m.)
float FlaserAngleIncrement(int beams);

/// Parses a log held in memory; `source` names it in error messages.
/// @throws InputError "<source>:<line>: <message>" for a malformed FLASER, ROBOTLASER1, ODOM or
/// PARAM line (wrong field count, a field that is not a number, a negative beam count).
CarmenLog ParseCarmenLog(const std::string& text, const std::string& source,
                         const CarmenReadOptions& options = {});

/// Reads a log from a file, plain or gzip-compressed.
/// @throws InputError naming the file when it cannot be read, or as ParseCarmenLog.
CarmenLog ReadCarmenLog(const std::filesystem::path& path, const CarmenReadOptions& options = {});

/// Formats PARAM, ODOM and FLASER lines in CARMEN syntax, ODOM and FLASER merged by time.
/// Numbers are printed so that they read back to the same values (FLASER angles must be the
/// CARMEN convention: -90° + i·180°/(n-1)).
std::string FormatCarmenLog(const CarmenLog& log);

/// Writes FormatCarmenLog atomically (plain text).
void WriteCarmenLog(const std::filesystem::path& path, const CarmenLog& log);

}  // namespace asl::mapping
