#include "planner/motion/fitts_law.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace intent::planner {

double fittsIndexOfDifficulty(double distance_m, double width_m) {
  if (!(width_m > 0))
    throw std::invalid_argument("Fitts target width must be > 0 m, got " + std::to_string(width_m));
  if (distance_m <= 0) return 0;
  return std::log2(distance_m / width_m + 1.0);
}

double fittsMovementTime(double distance_m, double width_m, double intercept_s,
                         double slope_s_per_bit) {
  return intercept_s + slope_s_per_bit * fittsIndexOfDifficulty(distance_m, width_m);
}

}  // namespace intent::planner
