#pragma once
// The object path with grasp-assignment lists: the paper's modified RPP (Koga et al. 1994 §3.2;
// Barraquand & Latombe 1991; REFERENCE §4). A search of its own over a lattice on the object's
// 6-D C-space (position steps of one workspace cell, rotation-vector steps of cell / r_max),
// guided by NF2 potentials of three control points (the potential of ObjectRpp). Every node of
// the path carries its list of feasible grasp assignments:
// - before a configuration is inserted, the previous node's list is pruned to the assignments
//   still feasible there (IK first, then collision, cached per lattice cell) whose arms move
//   continuously: no joint of a grasping arm moves more than `continuity_rad` between the two
//   nodes (each arm follows the IK answer nearest its previous posture), and the carry between
//   the two passes the transfer's own test (densifyCarry, carry_continuity.hpp: IK postures
//   bisected in until linear joint interpolation holds the grasp within max_grasp_drift_m);
// - sliding (optional): neighbouring grasps of a surviving entry - same family and effectors,
//   every effector pose within slide_distance_m and slide_angle_rad - are added;
// - when the list would vanish at every lower successor of a down motion, the current node's
//   list is reset to every assignment feasible there that other arms can take while an arriving
//   one still holds (both posed at once, clear): a regrasp point;
// - random walks only take steps whose pruned list is non-empty; backtracking truncates the
//   path, which restores the lists of the nodes it keeps (they are stored per node).
// The object is checked against the static obstacles and the idle arms at rest (the swivel
// tracking the object); the swivel may not jump more than continuity_rad between nodes.
// A turn of more than max_turn_rad goes through intermediate targets (equal turns about the
// start -> goal axis, each moved to the nearest clear, graspable lattice position): the control
// points' potentials alone have a deep minimum with the object's centre at the goal and the
// object unturned. Each target is one RPP (its own potentials; backtracks stay after it).

#include <cstdint>
#include <vector>

#include "planner/manipulation/grasp_assignments.hpp"
#include "planner/search/termination.hpp"

namespace intent::planner {

// Parameters of the object-path search (units on every field).
struct ObjectPathSettings {
  double cell_m = 0.02;              // workspace cell and position lattice step (m)
  double rotation_step_rad = 0.0;    // orientation step (rad); 0: cell_m / object radius
  double arbitration_epsilon = 0.1;  // eps of U = min_i V_i + eps max_i V_i
  double continuity_rad = 0.2;       // IK continuity: max joint change between neighbours (rad)
  // An edge is accepted only where the transfer along it passes the carry-continuity test
  // (carry_continuity.hpp) with this grasp drift (m); the planner sets its own.
  double max_grasp_drift_m = 2e-4;
  double slide_distance_m = 0.0;    // sliding neighbour distance (m); 0: no sliding
  double slide_angle_rad = 0.35;    // sliding neighbour angle (rad)
  int escape_attempts = 20;         // K: failed escapes before a backtrack
  int max_random_walk_steps = 60;   // T_max: a walk lasts uniform 1..T_max steps
  int backtrack_limit = 3;          // backtracks before failure (paper: 3)
  double workspace_margin_m = 0.3;  // the lattice box: start and goal positions +- this (m)
  bool reset_lists = true;          // allow regrasp points (false: the list may only shrink)
  // At a regrasp point keep only the assignments that some arriving assignment can hand over to
  // (other arms, both holding at once clear of collision); false: every feasible one.
  bool reset_needs_joint_hold = true;
  // A turn from start to goal larger than this (rad) is searched through intermediate targets,
  // equal turns of at most this each (0: never); a near half turn is tried both ways round.
  double max_turn_rad = 1.0471975511965976;  // 60 degrees
};

// One entry of a node's list: an assignment posed at the node, and where it came from.
struct PathEntry {
  PosedAssignment posed;  // the assignment and its posture here
  int parent = -1;        // index into the previous node's `list`; -1 at a layer's first node
  bool slid = false;      // added by sliding from its parent's grasp
};

// One configuration of the object path.
struct PathNode {
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // object pose
  std::vector<PathEntry> list;      // feasible assignments here (after a reset: all of them)
  std::vector<PathEntry> arriving;  // at a reset: the list the path arrived with
  bool reset = false;               // a regrasp point
};

// What the search cost.
struct ObjectPathStats {
  std::int64_t iterations = 0;        // moves tried
  std::int64_t collision_checks = 0;  // state collision queries
  std::int64_t ik_calls = 0;          // IK solves
  std::int64_t backtracks = 0;        // RPP backtracks
  int resets = 0;                     // regrasp points on the final path
  double time_s = 0;                  // wall-clock
};

// The outcome: on success nodes.front() is the start and nodes.back() the exact goal.
struct ObjectPathResult {
  Status status;
  std::vector<PathNode> nodes;
  ObjectPathStats stats;
};

// Runs the modified RPP from `start` (with its assignment list `initial`) to `goal`.
// `context` must be a context of scene.world(). Deterministic for a seed and an iteration-limited
// termination condition.
ObjectPathResult searchObjectPath(const GraspAssigner& assigner, CollisionContext& context,
                                  const Eigen::Isometry3d& start,
                                  std::vector<PosedAssignment> initial,
                                  const Eigen::Isometry3d& goal, const ObjectPathSettings& settings,
                                  const TerminationCondition& termination, std::uint64_t seed);

}  // namespace intent::planner
