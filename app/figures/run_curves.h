#pragma once

#include <string>
#include <vector>

/// @file
/// Reading the curves of a training run (episodes.csv) and of an Active SLAM run
/// (velocities.csv) for the figures of docs/RESULTS.md. No Qt here: the drawing is in
/// figures_main.cpp, through the app's PlotWidget.

namespace asl::figures {

/// A CSV file as named numeric columns.
struct CsvTable {
  std::string path;                       ///< where it was read from (for error messages)
  std::vector<std::string> header;        ///< column names, in file order
  std::vector<std::vector<double>> rows;  ///< one vector per data line, header.size() each

  /// The values of column `name`. @throws asl::InputError naming the file and the columns
  /// it has when there is no such column.
  std::vector<double> Column(const std::string& name) const;
};

/// Reads a CSV file of numbers with a header line. @throws asl::InputError naming the file
/// and the line when it is missing, empty, or a field is not a number.
CsvTable ReadCsv(const std::string& path);

/// What an episode curve shows per episode.
enum class EpisodeQuantity {
  kReturn,         ///< the episode's return
  kAverageReward,  ///< return / length: the average instantaneous reward (paper's Fig. 13)
  kCollisionRate,  ///< 1 for an episode that ended in a collision, else 0
  kLength,         ///< steps in the episode
  kMeanSpeed,      ///< mean linear speed (m/s)
};

/// Parses "return", "avg_reward", "collision", "length", "mean_v".
/// @throws asl::InputError listing the names for any other.
EpisodeQuantity ParseEpisodeQuantity(const std::string& name);

/// The x axis of an episode curve.
enum class EpisodeAxis {
  kEnvSteps,  ///< environment steps at the episode's end (summed over envs)
  kEpisode,   ///< the episode's index
};

/// Parses "env_steps" or "episode". @throws asl::InputError for any other.
EpisodeAxis ParseEpisodeAxis(const std::string& name);

/// (x, y) points of a curve.
struct Curve {
  std::vector<double> x;
  std::vector<double> y;
};

/// The trailing moving average over `window` episodes (fewer at the start) of `quantity`
/// from a run's episodes.csv table, against `axis`. Episodes are taken in file order.
/// @throws asl::InputError when a needed column is missing or `window` < 1.
Curve EpisodeCurve(const CsvTable& episodes, EpisodeQuantity quantity, EpisodeAxis axis,
                   int window);

/// The first x at which `curve` reaches `level` (y ≥ level), or a negative value if never.
double FirstReach(const Curve& curve, double level);

}  // namespace asl::figures
