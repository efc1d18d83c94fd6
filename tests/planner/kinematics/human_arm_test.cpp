#include "planner/kinematics/human_arm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/common/random.hpp"

namespace intent::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(HumanArm, WintersSegmentLengthsForA175mHuman) {
  const HumanArmParameters p =
      HumanArmParameters::fromStature(1.75, ArmSide::kRight, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(p.upper_arm_length_m, 0.3255, 1e-12);
  EXPECT_NEAR(p.forearm_length_m, 0.2555, 1e-12);
  EXPECT_NEAR(p.hand_length_m, 0.189, 1e-12);
}

TEST(HumanArm, BuildsFromASkeletonRestPose) {
  // A T-pose left arm in a Y-forward, Z-up torso frame: the arm points along -x.
  const Eigen::Vector3d shoulder(-0.18, 0.01, 0.6), elbow(-0.50, 0.01, 0.6),
      wrist(-0.76, 0.01, 0.6), tip(-0.95, 0.01, 0.6);
  const HumanArmParameters p =
      HumanArmParameters::fromRestPose(ArmSide::kLeft, shoulder, elbow, wrist, tip,
                                       Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 1, 0.3));
  EXPECT_NEAR(p.upper_arm_length_m, 0.32, 1e-12);
  EXPECT_NEAR(p.forearm_length_m, 0.26, 1e-12);
  EXPECT_NEAR(p.hand_length_m, 0.19, 1e-12);
  EXPECT_TRUE(p.parent_from_shoulder.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  // Yaw 90 deg, elevation 90 deg puts the left arm straight out to the side: the rest pose.
  const HumanArm arm(p);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[HumanArm::kYaw] = 90 * kDeg;
  q[HumanArm::kElevation] = 90 * kDeg;
  EXPECT_LT((arm.handPose(q).translation() - wrist).norm(), 1e-12);
}

TEST(HumanArm, ZeroPoseHangsAndSimplePosesLandWhereExpected) {
  HumanArmParameters p;
  p.parent_from_shoulder.translation() = Eigen::Vector3d(0.2, 0.0, 1.4);
  const HumanArm arm(p);
  ASSERT_EQ(arm.tree().dof(), 7);
  const double reach = p.upper_arm_length_m + p.forearm_length_m;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  EXPECT_LT((arm.handPose(q).translation() - Eigen::Vector3d(0.2, 0, 1.4 - reach)).norm(), 1e-12);
  // Elevation 90 deg with yaw 0: the straight arm points forward (+y).
  q[HumanArm::kElevation] = 90 * kDeg;
  EXPECT_LT((arm.handPose(q).translation() - Eigen::Vector3d(0.2, reach, 1.4)).norm(), 1e-12);
  // Yaw 90 deg: the arm points outward (+x for the right arm).
  q[HumanArm::kYaw] = 90 * kDeg;
  EXPECT_LT((arm.handPose(q).translation() - Eigen::Vector3d(0.2 + reach, 0, 1.4)).norm(), 1e-12);
  // Hanging upper arm, elbow flexed 90 deg: the forearm points forward; internal humeral
  // rotation (+omega) swings it towards the body (-x).
  q.setZero();
  q[HumanArm::kElbowFlexion] = 90 * kDeg;
  Eigen::Vector3d expected(0.2, p.forearm_length_m, 1.4 - p.upper_arm_length_m);
  EXPECT_LT((arm.handPose(q).translation() - expected).norm(), 1e-12);
  q[HumanArm::kHumeralRotation] = 90 * kDeg;
  expected = Eigen::Vector3d(0.2 - p.forearm_length_m, 0, 1.4 - p.upper_arm_length_m);
  EXPECT_LT((arm.handPose(q).translation() - expected).norm(), 1e-12);
}

TEST(HumanArm, LeftArmIsTheMirrorImageWithTheSameJointValues) {
  HumanArmParameters right_p, left_p;
  left_p.side = ArmSide::kLeft;
  const HumanArm right(right_p), left(left_p);
  EXPECT_EQ(left.tree().linkName(left.handLink()), "leftHand");
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = -1;
  Random rng(4);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = right.tree().randomConfiguration(rng);
    std::vector<Eigen::Isometry3d> r, l;
    right.tree().forwardKinematics(q, r);
    left.tree().forwardKinematics(q, l);
    for (int k = 0; k < right.tree().linkCount(); ++k)
      EXPECT_TRUE(l[k].matrix().isApprox(m * r[k].matrix() * m, 1e-12));
  }
}

TEST(HumanArm, ArmAnglesFollowTheGeneralisedCoordinates) {
  const HumanArm arm{HumanArmParameters{}};
  Random rng(8);
  for (int i = 0; i < 100; ++i) {
    const Eigen::VectorXd q = arm.tree().randomConfiguration(rng);
    const ArmAngles a = arm.armAngles(q);
    // u and f rebuilt from the angles point along the actual segments.
    const std::vector<Eigen::Isometry3d> poses = [&] {
      std::vector<Eigen::Isometry3d> out;
      arm.tree().forwardKinematics(q, out);
      return out;
    }();
    const Eigen::Vector3d shoulder = poses[arm.shoulderLink()].translation();
    const Eigen::Vector3d elbow = poses[arm.tree().findLink("rightLowerArm")].translation();
    const Eigen::Vector3d wrist = poses[arm.handLink()].translation();
    EXPECT_LT((upperArmDirection(a) - (elbow - shoulder).normalized()).norm(), 1e-9);
    EXPECT_LT((forearmDirection(a) - (wrist - elbow).normalized()).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace intent::planner
