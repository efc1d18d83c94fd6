#pragma once
// The time-optimal rest-to-rest motion along one straight joint-space line under per-joint
// velocity and acceleration limits: a trapezoidal (bang-coast-bang) progress profile.
// Along q(u) = q0 + u (q1 - q0) the limits bound du/dt by min_i v_i / |dq_i| and d2u/dt2 by
// min_i a_i / |dq_i|, and the fastest profile under two such bounds is the trapezoid. This is
// the time-optimal parameterisation of Kunz & Stilman ("Time-optimal trajectory generation
// for path following with bounded acceleration and velocity", RSS 2012) in the limit of a
// zero blend radius: the path stays exactly on the planner's validated polyline, and the
// motion comes to rest at each corner.

#include <Eigen/Core>

namespace intent::planner {

// A rest-to-rest trapezoidal progress u(t) from 0 to 1. Plain value.
struct TrapezoidProfile {
  double max_rate = 0;         // cruise du/dt [1/s]
  double max_rate_change = 0;  // |d2u/dt2| [1/s^2]
  double accelerate_s = 0;     // duration of the speed-up (and of the slow-down) [s]
  double duration_s = 0;       // whole motion [s]

  // The fastest profile for the line dq under the limits (entries > 0). Zero duration when
  // dq is zero.
  static TrapezoidProfile fastest(const Eigen::VectorXd& dq, const Eigen::VectorXd& max_velocity,
                                  const Eigen::VectorXd& max_acceleration);
  // u at time t (clamped to [0, 1] outside [0, duration_s]).
  double progress(double t) const;
};

}  // namespace intent::planner
