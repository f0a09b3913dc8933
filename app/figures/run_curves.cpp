#include "app/figures/run_curves.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"

namespace asl::figures {
namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<double> CsvTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw InputError(path + ": no column '" + name + "' (it has: " + Joined(header) +
                     "); pass a file written by this project's asl train / asl explore");
  }
  const size_t index = static_cast<size_t>(it - header.begin());
  std::vector<double> values;
  values.reserve(rows.size());
  for (const std::vector<double>& row : rows) values.push_back(row[index]);
  return values;
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the file (check the path)");
  CsvTable table;
  table.path = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    throw InputError(path + ": empty file, expected a header line of column names");
  }
  if (line.back() == '\r') line.pop_back();
  table.header = SplitCommas(line);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCommas(line);
    if (fields.size() != table.header.size()) {
      throw InputError(path + ":" + std::to_string(line_number) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(table.header.size()) +
                       " (a truncated line? the last line of a killed run is dropped on resume)");
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      double value = 0;
      const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), value);
      if (error != std::errc() || end != f.data() + f.size()) {
        // "nan" is a valid entry (e.g. a mean over no episodes)
        if (f == "nan" || f == "-nan") {
          value = std::numeric_limits<double>::quiet_NaN();
        } else {
          throw InputError(path + ":" + std::to_string(line_number) + ": column '" +
                           table.header[i] + "' is '" + f + "', not a number");
        }
      }
      row.push_back(value);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

EpisodeQuantity ParseEpisodeQuantity(const std::string& name) {
  if (name == "return") return EpisodeQuantity::kReturn;
  if (name == "avg_reward") return EpisodeQuantity::kAverageReward;
  if (name == "collision") return EpisodeQuantity::kCollisionRate;
  if (name == "length") return EpisodeQuantity::kLength;
  if (name == "mean_v") return EpisodeQuantity::kMeanSpeed;
  throw InputError("--y " + name + ": unknown quantity; use return, avg_reward, collision, " +
                   "length or mean_v");
}

EpisodeAxis ParseEpisodeAxis(const std::string& name) {
  if (name == "env_steps") return EpisodeAxis::kEnvSteps;
  if (name == "episode") return EpisodeAxis::kEpisode;
  throw InputError("--x " + name + ": unknown axis; use env_steps or episode");
}

Curve EpisodeCurve(const CsvTable& episodes, EpisodeQuantity quantity, EpisodeAxis axis,
                   int window) {
  if (window < 1) throw InputError("--window must be >= 1 episodes");
  std::vector<double> value;
  switch (quantity) {
    case EpisodeQuantity::kReturn:
      value = episodes.Column("return");
      break;
    case EpisodeQuantity::kAverageReward: {
      value = episodes.Column("return");
      const std::vector<double> length = episodes.Column("length");
      for (size_t i = 0; i < value.size(); ++i) value[i] /= std::max(length[i], 1.0);
      break;
    }
    case EpisodeQuantity::kCollisionRate:
      value = episodes.Column("collision");
      break;
    case EpisodeQuantity::kLength:
      value = episodes.Column("length");
      break;
    case EpisodeQuantity::kMeanSpeed:
      value = episodes.Column("mean_v_mps");
      break;
  }
  const std::vector<double> x =
      axis == EpisodeAxis::kEnvSteps ? episodes.Column("env_steps") : episodes.Column("episode");
  Curve curve;
  for (size_t i = 0; i < value.size(); ++i) {
    // summed afresh per point (not a running sum) so that no rounding accumulates
    const size_t first = i + 1 >= static_cast<size_t>(window) ? i + 1 - window : 0;
    double sum = 0;
    for (size_t j = first; j <= i; ++j) sum += value[j];
    curve.x.push_back(x[i]);
    curve.y.push_back(sum / static_cast<double>(i + 1 - first));
  }
  return curve;
}

double FirstReach(const Curve& curve, double level) {
  for (size_t i = 0; i < curve.y.size(); ++i) {
    if (curve.y[i] >= level) return curve.x[i];
  }
  return -1;
}

}  // namespace asl::figures
