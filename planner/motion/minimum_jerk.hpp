#pragma once
// The minimum-jerk profile (Flash & Hogan 1985; REFERENCE §3): the normalised progress
// s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 for tau = t / T in [0, 1], and its derivatives.
// Rest to rest: s(0) = 0, s(1) = 1, zero velocity and acceleration at both ends.

namespace intent::planner {

// s(tau), clamped: 0 for tau <= 0, 1 for tau >= 1.
double minimumJerk(double tau);
// ds/dtau (zero outside [0, 1]); its peak is 1.875 at tau = 0.5.
double minimumJerkVelocity(double tau);
// d2s/dtau2 (zero outside [0, 1]); its peak is 10 / sqrt(3) at tau = 0.2113.
double minimumJerkAcceleration(double tau);

// Shortest T for a minimum-jerk move of `distance` under a speed and an acceleration bound:
// max(1.875 distance / max_velocity, sqrt(5.7735 distance / max_acceleration)).
double minimumJerkDuration(double distance, double max_velocity, double max_acceleration);

}  // namespace intent::planner
