#pragma once
// The timed manipulation plan (DESIGN.md "motion"; docs/timing.md): a continuous function
// time -> whole-scene configuration, built from a ManipulationPlan, and its sampling at a
// frame rate into a Motion.
//
// Per segment, every moving arm shares one clock. The scene moves along the segment's
// waypoint polyline exactly (every mechanism's q linear between waypoints, as the planner
// validated it; no corner blends), with one progress variable per segment:
//  - human-only segments: minimum-jerk progress (REFERENCE §3) in a metric of hand travel
//    (plus a small weight on joint travel), so the hand's speed is the minimum-jerk bell;
//    the duration from Fitts' law on the hand's travel and the target object's width;
//  - segments where a robot moves: time-optimal rest-to-rest trapezoids per polyline piece
//    under the trees' joint velocity/acceleration limits (trapezoid_profile.hpp), stretched
//    uniformly when a human moving in the same segment needs longer (slower stays within
//    the limits).
// Fingers move on their own short clock: they close after the hand has arrived (grasp at the
// segment's end), open before the arm leaves (after a release), else change during the first
// part of the move. A held object is placed at every instant by its first holder's forward
// kinematics and the grasp it had at the segment's start, so it never slides in the hand.
// Every segment starts and ends at rest: positions and velocities are continuous, and the
// velocity is zero at every grasp and release. Staggered joint timing (settings.stagger_s > 0)
// leaves the validated polyline; such a motion must be re-validated for collisions.
//
// Ownership: owns a copy of the plan; borrows the trees (they must outlive it).
// Threading: immutable after construction; const methods may be called concurrently.

#include <Eigen/Geometry>
#include <vector>

#include "planner/kinematics/kinematic_tree.hpp"
#include "planner/manipulation/plan.hpp"
#include "planner/manipulation/problem.hpp"
#include "planner/motion/motion.hpp"
#include "planner/motion/timing_settings.hpp"

namespace intent::planner {

// Forward kinematics of one mechanism of the plan: its tree and its placement in the world.
struct MechanismKinematics {
  const KinematicTree* tree = nullptr;                                // borrowed
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();  // root placement
};

// The kinematics of every actor of a problem, in ManipulationPlan::mechanisms order.
std::vector<MechanismKinematics> kinematicsOf(const ManipulationProblem& problem);

// Fitts target widths of a problem's objects: the smallest extent of each object's bounding
// box in its own frame [m].
std::vector<double> objectWidths(const ManipulationProblem& problem);

class TimedPlan {
 public:
  // Times `plan` (see the file comment). Throws std::invalid_argument when the kinematics
  // or the waypoints do not match the plan's mechanisms and objects.
  TimedPlan(const ManipulationPlan& plan, std::vector<MechanismKinematics> kinematics,
            const TimingSettings& settings);

  // End of the last segment [s].
  double duration() const { return duration_s_; }
  // The whole-scene configuration at time t (clamped to [0, duration()]).
  PlanWaypoint at(double t) const;
  // The segments on the clock.
  const std::vector<TimedSegment>& segments() const { return timed_segments_; }
  // Grasps and releases on the clock (frames for `fps`).
  std::vector<TimedEvent> events(double fps) const;
  // Samples at t = (f - 1) / fps for frames f = 1 .. ceil(duration * fps) + 1 (the last
  // frame at or after the end shows the final configuration).
  Motion sample(double fps) const;

 private:
  // When one arm's fingers change within a segment (times from the segment's start).
  struct FingerSchedule {
    int mechanism = -1, arm = -1;
    double start_s = 0, duration_s = 0;
  };
  // A held object: placed by this holder's effector.
  struct HeldObject {
    int object = -1, mechanism = -1, arm = -1;
    Eigen::Isometry3d effector_from_object = Eigen::Isometry3d::Identity();
  };
  // Everything needed to evaluate one segment.
  struct SegmentTiming {
    double start_s = 0, pre_s = 0, move_s = 0, post_s = 0;
    bool trapezoids = false;            // robot mode (else minimum jerk in the metric)
    std::vector<double> table_u;        // minimum jerk: polyline parameter ...
    std::vector<double> table_metric;   // ... and the cumulative metric there
    std::vector<double> piece_start_s;  // robot mode: unscaled start of each piece
    std::vector<double> piece_duration_s;
    std::vector<double> piece_rate, piece_rate_change, piece_accelerate_s;
    double time_scale = 1;  // robot mode: move_s / sum of piece durations
    std::vector<FingerSchedule> fingers;
    // Fingers on the path: the planner gave the fingers waypoints of their own (pieces in which
    // only fingers move: a hand opening before it backs away, closing after its approach). The
    // `lead` leading such pieces are timed in pre_s, the `trail` trailing ones in post_s, and
    // the fingers follow the polyline everywhere (no FingerSchedule).
    bool fingers_on_path = false;
    int lead = 0, trail = 0;
    std::vector<HeldObject> held;
    std::vector<int> staggered_mechanisms;  // human mechanisms whose arms stagger
  };

  void timeSegment(int index, const TimingSettings& settings, SegmentTiming& timing) const;
  // Polyline parameter u in [0, pieces] at time t into the move phase.
  double progressAt(const SegmentTiming& timing, int segment, double move_t) const;
  // The segment's polyline at parameter u (arm and object values, fingers as the path has them).
  PlanWaypoint onPolyline(int segment, double u) const;
  Eigen::Isometry3d effectorPose(int mechanism, int arm, const Eigen::VectorXd& q) const;

  ManipulationPlan plan_;
  std::vector<MechanismKinematics> kinematics_;
  std::vector<SegmentTiming> timing_;
  std::vector<TimedSegment> timed_segments_;
  std::vector<std::vector<bool>> finger_variable_;  // per mechanism, per variable
  double stagger_s_ = 0;
  double duration_s_ = 0;
};

// Times a plan and samples it at settings.fps (TimedPlan(...).sample(settings.fps)).
Motion timePlan(const ManipulationPlan& plan, const std::vector<MechanismKinematics>& kinematics,
                const TimingSettings& settings);

// Same, with the kinematics and the objects' Fitts widths taken from the problem (widths the
// settings already give win).
Motion timePlan(const ManipulationPlan& plan, const ManipulationProblem& problem,
                TimingSettings settings);

}  // namespace intent::planner
