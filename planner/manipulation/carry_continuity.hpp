#pragma once
// The continuity test of a carry (Koga et al. 1994 §3.2, IK continuity), shared by the object-path
// search, which accepts an edge only if it passes, and the planner's transfer, which builds its
// waypoints with it: between two held configurations a and b, IK postures (each the answer
// nearest its predecessor, no joint moving more than continuity_rad) are inserted at the
// interpolated object poses (position linear, rotation slerp) until interpolating the joints
// linearly between neighbours keeps every holding effector within max_grasp_drift_m of its grasp
// at each interval's midpoint. A coarse step with the chair turning (the hand moves on an arc,
// the object on its chord) or an arm whose IK answer switches branch between a and b would
// otherwise let the object slip in the hand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "planner/manipulation/grasp_assignments.hpp"

namespace intent::planner {

// One held configuration: the posture, the object pose and every mechanism's joint values
// (GraspAssigner::configuration of the posture at x).
struct CarryState {
  PosedAssignment posture;
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  std::vector<Eigen::VectorXd> q;
};

// Thresholds of the test (units on every field).
struct CarryContinuity {
  double continuity_rad = 0.2;      // most any joint of a holding arm moves between IK answers
  double max_grasp_drift_m = 2e-4;  // most any object point leaves its grasp between waypoints
  double object_radius_m = 0;       // the object's farthest point from its origin (m)
  int max_depth = 6;                // bisections per interval (at most 2^depth - 1 insertions)
};

// The state of `posture` at x (its configuration computed).
CarryState carryState(const GraspAssigner& assigner, PosedAssignment posture,
                      const Eigen::Isometry3d& x);

// The largest distance (m; rotation counted as object_radius_m x angle) of an object point from
// where the holders of `ref` would put it with the mechanisms at q and the object at x, each
// holder's grip as it is at ref.
double graspDrift(const ManipulationScene& scene, double object_radius_m, const CarryState& ref,
                  const std::vector<Eigen::VectorXd>& q, const Eigen::Isometry3d& x);

// Appends the states inserted between a and b, then b, to `out`; false (out then holds a
// partial sequence) when some midpoint has no continuous posture or max_depth bisections do not
// bring the drift under the bound. ik_calls is incremented per IK solve.
bool densifyCarry(const GraspAssigner& assigner, const CarryContinuity& limits, const CarryState& a,
                  const CarryState& b, std::vector<CarryState>& out,
                  std::int64_t* ik_calls = nullptr);

}  // namespace intent::planner
