#pragma once
// The world of one task as the manipulation planner sees it (Koga et al. 1994 §3.1): a
// CollisionWorld with one articulated body per actor (its whole tree: swivel, arms, hands, or a
// robot's arm and gripper), the static props and every object not acted on as obstacles where
// they are, and the acted-on object as the movable body. It also holds what every grasping arm
// needs: its IK solver (the human-arm IK of §4, or the closed-form 6R solver), its contact bodies
// (the links that may touch a held object), its rest (non-obstructive) values and the swivel
// chair's tracking of the object.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/collision/world_state.hpp"
#include "planner/ik/human_arm_ik.hpp"
#include "planner/ik/robot_ik.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::planner {

// Where things are between tasks: the state the tasks of a problem carry over.
struct SceneState {
  std::vector<Eigen::VectorXd> mechanism_q;          // per actor, its full q
  std::vector<Eigen::Isometry3d> world_from_object;  // per object
  std::vector<std::vector<ArmGrasp>> holders;        // per object, the arms holding it
  std::vector<std::vector<int>> holder_grasps;       // per object, per holder, its grasp id
  std::vector<std::string> support;                  // per object, the prop it rests on ("" held)

  // The initial state of a problem: actors at rest, objects at their initial poses.
  static SceneState initial(const ManipulationProblem& problem);
};

// How the swivel chair follows the object (Koga et al. §3.2: "the swivel chair turns to track
// the object"): the chair turns to the object's azimuth about the chair axis, scaled down
// smoothly to 0 as the object comes near the axis (where the azimuth is meaningless), and
// clamped to the chair's limits. A function of the object's position, hence continuous (except
// behind the chair, where the clamp meets both limits).
struct SwivelTracking {
  double inner_radius_m = 0.15;  // at or inside this distance from the axis: no turn
  double outer_radius_m = 0.35;  // at or beyond it: the full azimuth
};

// One arm that can grasp, as the scene sees it.
struct SceneArm {
  int mechanism = -1;              // actor index (= CollisionWorld arm index)
  int arm = -1;                    // index into PlanMechanism::arms
  std::string effector;            // "left_hand", "right_hand", "gripper"
  std::vector<int> arm_variables;  // indices into the mechanism's q
  std::vector<int> finger_variables;
  int effector_link = -1;                 // effector frame's link
  std::vector<BodyId> contact_bodies;     // bodies allowed to touch an object it holds
  std::vector<BodyId> bodies;             // every body this arm moves (links beyond its base)
  std::optional<ArmSide> side;            // set for a human arm
  std::unique_ptr<HumanArmIk> human_ik;   // human arm: Koga et al. §4
  std::unique_ptr<KinematicChain> chain;  // robot: root -> effector link
  std::unique_ptr<RobotIk> robot_ik;      // robot: closed-form 6R (or DLS)
  Eigen::Isometry3d tip_from_effector = Eigen::Isometry3d::Identity();  // IK tip -> effector
  bool available = true;  // false when it holds another object (it stays where it is)
};

// The scene of one task. Ownership: owns its CollisionWorld and IK solvers; borrows the problem
// (which must outlive it). Threading: immutable after construction; const methods may run
// concurrently, each thread with its own CollisionContext. Throws std::invalid_argument for a
// malformed problem (arm variables that do not match the tree, unknown links).
class ManipulationScene {
 public:
  // The scene for acting on `object` with the world as `state` says.
  ManipulationScene(const ManipulationProblem& problem, int object, const SceneState& state,
                    SwivelTracking swivel = {});

  // The problem it was built from.
  const ManipulationProblem& problem() const { return problem_; }
  // The acted-on object's index in the problem.
  int object() const { return object_; }
  // Its grasp set.
  const GraspSet& grasps() const { return problem_.objects[object_].grasps; }
  // The collision world (arm i = actor i).
  const CollisionWorld& world() const { return *world_; }
  // Grasping arms (every arm of every actor), in actor then arm order.
  const std::vector<SceneArm>& arms() const { return arms_; }
  // Scene arm of (mechanism, arm), or -1.
  int findArm(int mechanism, int arm) const;
  // Static body of an obstacle (prop) by index, or -1.
  BodyId obstacleBody(int obstacle) const { return obstacle_bodies_[obstacle]; }
  // Static body named `name`, or -1.
  BodyId findBody(const std::string& name) const;

  // The swivel angle for the object at `world_from_object` (0 for actors without a swivel).
  double swivelFor(int mechanism, const Eigen::Isometry3d& world_from_object) const;
  // The idle configuration of every mechanism with the object at world_from_object: every
  // available arm at rest, unavailable arms where the state had them, swivels tracking.
  std::vector<Eigen::VectorXd> idleConfiguration(const Eigen::Isometry3d& world_from_object) const;
  // world_from_link of a link of a mechanism at q.
  Eigen::Isometry3d linkPose(int mechanism, const Eigen::VectorXd& q, int link) const;
  // The rest values of an arm's arm and finger variables written into q.
  void setRest(int scene_arm, Eigen::VectorXd& q) const;
  // A world state for these mechanism configurations and object pose (no allowed contacts).
  WorldState worldState(const std::vector<Eigen::VectorXd>& q,
                        const Eigen::Isometry3d& world_from_object) const;
  // Allowed contacts: the object with the contact bodies of these scene arms, plus its support.
  AllowedContacts allowedFor(const std::vector<int>& scene_arms, BodyId support = -1) const;

 private:
  const ManipulationProblem& problem_;
  int object_;
  SceneState state_;
  SwivelTracking swivel_;
  std::unique_ptr<CollisionWorld> world_;
  std::vector<SceneArm> arms_;
  std::vector<BodyId> obstacle_bodies_;
};

}  // namespace intent::planner
