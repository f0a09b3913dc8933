#include "mapping/carmen_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>

#include <zlib.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::mapping {

namespace {

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

class LineParser {
 public:
  LineParser(const std::string& source, int line, std::string_view type,
             std::vector<std::string_view> words)
      : source_(source), line_(line), type_(type), words_(std::move(words)) {}

  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ": " + std::string(type_) + ": " +
                     message);
  }

  size_t size() const { return words_.size(); }

  double Number(size_t index, const char* what) const {
    if (index >= words_.size()) {
      Fail(std::string("missing ") + what + " (field " + std::to_string(index) + "; the line has " +
           std::to_string(words_.size()) + " fields)");
    }
    const std::string_view word = words_[index];
    double value = 0.0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc() || end != word.data() + word.size()) {
      // from_chars rejects a leading '+' and ".5"-style forms some loggers print
      std::string copy(word);
      char* copy_end = nullptr;
      value = std::strtod(copy.c_str(), &copy_end);
      if (copy_end != copy.c_str() + copy.size()) {
        Fail(std::string(what) + " (field " + std::to_string(index) + ") is not a number: '" +
             copy + "'");
      }
    }
    if (!std::isfinite(value)) {
      Fail(std::string(what) + " (field " + std::to_string(index) + ") is not finite");
    }
    return value;
  }

  int Count(size_t index, const char* what) const {
    const double value = Number(index, what);
    if (value < 0 || value != std::floor(value) || value > 100000) {
      Fail(std::string(what) + " (field " + std::to_string(index) +
           ") must be a whole number in [0, 100000], got " + std::string(words_[index]));
    }
    return int(value);
  }

  std::string Word(size_t index, const char* what) const {
    if (index >= words_.size()) Fail(std::string("missing ") + what);
    return std::string(words_[index]);
  }

  void ExpectSize(size_t expected, const std::string& layout) const {
    if (words_.size() != expected) {
      Fail("expected " + std::to_string(expected) + " fields (" + layout + "), got " +
           std::to_string(words_.size()));
    }
  }

 private:
  const std::string& source_;
  int line_;
  std::string_view type_;
  std::vector<std::string_view> words_;
};

}  // namespace

float FlaserAngleIncrement(int beams) {
  // the SICK resolutions, as GMapping's CARMEN reader has them: 180 or 181 beams are 1° apart,
  // 360 or 361 beams 0.5°, and so on; other counts spread over 180°
  for (int per_pi : {180, 360, 540, 720}) {
    if (beams == per_pi || beams == per_pi + 1) return float(M_PI / per_pi);
  }
  return beams > 1 ? float(M_PI / (beams - 1)) : 0.0f;
}

namespace {

void ParseFlaser(const LineParser& p, int line, const CarmenReadOptions& options, CarmenLog& log) {
  const int n = p.Count(1, "beam count");
  p.ExpectSize(size_t(n) + 11,
               "FLASER n r_1..r_n x y theta odom_x odom_y odom_theta "
               "ipc_timestamp hostname logger_timestamp, n = " +
                   std::to_string(n));
  CarmenScan scan;
  scan.line = line;
  scan.scan.ranges_m.resize(size_t(n));
  for (int i = 0; i < n; ++i)
    scan.scan.ranges_m[size_t(i)] = float(p.Number(2 + size_t(i), "range"));
  const size_t k = 2 + size_t(n);
  scan.X_WL = {p.Number(k, "x"), p.Number(k + 1, "y"), p.Number(k + 2, "theta")};
  scan.X_OR = {p.Number(k + 3, "odom_x"), p.Number(k + 4, "odom_y"), p.Number(k + 5, "odom_theta")};
  scan.scan.time_s = p.Number(k + 6, "ipc_timestamp");
  scan.hostname = p.Word(k + 7, "hostname");
  scan.logger_time_s = p.Number(k + 8, "logger_timestamp");
  scan.scan.angle_min_rad = float(-M_PI / 2);
  scan.scan.angle_increment_rad = FlaserAngleIncrement(n);
  scan.scan.range_max_m = options.flaser_range_max_m;
  log.scans.push_back(std::move(scan));
}

void ParseRobotLaser(const LineParser& p, int line, CarmenLog& log) {
  // ROBOTLASER1 laser_type start_angle fov resolution max_range accuracy remission_mode
  //   n r_1..r_n m e_1..e_m laser_x laser_y laser_theta robot_x robot_y robot_theta
  //   tv rv forward_safety side_safety turn_axis ipc_timestamp hostname logger_timestamp
  CarmenScan scan;
  scan.line = line;
  const double start_angle = p.Number(2, "start_angle");
  const double resolution = p.Number(4, "angular_resolution");
  const double max_range = p.Number(5, "maximum_range");
  const int n = p.Count(8, "range count");
  const size_t m_index = 9 + size_t(n);
  const int m = p.Count(m_index, "remission count");
  const size_t k = m_index + 1 + size_t(m);
  p.ExpectSize(k + 14, "ROBOTLASER1 with n = " + std::to_string(n) + " ranges and m = " +
                           std::to_string(m) + " remissions: 8 + n + 1 + m + 14 fields");
  scan.scan.ranges_m.resize(size_t(n));
  for (int i = 0; i < n; ++i)
    scan.scan.ranges_m[size_t(i)] = float(p.Number(9 + size_t(i), "range"));
  scan.X_WL = {p.Number(k, "laser_x"), p.Number(k + 1, "laser_y"), p.Number(k + 2, "laser_theta")};
  scan.X_OR = {p.Number(k + 3, "robot_x"), p.Number(k + 4, "robot_y"),
               p.Number(k + 5, "robot_theta")};
  scan.scan.time_s = p.Number(k + 11, "ipc_timestamp");
  scan.hostname = p.Word(k + 12, "hostname");
  scan.logger_time_s = p.Number(k + 13, "logger_timestamp");
  scan.scan.angle_min_rad = float(start_angle);
  scan.scan.angle_increment_rad = float(resolution);
  scan.scan.range_max_m = float(max_range);
  log.scans.push_back(std::move(scan));
}

}  // namespace

CarmenLog ParseCarmenLog(const std::string& text, const std::string& source,
                         const CarmenReadOptions& options) {
  CarmenLog log;
  size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line;
    const std::string_view content(text.data() + start, end - start);
    start = end + 1;
    std::vector<std::string_view> words = SplitWords(content);
    if (words.empty() || words[0][0] == '#') continue;
    const std::string_view type = words[0];
    if (type != "FLASER" && type != "ROBOTLASER1" && type != "ODOM" && type != "PARAM") continue;
    const LineParser p(source, line, type, std::move(words));
    if (type == "FLASER") {
      ParseFlaser(p, line, options, log);
    } else if (type == "ROBOTLASER1") {
      ParseRobotLaser(p, line, log);
    } else if (type == "ODOM") {
      p.ExpectSize(10, "ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp");
      CarmenOdometry odometry;
      odometry.line = line;
      odometry.X_OR = {p.Number(1, "x"), p.Number(2, "y"), p.Number(3, "theta")};
      odometry.tv_mps = p.Number(4, "tv");
      odometry.rv_radps = p.Number(5, "rv");
      odometry.accel_mps2 = p.Number(6, "accel");
      odometry.time_s = p.Number(7, "ipc_timestamp");
      log.odometry.push_back(odometry);
    } else {
      if (p.size() < 3)
        p.Fail("expected PARAM name value [ipc_timestamp hostname logger_timestamp]");
      log.params.emplace_back(p.Word(1, "name"), p.Word(2, "value"));
    }
  }
  return log;
}

CarmenLog ReadCarmenLog(const std::filesystem::path& path, const CarmenReadOptions& options) {
  // gzread reads plain files unchanged, so one path serves both
  std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), &gzclose);
  ThrowUnless(file != nullptr, path.string() + ": cannot open the log (check the path)");
  std::string text;
  char buffer[1 << 16];
  int read = 0;
  while ((read = gzread(file.get(), buffer, sizeof(buffer))) > 0) text.append(buffer, size_t(read));
  if (read < 0) {
    int code = 0;
    throw InputError(path.string() + ": cannot read the log: " + gzerror(file.get(), &code));
  }
  return ParseCarmenLog(text, path.string(), options);
}

namespace {

void Append(std::string& out, double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void Append(std::string& out, float value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

}  // namespace

std::string FormatCarmenLog(const CarmenLog& log) {
  std::string out = "# written by asl (Active SLAM Studio)\n";
  for (const auto& [name, value] : log.params) out += "PARAM " + name + " " + value + " nohost 0\n";
  size_t o = 0, s = 0;
  while (o < log.odometry.size() || s < log.scans.size()) {
    const bool odometry_first =
        s == log.scans.size() ||
        (o < log.odometry.size() && log.odometry[o].time_s <= log.scans[s].scan.time_s);
    if (odometry_first) {
      const CarmenOdometry& odometry = log.odometry[o++];
      out += "ODOM";
      for (double v : {odometry.X_OR.x, odometry.X_OR.y, odometry.X_OR.theta, odometry.tv_mps,
                       odometry.rv_radps, odometry.accel_mps2, odometry.time_s}) {
        out += ' ';
        Append(out, v);
      }
      out += " asl ";
      Append(out, odometry.time_s);
      out += '\n';
    } else {
      const CarmenScan& scan = log.scans[s++];
      out += "FLASER " + std::to_string(scan.scan.ranges_m.size());
      for (float r : scan.scan.ranges_m) {
        out += ' ';
        Append(out, r);
      }
      for (double v : {scan.X_WL.x, scan.X_WL.y, scan.X_WL.theta, scan.X_OR.x, scan.X_OR.y,
                       scan.X_OR.theta, scan.scan.time_s}) {
        out += ' ';
        Append(out, v);
      }
      out += " " + (scan.hostname.empty() ? std::string("asl") : scan.hostname) + " ";
      Append(out, scan.logger_time_s);
      out += '\n';
    }
  }
  return out;
}

void WriteCarmenLog(const std::filesystem::path& path, const CarmenLog& log) {
  WriteFileAtomically(path, FormatCarmenLog(log));
}

}  // namespace asl::mapping
