#pragma once
// The manipulation planner (Koga et al. 1994 §3.2; DESIGN.md "The paper's algorithm";
// docs/manipulation.md): for every task in order,
//  1. the feasible grasp assignments at the object's pose (grasp_assignments.hpp);
//  2. the object path with assignment lists, the modified RPP (object_path_search.hpp), lifted
//     off its support first and lowered onto it last;
//  3. the path cut at the list resets into layers; one assignment per layer chosen depth-first,
//     with transit paths planned lazily (RRT-Connect, shortcut-smoothed, re-validated): from the
//     current configuration to the first grasp, between layers a regrasp sequence found
//     breadth-first over single-arm changes (at least one arm always holding, no two arms on
//     one grasp effector), and at the end the release; a failed transit marks that edge and the
//     search goes on; every transfer piece passes the MotionValidator with the object held;
//  4. the world carried over to the next task.

#include <cstdint>

#include "planner/collision/motion_validator.hpp"
#include "planner/manipulation/object_path_search.hpp"
#include "planner/manipulation/plan.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::planner {

// Settings of planManipulation, each with its unit and default.
struct ManipulationSettings {
  std::uint64_t seed = 1;          // one seed for the whole run: same seed, same plan
  double time_limit_s = 30.0;      // wall-clock budget for all tasks together (s)
  ObjectPathSettings object_path;  // grid step (m), IK-continuity threshold (rad), sliding, RPP K/T
  // Object-path searches per task (successive seeds); the layer search takes the paths with the
  // fewest list resets (regrasp points) first. All of them run (only the time limit stops them),
  // so that the plan does not depend on the machine's speed.
  int object_path_attempts = 4;
  double lift_m = 0.03;            // lift off / lower onto a support, straight up/down (m)
  double pick_up_height_m = 0.15;  // `pick up`: how high above its support the object ends (m)
  int regrasp_depth = 4;           // most single-arm changes in one regrasp sequence
  int regrasp_options_per_arm = 12;     // intermediate grasps considered per arm in a regrasp
  // Breadth-first searches per regrasp: each failed transit marks its change and searches
  // again. A regrasp whose first few sequences all need an impossible transit (two hands
  // interlocked on the object) rarely has a later one, and the layer has other assignments.
  int regrasp_attempts = 3;
  int layer_candidates = 24;            // assignments tried per layer in the depth-first search
  // RRT-Connect per transit: an iteration cap, so that the same seed gives the same plan on a
  // loaded machine, and a wall-clock cap (s) behind it.
  std::int64_t transit_iterations = 120;
  // The same for the last-resort transit in an arm's arm and finger joints together (26 for a
  // human arm; an iteration there took about 25 ms on glasses_on_head, against under 1 ms in 7).
  std::int64_t joint_transit_iterations = 60;
  double transit_time_s = 10.0;
  // Random shortcuts per smoothed transit (each re-checks a whole motion at 1 mm: 60 took
  // glasses_on_head's transits from 3.6 s to 6.5 s).
  int smoothing_shortcuts = 20;
  // Transfers get extra waypoints until interpolating the joints linearly keeps every point of
  // a held object within this of its grasp (m); the plan validator allows 0.5 mm.
  double max_grasp_drift_m = 2e-4;
  MotionValidatorSettings validator;    // resolution of every motion check (m)
  SwivelTracking swivel;                // how the chair follows the object
};

// Plans every task of `problem` in order. On failure plan.status says which task and which
// stage failed: no feasible initial grasp, object path, layer N, transit to assignment A,
// regrasp between layers N and N+1, release, the goal itself. Never throws for an unsolvable
// problem; throws std::invalid_argument for a malformed one.
ManipulationPlan planManipulation(const ManipulationProblem& problem,
                                  const ManipulationSettings& settings = {});

}  // namespace intent::planner
