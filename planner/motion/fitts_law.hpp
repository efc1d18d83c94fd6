#pragma once
// Fitts' law (Fitts 1954; Shannon form, MacKenzie 1992; REFERENCE §3): the movement time of
// a reach of amplitude D to a target of width W is MT = a + b log2(D / W + 1).

namespace intent::planner {

// Index of difficulty log2(D / W + 1) [bits]; 0 for D <= 0. Throws std::invalid_argument
// for W <= 0.
double fittsIndexOfDifficulty(double distance_m, double width_m);
// a + b * index of difficulty [s].
double fittsMovementTime(double distance_m, double width_m, double intercept_s,
                         double slope_s_per_bit);

}  // namespace intent::planner
