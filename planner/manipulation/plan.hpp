#pragma once
// The manipulation plan (Koga et al. 1994 §3; DESIGN.md "The paper's algorithm"): the
// geometric answer of the manipulation planner, before timing. A plan is a sequence of
// segments - transit (arms move, the object rests or stays held), transfer (the object moves
// with the arms that hold it), regrasp (one arm changes grasp while another holds), hand-over
// (a second actor takes the object, then the giver lets go) - each a path of whole-scene
// configurations. Consumers: planner/motion (timing), app (plan.json, binding), the plan
// validator in tests/. Plain values; no trees are owned here (the world they refer to is the
// one the plan was made for).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/common/status.hpp"

namespace intent::planner {

// What happens in a segment.
enum class SegmentKind { kTransit, kTransfer, kRegrasp, kHandOver };

// Short stable name ("transit", "transfer", "regrasp", "hand_over"), as plan.json spells it.
const char* toString(SegmentKind kind);

// Whether a mechanism moves like a person (minimum jerk, Fitts) or a robot (limit-bounded).
enum class MechanismKind { kHuman, kRobot };

// One arm of a mechanism: the variables that move it, its fingers and its effector.
struct PlanArm {
  std::string name;                   // "human.left", "human.right", "robot"
  std::string effector;               // "left_hand", "right_hand", "gripper" (grasp files' names)
  std::vector<int> arm_variables;     // indices into the mechanism's q (shoulder .. wrist, or 6R)
  std::vector<int> finger_variables;  // indices into q of the hand's / gripper's finger joints
  int effector_link = -1;             // link of the effector frame in the mechanism's tree
};

// A kinematic mechanism of the scene (one per actor): a human body (swivel, two arms, two
// hands) or a robot (arm and gripper).
struct PlanMechanism {
  std::string name;  // the actor's name in the task script
  MechanismKind kind = MechanismKind::kHuman;
  std::vector<std::string> variable_names;  // one per entry of q (joint names of the tree)
  std::vector<PlanArm> arms;                // its arms
  int swivel_variable = -1;                 // chair rotation variable, -1 when none
};

// One configuration of the whole scene.
struct PlanWaypoint {
  std::vector<Eigen::VectorXd> mechanism_q;          // per PlanMechanism, its full q
  std::vector<Eigen::Isometry3d> world_from_object;  // per object of ManipulationPlan::objects
};

// Which arm holds with which effector of which grasp.
struct ArmGrasp {
  int mechanism = -1;       // index into ManipulationPlan::mechanisms
  int arm = -1;             // index into that mechanism's arms
  int effector_index = -1;  // index into Grasp::effectors
};

// A grasp assignment (§3.2): one grasp and the arms that execute it, one per effector, each
// with the IK branch used (the closed-form 6R solution index; 0 for the human arm).
struct GraspAssignment {
  int grasp_id = -1;             // Grasp::id in the object's set
  std::vector<ArmGrasp> arms;    // one per effector of the grasp, in effector order
  std::vector<int> ik_branches;  // per entry of arms
};

// A grasp or release, for the animator's constraints (Blender "Child Of") and plan.json.
struct PlanEvent {
  enum class Kind { kGrasp, kRelease };
  Kind kind = Kind::kGrasp;
  int segment = -1;   // the segment at whose END the event happens
  int object = -1;    // index into ManipulationPlan::objects
  ArmGrasp arm;       // which arm grasps/releases
  int grasp_id = -1;  // the grasp taken or let go
  // Pose of the object in the effector frame at the event (effector_from_object).
  Eigen::Isometry3d effector_from_object = Eigen::Isometry3d::Identity();
};

// Who holds an object, or what it rests on, during a segment.
struct ObjectHold {
  int object = -1;                // index into ManipulationPlan::objects
  std::vector<ArmGrasp> holders;  // empty: the object rests on `support`
  int grasp_id = -1;              // the grasp the holders use (-1 when resting)
  std::vector<int> grasp_ids;     // per holder, its grasp (differs from grasp_id mid-regrasp)
  std::string support;            // prop it rests on when not held ("" when held)
};

// One segment: a path of whole-scene configurations. Consecutive waypoints are joined by
// straight lines in every mechanism's joint space and by geodesic interpolation of every
// object pose; the planner validated every such piece.
struct PlanSegment {
  SegmentKind kind = SegmentKind::kTransit;
  int task = -1;                      // index of the task (script order) it serves
  std::vector<ArmGrasp> moving_arms;  // arms whose joints change in this segment
  GraspAssignment assignment;         // the assignment held (transfer) or reached for (transit)
  std::vector<ObjectHold> holds;      // per object: held or resting, constant over the segment
  std::vector<PlanWaypoint> path;     // at least 2 waypoints; path[0] = previous segment's last
};

// What planning cost.
struct PlanStats {
  int regrasps = 0;                   // regrasp segments
  double object_path_s = 0;           // modified RPP over the object's C-space
  double layer_search_s = 0;          // depth-first choice of assignments per layer
  double transit_s = 0;               // transit and regrasp path planning
  double total_s = 0;                 // everything
  std::int64_t collision_checks = 0;  // state collision queries
  std::int64_t ik_calls = 0;          // IK solves
  int layers = 0;                     // transfer layers over all tasks
  std::int64_t transit_plans = 0;     // transit paths planned (cache misses)
  std::int64_t pregrasp_fallbacks = 0;  // grasps left or reached without backing away
};

// The whole plan of a shot.
struct ManipulationPlan {
  Status status;                          // success, or the failed stage's message
  std::vector<PlanMechanism> mechanisms;  // every actor
  std::vector<std::string> objects;       // every movable object's name
  std::vector<PlanSegment> segments;      // in time order
  std::vector<PlanEvent> events;          // grasps and releases in time order
  PlanStats stats;                        // costs
  std::uint64_t seed = 1;                 // the seed it was planned with
};

}  // namespace intent::planner
