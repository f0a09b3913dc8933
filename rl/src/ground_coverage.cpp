#include "rl/ground_coverage.h"

#include <cmath>

#include "common/error.h"

namespace asl::rl {

GroundCoverage::GroundCoverage(double cell_m) : cell_m_(cell_m) {
  ThrowUnless(cell_m > 0.0, "GroundCoverage: the cell size must be > 0 m");
}

bool GroundCoverage::Add(double x_m, double y_m) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return false;
  return cells_
      .emplace(static_cast<long long>(std::floor(x_m / cell_m_)),
               static_cast<long long>(std::floor(y_m / cell_m_)))
      .second;
}

double GroundCoverage::area_m2() const {
  return static_cast<double>(cells_.size()) * cell_m_ * cell_m_;
}

}  // namespace asl::rl
