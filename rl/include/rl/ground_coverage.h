#pragma once

#include <set>
#include <utility>

/// @file
/// How much ground a robot covered in an episode: what `asl eval` reports per episode, and
/// what the optional new-ground shaping of the exploration env pays for. Torch- and sim-free.

namespace asl::rl {

/// The side of the squares GroundCoverage counts by default (m): about the robot's
/// diameter (0.35 m), rounded up.
inline constexpr double kVisitCell_m = 0.5;

/// The ground a robot covered: the squares of side `cell_m` its centre passed through. Counts
/// each square once, however often it was revisited.
class GroundCoverage {
 public:
  explicit GroundCoverage(double cell_m = kVisitCell_m);
  /// Adds one position (m); non-finite positions are ignored.
  /// Returns true when it is in a square not covered before.
  bool Add(double x_m, double y_m);
  void Clear() { cells_.clear(); }
  double area_m2() const;

 private:
  double cell_m_;
  std::set<std::pair<long long, long long>> cells_;
};

}  // namespace asl::rl
