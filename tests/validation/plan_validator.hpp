#pragma once
// An independent checker of manipulation plans (issue 10), for the scenario tests. It shares
// nothing with the planner's collision module (no CollisionWorld, CollisionContext, pair
// filter, AllowedContacts or MotionValidator): its own FCL BVHs (fcl::BVHModel<OBBRSS>) built
// from the problem's meshes, its own contact rules and its own resampling. Link poses come
// from planner::KinematicTree::forwardKinematics (the trees the problem states), nothing else
// of the planner is used.
//
// What it checks, for every segment re-sampled so that no body point moves more than
// `max_step_m` between samples (bound: per joint, the distance from its axis to the farthest
// point it moves, from the link offsets and mesh radii; per object, translation + radius x
// rotation angle):
//  - no collision, except an object against the contact links of the arms that hold it in that
//    segment (or grasp it at its end, or released it at the end of the one before: approach
//    and retreat), and against its support while it rests on it;
//  - every object at every instant either resting (on its support, not moving) or rigidly
//    fixed to every holding effector (drift of any object point <= `max_drift_m`), in the pose
//    its grasp prescribes; a regrasp or hand-over segment always has a holder;
//  - holds change between segments only through grasp/release events; paths are continuous;
//  - joint limits at every waypoint (the limit box is convex, so segments between stay inside);
//  - the end state of every task (docs/plan-format.md "Validation").
//
// Threading: a PlanValidator is immutable after construction; validate() is const but uses
// per-call FCL objects, so one validator may serve several threads.

#include <memory>
#include <string>
#include <vector>

#include "planner/manipulation/plan.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::validation {

// Tolerances, with their origin.
struct ValidationSettings {
  double max_step_m = 1e-3;   // resampling: largest displacement of any body point per sample
  double max_drift_m = 5e-4;  // a held object's points may drift this far from its grasp
  // An end pose counts as reached when no object point is farther than this from the goal
  // pose: the resampling resolution (what the checks can resolve at all).
  double goal_tolerance_m = 1e-3;
  double joint_limit_tolerance = 1e-9;  // [rad] or [m]
  int max_reported = 20;                // violations kept in the report (all are counted)
};

// What was found.
struct ValidationReport {
  std::vector<std::string> violations;  // the first max_reported, each naming where and what
  int violation_count = 0;              // all of them
  long samples = 0;                     // configurations checked
  long collision_queries = 0;           // narrow-phase FCL queries
  double max_drift_m = 0;               // largest held-object drift seen
  bool ok() const { return violation_count == 0; }
  // Every violation on its own line (empty when ok).
  std::string summary() const;
};

// Checks plans of one problem. Ownership: copies what it needs of the problem (meshes as FCL
// BVHs, shared trees). Throws std::invalid_argument if the problem is malformed.
class PlanValidator {
 public:
  explicit PlanValidator(const planner::ManipulationProblem& problem,
                         ValidationSettings settings = {});
  ~PlanValidator();
  PlanValidator(const PlanValidator&) = delete;
  PlanValidator& operator=(const PlanValidator&) = delete;

  // Validates a plan of this problem (which must have succeeded).
  ValidationReport validate(const planner::ManipulationPlan& plan) const;

  // Largest body-point displacement bound between two whole-scene configurations (the
  // resampling bound; exposed for tests).
  double displacementBound(const planner::PlanWaypoint& a, const planner::PlanWaypoint& b) const;

  struct Data;  // the FCL bodies and rules (plan_validator.cpp)

 private:
  std::unique_ptr<Data> data_;
};

}  // namespace intent::validation
