#pragma once
// How a manipulation plan is timed (docs/timing.md): Fitts' law coefficients for human
// movements, finger closing/opening times, optional staggered joint timing, the frame rate.
// Plain values with units on every field; the defaults are documented in docs/timing.md.

#include <vector>

namespace intent::planner {

// Everything timePlan needs besides the plan and the kinematics.
struct TimingSettings {
  double fps = 24.0;  // samples per second of the Motion (the task script's fps)

  // Fitts' law, Shannon form: MT = a + b log2(D / W + 1) (REFERENCE §3), D = the hand's travel.
  double fitts_intercept_s = 0.05;       // a [s]
  double fitts_slope_s_per_bit = 0.12;   // b [s/bit]
  double default_target_width_m = 0.02;  // W when the object's width is not known [m]
  std::vector<double> object_width_m;    // W per plan object (<= 0 or missing: the default) [m]
  double min_human_duration_s = 0.2;     // shortest human arm movement [s]

  // Fingers close on the object after the hand has arrived (open) and open after a release
  // before the arm leaves; other finger changes run during the first part of the move.
  double finger_close_s = 0.3;  // [s]
  double finger_open_s = 0.25;  // [s]

  // Staggered joint timing (Hollerbach & Atkeson 1987): joint j of an n-joint human arm starts
  // j/(n-1) * stagger_s later than the shoulder and all finish by the segment's end. 0 = off
  // (every joint in step, the motion stays on the planner's validated polyline).
  double stagger_s = 0.0;  // [s]

  // Progress metric along a human path: hand travel plus this weight times joint travel, so
  // the progress still advances where the hand barely moves (e.g. a wrist turn) [m/rad].
  double joint_metric_m_per_rad = 0.002;
};

}  // namespace intent::planner
