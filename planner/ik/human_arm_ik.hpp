#pragma once
// The human-arm inverse kinematics of Koga et al. §4 (REFERENCE §1):
//  1. §4.1: the Soechting-Flanders model gives the posture for the wrist position; its
//     elbow, projected on the exact swivel circle (Korein; Tolani et al. 2000), gives the
//     swivel angle phi0 (the model alone misses the wrist by ~9 cm, so it only picks phi).
//  2. §4.1: if the humeral rotation (or any shoulder angle) violates its limit, the swivel
//     moves, elbow upward first, until it holds; the wrist position never changes.
//  3. §4.2: the spherical wrist is solved analytically for the hand orientation; if its
//     limits are violated the swivel is swept again (nearest first); if no swivel angle is
//     feasible, the closest feasible posture (joints clamped) is taken.
//  4. §4.3: final adjustment, Eq. 3-4: e = J dq with the 1-D null space n; the
//     coefficient r of q = q0 + r n is chosen to minimise joint motion within the joint
//     limits; iterated until the hand pose is exact.
// No answer is returned outside the joint limits.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/common/status.hpp"
#include "planner/ik/soechting_flanders.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/kinematic_chain.hpp"

namespace intent::planner {

// Settings of the human-arm IK (defaults follow the paper).
struct HumanArmIkOptions {
  SoechtingFlandersSet model = SoechtingFlandersSet::kPointingInTheDark;  // Eq. 2 coefficients
  double swivel_step_rad = 0.0349;          // sweep increment of the swivel angle (2 deg)
  int max_refinement_iterations = 60;       // final-adjustment iterations (§4.3)
  // Early stop of a final adjustment that is stuck (0 = never): from this iteration on, a step
  // that does not halve the pose error ends it unsolved. Near an answer the adjustment is
  // Newton's method and halves the error every step; one that no longer does is held by the
  // joint limits and would run to max_refinement_iterations unsolved. (On the shipped scenes'
  // grasps and 2000 random reachable targets no adjustment that ran succeeded - every answer
  // was the analytic one - yet the failing ones were 97% of bench_grasps' time;
  // tests/app/grasp_ik_early_stop_test.cpp: the answers are bit-identical with and without.)
  int stall_after_iterations = 20;
  double position_tolerance_m = 1e-9;       // exactness of the final hand position
  double orientation_tolerance_rad = 1e-9;  // exactness of the final hand orientation
};

// One answer and how it was found.
struct HumanArmIkSolution {
  Eigen::VectorXd q;              // 7 joint values in HumanArm::Joint order, within limits
  double swivel_rad = 0;          // swivel angle of the answer (0 = elbow lowest)
  double model_swivel_rad = 0;    // swivel angle of the Soechting-Flanders elbow
  ArmAngles model_angles;         // the model's theta, eta, beta, alpha
  int swivel_candidates = 0;      // swivel angles tried (1 = the model's posture was legal)
  int refinement_iterations = 0;  // final-adjustment iterations run (0 = analytic answer exact)
};

// The solver for one arm. Ownership: keeps a reference to the arm, which must outlive it.
// Threading: immutable; solve() may be called concurrently.
class HumanArmIk {
 public:
  explicit HumanArmIk(const HumanArm& arm, HumanArmIkOptions options = {});

  // Posture whose hand link reaches parent_from_hand (expressed in the arm's parent frame,
  // e.g. the torso). kUnreachable outside the workspace, kJointLimits when no posture
  // within limits reaches the pose.
  Status solve(const Eigen::Isometry3d& parent_from_hand, HumanArmIkSolution& solution) const;
  // The same with the arm's redundancy chosen by the caller: stage 1 starts from swivel angle
  // `swivel_rad` (HumanArmIkSolution::swivel_rad's convention) instead of the model's phi0;
  // stages 2-4 are unchanged (the sweep for the limits starts there). For an elbow moved off
  // the natural posture to clear an obstacle (the paper's §6 future work: the model does not
  // avoid obstacles), or a posture continued from one that was.
  Status solveAtSwivel(const Eigen::Isometry3d& parent_from_hand, double swivel_rad,
                       HumanArmIkSolution& solution) const;
  // The swivel angle of posture q (HumanArm::Joint order) about the shoulder-wrist axis of the
  // hand target parent_from_hand: q's elbow projected on that target's swivel circle (where q
  // reaches the target, its own swivel angle).
  double swivelOf(const Eigen::VectorXd& q, const Eigen::Isometry3d& parent_from_hand) const;
  // Stages 1-2 only: shoulder and elbow for a wrist-centre position (parent frame), wrist
  // joints left at 0. Used to study the arm posture alone (Soechting & Terzuolo).
  Status solvePosition(const Eigen::Vector3d& wrist_in_parent, HumanArmIkSolution& solution) const;

  // The arm it solves for.
  const HumanArm& arm() const { return *arm_; }
  // Its settings.
  const HumanArmIkOptions& options() const { return options_; }

 private:
  Status solveCanonical(const Eigen::Vector3d& wrist, const Eigen::Matrix3d* hand_rotation,
                        const double* start_swivel, HumanArmIkSolution& solution) const;
  Status solveFrom(const Eigen::Isometry3d& parent_from_hand, const double* start_swivel,
                   HumanArmIkSolution& solution) const;
  bool refine(const Eigen::Isometry3d& parent_from_hand, Eigen::VectorXd& q, int& iterations) const;

  const HumanArm* arm_;
  HumanArmIkOptions options_;
  KinematicChain chain_;
};

}  // namespace intent::planner
