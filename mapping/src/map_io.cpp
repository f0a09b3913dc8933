#include "mapping/map_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include <png.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::mapping {

TrinaryMap ToTrinaryMap(const MapSnapshot& snapshot, const TrinaryOptions& options) {
  TrinaryMap map;
  map.width = snapshot.width;
  map.height = snapshot.height;
  map.resolution_m = snapshot.resolution_m;
  map.origin = {snapshot.origin_m.x(), snapshot.origin_m.y(), 0.0};
  map.cells.resize(snapshot.occupancy.size());
  for (size_t i = 0; i < snapshot.occupancy.size(); ++i) {
    const float p = snapshot.occupancy[i];
    map.cells[i] =
        p < 0.0f ? int8_t(-1) : (p >= options.occupied_fraction ? int8_t(100) : int8_t(0));
  }
  return map;
}

namespace {

std::string Number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::filesystem::path WithExtension(const std::filesystem::path& stem, const char* extension) {
  return std::filesystem::path(stem.string() + extension);
}

}  // namespace

void WritePgmYaml(const TrinaryMap& map, const std::filesystem::path& stem) {
  const std::filesystem::path pgm = WithExtension(stem, ".pgm");
  std::string image = "P5\n# CREATOR: asl (Active SLAM Studio) " + Number(map.resolution_m) +
                      " m/pix\n" + std::to_string(map.width) + " " + std::to_string(map.height) +
                      "\n255\n";
  const size_t header = image.size();
  image.resize(header + size_t(map.width) * map.height);
  // PGM rows run from the top (highest y) down
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const int8_t cell = map.cells[size_t(map.height - 1 - row) * map.width + col];
      image[header + size_t(row) * map.width + col] = char(cell < 0 ? 205 : (cell >= 50 ? 0 : 254));
    }
  }
  WriteFileAtomically(pgm, image);
  const std::string yaml =
      "image: " + pgm.filename().string() + "\nresolution: " + Number(map.resolution_m) +
      "\norigin: [" + Number(map.origin.x) + ", " + Number(map.origin.y) + ", " +
      Number(map.origin.theta) + "]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  WriteFileAtomically(WithExtension(stem, ".yaml"), yaml);
}

namespace {

std::string Trim(const std::string& text) {
  const size_t a = text.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = text.find_last_not_of(" \t\r");
  return text.substr(a, b - a + 1);
}

double ParseNumber(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  ThrowUnless(!text.empty() && end == text.c_str() + text.size() && std::isfinite(value),
              where + ": expected a number, got '" + text + "'");
  return value;
}

}  // namespace

TrinaryMap ReadPgmYaml(const std::filesystem::path& yaml_path) {
  const std::string yaml = ReadFile(yaml_path);
  const std::string source = yaml_path.string();
  std::string image_name;
  double resolution = 0.0, occupied_thresh = 0.65, free_thresh = 0.196;
  bool negate = false, have_resolution = false, have_origin = false;
  Pose2 origin;
  std::istringstream lines(yaml);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (Trim(line).empty()) continue;
    const size_t colon = line.find(':');
    const std::string where = source + ":" + std::to_string(number);
    ThrowUnless(colon != std::string::npos, where + ": expected 'key: value', got '" + line + "'");
    const std::string key = Trim(line.substr(0, colon));
    const std::string value = Trim(line.substr(colon + 1));
    if (key == "image") {
      image_name = value;
    } else if (key == "resolution") {
      resolution = ParseNumber(value, where + ": resolution");
      ThrowUnless(resolution > 0, where + ": resolution must be > 0 m/pixel");
      have_resolution = true;
    } else if (key == "origin") {
      ThrowUnless(value.size() >= 2 && value.front() == '[' && value.back() == ']',
                  where + ": origin must be [x, y, yaw]");
      std::vector<double> numbers;
      std::istringstream parts(value.substr(1, value.size() - 2));
      std::string part;
      while (std::getline(parts, part, ','))
        numbers.push_back(ParseNumber(Trim(part), where + ": origin"));
      ThrowUnless(numbers.size() == 3, where + ": origin must have 3 numbers [x, y, yaw]");
      origin = {numbers[0], numbers[1], numbers[2]};
      have_origin = true;
    } else if (key == "negate") {
      negate = ParseNumber(value, where + ": negate") != 0.0;
    } else if (key == "occupied_thresh") {
      occupied_thresh = ParseNumber(value, where + ": occupied_thresh");
    } else if (key == "free_thresh") {
      free_thresh = ParseNumber(value, where + ": free_thresh");
    } else if (key == "mode") {
      ThrowUnless(value == "trinary",
                  where + ": only mode trinary is supported, got '" + value + "'");
    } else {
      throw InputError(where + ": unknown key '" + key +
                       "' (known: image, resolution, origin, negate, occupied_thresh, "
                       "free_thresh, mode)");
    }
  }
  ThrowUnless(!image_name.empty(), source + ": missing key 'image'");
  ThrowUnless(have_resolution, source + ": missing key 'resolution'");
  ThrowUnless(have_origin, source + ": missing key 'origin'");

  std::filesystem::path pgm_path = image_name;
  if (pgm_path.is_relative()) pgm_path = yaml_path.parent_path() / pgm_path;
  const std::string pgm = ReadFile(pgm_path);
  const std::string pgm_source = pgm_path.string();
  // header: P5, width, height, maxval, each separated by whitespace; '#' starts a comment
  size_t pos = 0;
  auto next_token = [&]() {
    while (pos < pgm.size()) {
      if (pgm[pos] == '#') {
        while (pos < pgm.size() && pgm[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(pgm[pos]))) {
        ++pos;
      } else {
        break;
      }
    }
    const size_t start = pos;
    while (pos < pgm.size() && !std::isspace(static_cast<unsigned char>(pgm[pos]))) ++pos;
    return pgm.substr(start, pos - start);
  };
  ThrowUnless(next_token() == "P5", pgm_source + ": not a binary PGM (expected magic P5)");
  const std::string w = next_token(), h = next_token(), maxval = next_token();
  TrinaryMap map;
  const double width = ParseNumber(w, pgm_source + ": width");
  const double height = ParseNumber(h, pgm_source + ": height");
  // checked before the conversion to int, which is undefined for out-of-range values
  ThrowUnless(width >= 1 && height >= 1 && width <= 1e6 && height <= 1e6 &&
                  width == std::floor(width) && height == std::floor(height),
              pgm_source + ": width and height must be whole numbers in [1, 1000000], got " + w +
                  " x " + h);
  map.width = int(width);
  map.height = int(height);
  ThrowUnless(maxval == "255", pgm_source + ": maxval must be 255, got '" + maxval + "'");
  ++pos;  // the single whitespace after maxval
  const size_t pixels = size_t(map.width) * map.height;
  ThrowUnless(pgm.size() >= pos + pixels, pgm_source +
                                              ": truncated: " + std::to_string(pgm.size() - pos) +
                                              " pixel bytes for " + std::to_string(map.width) +
                                              "x" + std::to_string(map.height));
  map.resolution_m = resolution;
  map.origin = origin;
  map.cells.resize(pixels);
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const double v = static_cast<unsigned char>(pgm[pos + size_t(row) * map.width + col]);
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      map.cells[size_t(map.height - 1 - row) * map.width + col] =
          p > occupied_thresh ? int8_t(100) : (p < free_thresh ? int8_t(0) : int8_t(-1));
    }
  }
  return map;
}

namespace {

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void DrawPath(std::vector<unsigned char>& rgb, const TrinaryMap& map,
              const std::vector<Pose2>& path, const unsigned char color[3]) {
  auto plot = [&](int col, int row) {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        const int c = col + dx, r = row + dy;
        if (c < 0 || r < 0 || c >= map.width || r >= map.height) continue;
        unsigned char* p = &rgb[(size_t(r) * map.width + c) * 3];
        p[0] = color[0];
        p[1] = color[1];
        p[2] = color[2];
      }
    }
  };
  auto to_pixel = [&](const Pose2& pose) {
    const double col = (pose.x - map.origin.x) / map.resolution_m;
    const double row = map.height - 1 - (pose.y - map.origin.y) / map.resolution_m;
    return std::pair<double, double>(col, row);
  };
  for (size_t i = 1; i < path.size(); ++i) {
    const auto [c0, r0] = to_pixel(path[i - 1]);
    const auto [c1, r1] = to_pixel(path[i]);
    const int steps = std::max(1, int(std::ceil(std::max(std::abs(c1 - c0), std::abs(r1 - r0)))));
    for (int k = 0; k <= steps; ++k) {
      const double t = double(k) / steps;
      plot(int(std::lround(c0 + t * (c1 - c0))), int(std::lround(r0 + t * (r1 - r0))));
    }
  }
}

}  // namespace

void WriteMapPng(const TrinaryMap& map, const std::vector<Pose2>& trajectory,
                 const std::filesystem::path& path, const std::vector<Pose2>& reference) {
  ThrowUnless(map.width > 0 && map.height > 0, path.string() + ": the map is empty");
  std::vector<unsigned char> rgb(size_t(map.width) * map.height * 3);
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const int8_t cell = map.cells[size_t(map.height - 1 - row) * map.width + col];
      const unsigned char v = cell < 0 ? 205 : (cell >= 50 ? 0 : 254);
      std::fill_n(&rgb[(size_t(row) * map.width + col) * 3], 3, v);
    }
  }
  const unsigned char blue[3] = {40, 90, 230}, red[3] = {220, 30, 30};
  if (!reference.empty()) DrawPath(rgb, map, reference, blue);
  DrawPath(rgb, map, trajectory, red);

  std::string encoded;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  ThrowUnless(png != nullptr && info != nullptr, path.string() + ": libpng could not start");
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw InputError(path.string() + ": libpng failed to encode the map");
  }
  png_set_write_fn(png, &encoded, &AppendToString, nullptr);
  png_set_IHDR(png, info, png_uint_32(map.width), png_uint_32(map.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_write_info(png, info);
  for (int row = 0; row < map.height; ++row) {
    png_write_row(png, &rgb[size_t(row) * map.width * 3]);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  WriteFileAtomically(path, encoded);
}

void WriteTrajectoryCsv(const std::vector<Pose2>& trajectory, const std::vector<double>& times_s,
                        const std::filesystem::path& path) {
  std::string csv = "index,time_s,x_m,y_m,theta_rad\n";
  for (size_t i = 0; i < trajectory.size(); ++i) {
    csv += std::to_string(i) + "," + (i < times_s.size() ? Number(times_s[i]) : "") + "," +
           Number(trajectory[i].x) + "," + Number(trajectory[i].y) + "," +
           Number(trajectory[i].theta) + "\n";
  }
  WriteFileAtomically(path, csv);
}

}  // namespace asl::mapping
