#pragma once
// The seven-DOF human arm of Koga et al. §4 (shoulder 3, elbow 1, forearm
// pronation/supination 1, wrist flexion and deviation 2), built from plain numbers so
// app/ can make it from a skinned skeleton's rest pose. Conventions follow REFERENCE §1:
// the shoulder frame has x along the shoulder line (the body's right), y forward out of
// the chest, z up; the right arm's joints are
//   yaw eta about -z, elevation theta about x (theta from straight down),
//   humeral rotation omega about the upper arm (z), elbow flexion about x,
//   pronation about the forearm (z), wrist flexion about y, wrist deviation about x,
// so the shoulder rotation is Rz(-eta) Rx(theta) Rz(omega) with the upper arm along
// local -z. The left arm is the exact mirror image (x -> -x) with the SAME joint values,
// so one set of limits serves both sides. See docs/kinematics.md for the zero pose.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// Which arm.
enum class ArmSide { kRight, kLeft };

// Joint limits of one arm [rad], in the joint convention above (REFERENCE §2; the
// glenohumeral values are chosen and documented in docs/kinematics.md).
struct HumanArmLimits {
  double yaw_lower = -1.0472, yaw_upper = 2.6180;              // eta: -60 .. 150 deg
  double elevation_lower = -0.7854, elevation_upper = 2.9671;  // theta: -45 .. 170 deg
  // Humeral rotation: -90 (ext) .. 70 (int) deg, as the AAOS measures it (from the neutral
  // reached by the shortest swing off the hanging arm: forearm forward when the arm is out to
  // the side). In the Euler angles that twist is omega - eta, so these bound omega - eta; the
  // tree's box for omega is [lower + yaw_lower, upper + yaw_upper] and the IK keeps the twist.
  double humeral_lower = -1.5708, humeral_upper = 1.2217;
  double elbow_lower = 0.0, elbow_upper = 2.6180;              // flexion 0 .. 150 deg
  double pronation_lower = -1.3963, pronation_upper = 1.3963;  // supination 80 .. pronation 80
  double flexion_lower = -1.2217, flexion_upper = 1.3963;      // extension 70 .. flexion 80
  double deviation_lower = -0.5236, deviation_upper = 0.3491;  // ulnar 30 .. radial 20
};

// Everything needed to build one arm.
struct HumanArmParameters {
  ArmSide side = ArmSide::kRight;  // which arm
  Eigen::Isometry3d parent_from_shoulder =
      Eigen::Isometry3d::Identity();   // shoulder frame in the parent (torso) frame
  double upper_arm_length_m = 0.3255;  // shoulder to elbow (Winter 0.186 H, H = 1.75 m)
  double forearm_length_m = 0.2555;    // elbow to wrist centre (0.146 H)
  double hand_length_m = 0.189;        // wrist centre to fingertip (0.108 H)
  HumanArmLimits limits;               // joint ranges
  double max_velocity = 3.0;           // every joint [rad/s]
  double max_acceleration = 10.0;      // every joint [rad/s^2]
  std::string prefix;                  // link/joint name prefix; empty = "right"/"left"

  // Segment lengths from stature by Winter's fractions (REFERENCE §2).
  static HumanArmParameters fromStature(double stature_m, ArmSide side,
                                        const Eigen::Isometry3d& parent_from_shoulder);
  // From a skeleton's rest pose, all points in the parent (torso) frame: the shoulder,
  // elbow and wrist joint centres and the end of the hand (middle fingertip), plus the
  // body's up and forward directions (the shoulder frame's z and y; x = forward x up).
  // Throws std::invalid_argument for degenerate input.
  static HumanArmParameters fromRestPose(ArmSide side, const Eigen::Vector3d& shoulder,
                                         const Eigen::Vector3d& elbow, const Eigen::Vector3d& wrist,
                                         const Eigen::Vector3d& hand_end,
                                         const Eigen::Vector3d& body_up,
                                         const Eigen::Vector3d& body_forward);
};

// The Soechting-Flanders generalised arm coordinates [rad] (REFERENCE §1).
struct ArmAngles {
  double theta = 0;  // upper-arm elevation, from straight down
  double eta = 0;    // upper-arm yaw, from forward towards outward
  double beta = 0;   // forearm elevation, from straight up
  double alpha = 0;  // forearm yaw
};

// One human arm as a kinematic tree: root = the parent (torso) frame, then 7 revolute
// joints; the hand link's origin is the wrist centre, the hand points along its -z with
// the palm facing -x (right arm) at q = 0. Ownership: owns its tree.
// Threading: immutable; const methods are thread-safe.
class HumanArm {
 public:
  // Variable indices of the seven joints in q.
  enum Joint {
    kYaw = 0,
    kElevation = 1,
    kHumeralRotation = 2,
    kElbowFlexion = 3,
    kPronation = 4,
    kWristFlexion = 5,
    kWristDeviation = 6,
  };
  // Number of joints.
  static constexpr int kDof = 7;

  // Builds the tree; throws std::invalid_argument for non-positive lengths.
  explicit HumanArm(HumanArmParameters parameters);

  // The numbers it was built from.
  const HumanArmParameters& parameters() const { return parameters_; }
  // The humeral twist of q (omega - eta wrapped to within pi of the range's middle): the
  // quantity HumanArmLimits::humeral_lower/upper bound.
  double humeralTwist(const Eigen::VectorXd& q) const;
  // True when q (the arm's 7 joints) is inside every limit: the tree's box and the twist range.
  bool withinLimits(const Eigen::VectorXd& q) const;
  // The arm as a kinematic tree (same FK as collision checking uses).
  const KinematicTree& tree() const { return tree_; }
  // Link index of the hand (wrist centre frame) and of the shoulder frame.
  int handLink() const { return hand_link_; }
  int shoulderLink() const { return shoulder_link_; }
  // Link name prefix ("right"/"left" unless overridden).
  const std::string& prefix() const { return prefix_; }

  // parent_from_hand at q.
  Eigen::Isometry3d handPose(const Eigen::VectorXd& q) const;
  // Upper-arm direction u and forearm direction f in the shoulder frame, in the right-arm
  // convention (mirrored back for the left arm), at q.
  void segmentDirections(const Eigen::VectorXd& q, Eigen::Vector3d& upper_arm,
                         Eigen::Vector3d& forearm) const;
  // theta, eta, beta, alpha of a posture (right-arm convention; for the left arm the
  // mirrored values, i.e. what the model would predict for the mirrored target).
  ArmAngles armAngles(const Eigen::VectorXd& q) const;

  // The mirror that maps this side's shoulder-frame vectors to the right-arm convention
  // (identity for the right arm, x -> -x for the left).
  Eigen::Matrix3d mirror() const;

 private:
  HumanArmParameters parameters_;
  std::string prefix_;
  KinematicTree tree_;
  int hand_link_ = 0;
  int shoulder_link_ = 0;
};

// Upper-arm and forearm directions of the generalised coordinates (REFERENCE §1).
Eigen::Vector3d upperArmDirection(const ArmAngles& angles);
Eigen::Vector3d forearmDirection(const ArmAngles& angles);
// Generalised coordinates of the two directions (inverse of the two functions above).
ArmAngles armAnglesFromDirections(const Eigen::Vector3d& upper_arm, const Eigen::Vector3d& forearm);

}  // namespace intent::planner
