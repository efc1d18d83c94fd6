#pragma once
// Grasp assignments (Koga et al. 1994 §3.2): at an object pose, a grasp of the object's set,
// the arms that execute it (one per effector, matched by effector name, no arm twice) and the
// IK posture of each arm (every closed-form 6R solution; the human-arm IK's one posture). An
// assignment is feasible when every arm reaches its effector pose within its joint limits and
// the posed arms and hands (fingers at the grasp's posture; idle arms at rest, the swivel chair
// tracking the object) touch nothing but the object, and that only at the grasping arms'
// contact links. IK is solved before any collision query; collision reports are only asked for
// when the caller counts reasons.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planner/collision/collision_context.hpp"
#include "planner/manipulation/manipulation_scene.hpp"

namespace intent::planner {

// Why an assignment (or one arm of it) is not feasible.
enum class Infeasibility {
  kFeasible,       // it is
  kOutOfReach,     // an effector pose lies outside an arm's workspace
  kJointLimits,    // reachable only outside the joint limits
  kCollision,      // a posed arm or hand touches an obstacle, an idle arm or the object
  kArmsCollide,    // two grasping arms touch each other
  kDiscontinuous,  // IK continuity: a joint would move more than the threshold between neighbours
};

// Short stable name ("feasible", "out_of_reach", ...).
const char* toString(Infeasibility reason);

// Counts of an enumeration, by reason.
struct AssignmentCounts {
  int grasps = 0;        // grasps of the set
  int arms = 0;          // arms that could grasp
  int candidates = 0;    // grasp x arms x posture combinations tried (postures: IK answers)
  int feasible = 0;      // feasible assignments
  int out_of_reach = 0;  // combinations failing so (per grasp x arms, before postures)
  int joint_limits = 0;  // per grasp x arms
  int in_collision = 0;  // per posture
  int arms_collide = 0;  // per posture
  std::map<std::string, int> collision_with;  // in_collision by the body touched
  // Of `feasible`, those whose human arms take an alternative swivel angle (their natural
  // postures collide; GraspAssigner::enumerateGrasp).
  int swivel_alternatives = 0;

  // "212 grasps x 2 arms: 380 out of reach, 44 in collision (table 30, glasses 14)".
  std::string describe() const;
};

// One feasible (or tracked) assignment with its posture at one object pose.
struct PosedAssignment {
  GraspAssignment assignment;          // grasp id, arms, IK branches (plan.hpp)
  std::vector<int> scene_arms;         // per effector of the grasp, the ManipulationScene arm
  std::vector<Eigen::VectorXd> arm_q;  // per effector, values of that arm's arm_variables
};

// The human arms' alternative swivel angles, nearest first (GraspAssigner::enumerateGrasp):
// the elbow moved round its circle by these angles off the natural (Soechting-Flanders) one
// (HumanArmIk::solveAtSwivel; the ik branch of such an arm is the index + 1).
inline const std::vector<double> kSwivelAlternatives_rad = {
    0.5235987755982988, -0.5235987755982988, 1.0471975511965976, -1.0471975511965976};
// A human arm's natural answer continues a reference posture when their swivel angles differ
// by at most this (half the alternatives' spacing); farther, the answer at the reference's
// swivel is added (GraspAssigner::solveEffector).
inline constexpr double kContinueSwivel_rad = 0.2617993877991494;
// A two-hand grasp's postures are ordered by their clearance up to this (m): beyond it, as
// good as any (GraspAssigner::enumerateGrasp).
inline constexpr double kTwoHandClearanceCap_m = 0.03;

// Enumerates and tracks assignments in one scene. Ownership: borrows the scene. Threading:
// immutable after construction; const methods may run concurrently, each thread with its own
// CollisionContext.
class GraspAssigner {
 public:
  // usable: per scene arm, whether it may grasp (empty: every available arm).
  explicit GraspAssigner(const ManipulationScene& scene, std::vector<bool> usable = {});

  // The scene.
  const ManipulationScene& scene() const { return scene_; }
  // Per grasp effector, the scene arms whose effector name matches (and are available).
  const std::vector<int>& armsFor(int grasp, int effector) const {
    return arms_for_[grasp][effector];
  }
  // Finger values (the arm's finger_variables order) for an arm executing a grasp effector.
  const Eigen::VectorXd& fingers(int grasp, int effector, int scene_arm) const;

  // The effector's target pose in the world for a grasp effector with the object at X.
  Eigen::Isometry3d effectorTarget(int grasp, int effector,
                                   const Eigen::Isometry3d& world_from_object) const;
  // IK: every posture of `scene_arm` putting the grasp's effector on its target with the object
  // at X (values of the arm variables), nearest `reference` first. A human arm has its natural
  // posture and, when `reference` (its 7 values) lies off that posture's swivel by more than
  // kContinueSwivel_rad in a set with grasps of two human hands, the posture at the reference's
  // swivel angle (its continuation). In a
  // grasp of two human hands, a human arm's answers are its natural posture and those at
  // kSwivelAlternatives_rad off it, in that order whatever the reference (so that answers
  // cached per pose serve every caller; each takes the one nearest its own posture).
  Status solveArm(int scene_arm, int grasp, int effector,
                  const Eigen::Isometry3d& world_from_object, const Eigen::VectorXd& reference,
                  std::vector<Eigen::VectorXd>& solutions) const;
  // The same for any effector pose: `scene_arm`'s effector at `target` (world), the swivel
  // chair turned as it is for the object at X (a pre-grasp pose near a grasp's).
  Status solveEffector(int scene_arm, const Eigen::Isometry3d& target,
                       const Eigen::Isometry3d& world_from_object,
                       const Eigen::VectorXd& reference,
                       std::vector<Eigen::VectorXd>& solutions) const;

  // Every feasible assignment at X, in grasp, arm and posture order. Counts reasons when
  // `counts` is given (then collisions are attributed to the bodies touched, which costs a
  // full report per colliding posture). ik_calls is incremented per IK solve.
  std::vector<PosedAssignment> enumerate(CollisionContext& context,
                                         const Eigen::Isometry3d& world_from_object,
                                         AssignmentCounts* counts = nullptr,
                                         std::int64_t* ik_calls = nullptr,
                                         BodyId support = -1) const;
  // Every feasible assignment at X of the given grasp with the given arms (one per effector):
  // the arms' natural postures (every robot answer); for a grasp of two human hands also every
  // clear posture with the elbows kSwivelAlternatives_rad off their natural swivel (ik branch
  // k + 1 for kSwivelAlternatives_rad[k]), the clearest first.
  void enumerateGrasp(CollisionContext& context, const Eigen::Isometry3d& world_from_object,
                      int grasp, const std::vector<int>& scene_arms,
                      std::vector<PosedAssignment>& out, AssignmentCounts* counts,
                      std::int64_t* ik_calls, BodyId support = -1) const;

  // Mechanism configurations for a posture at X: idle arms at rest, swivels tracking, the
  // grasping arms at their postures with the grasp's fingers.
  std::vector<Eigen::VectorXd> configuration(const PosedAssignment& posed,
                                             const Eigen::Isometry3d& world_from_object) const;
  // Collision check of a posture at X (kFeasible, kCollision or kArmsCollide); fills `counts`
  // when given. `support`: a body the object rests on and may touch (-1: none).
  Infeasibility checkCollision(CollisionContext& context, const PosedAssignment& posed,
                               const Eigen::Isometry3d& world_from_object,
                               AssignmentCounts* counts = nullptr, BodyId support = -1) const;
  // Whether `held` and `next`, on disjoint arms, hold the object at X together, clear of the
  // world and of each other (the object touching only their contact links): the state a
  // single-arm regrasp from one to the other passes through. False when they share an arm.
  bool holdTogether(CollisionContext& context, const PosedAssignment& held,
                    const PosedAssignment& next, const Eigen::Isometry3d& world_from_object) const;
  // The same assignment at a neighbouring pose X, continuing `from`: per arm the IK answer
  // nearest its previous posture, rejected (kDiscontinuous) when any of its joints moves more
  // than continuity_rad. Collision is NOT checked here (callers cache it).
  Infeasibility track(const PosedAssignment& from, const Eigen::Isometry3d& world_from_object,
                      double continuity_rad, PosedAssignment& to,
                      std::int64_t* ik_calls = nullptr) const;

  // Sliding neighbours (Koga et al. §3.2): grasps with the same effectors in the same order
  // whose every effector pose lies within distance_m and angle_rad of grasp's; empty when
  // sliding is off (distance_m <= 0).
  std::vector<int> slidingNeighbours(int grasp, double distance_m, double angle_rad) const;

 private:
  // A human arm's hand target in its torso frame (the swivel chair turned for the object at X).
  Eigen::Isometry3d torsoFromHand(int scene_arm, const Eigen::Isometry3d& target,
                                  const Eigen::Isometry3d& world_from_object) const;

  const ManipulationScene& scene_;
  std::vector<std::vector<std::vector<int>>> arms_for_;             // [grasp][effector]
  std::vector<std::vector<std::vector<Eigen::VectorXd>>> fingers_;  // [grasp][effector][arm]
  std::vector<char> two_hand_;  // [grasp]: two or more of its effectors are human hands
  bool any_two_hand_ = false;   // some grasp is
};

}  // namespace intent::planner
