#include "planner/kinematics/hand_model.hpp"

#include <gtest/gtest.h>

namespace intent::planner {
namespace {

TEST(HandModel, NineteenJointsWithVrmBoneNames) {
  const HandModel hand(ArmSide::kRight, 0.189);
  ASSERT_EQ(hand.tree().dof(), HandModel::kDof);
  for (const char* bone : {"rightThumbMetacarpal", "rightThumbProximal", "rightThumbDistal",
                           "rightIndexProximal", "rightIndexIntermediate", "rightIndexDistal",
                           "rightMiddleProximal", "rightRingDistal", "rightLittleIntermediate"})
    EXPECT_GE(hand.tree().findLink(bone), 0) << bone;
  EXPECT_EQ(hand.segments().size(), 15u);
  EXPECT_TRUE(hand.tree().withinLimits(HandModel::openPosture()));
  EXPECT_TRUE(hand.tree().withinLimits(HandModel::fistPosture()));
}

TEST(HandModel, OpenFingersReachTheHandLengthAndAFistCurlsTowardsThePalm) {
  const double length = 0.189;
  const HandModel hand(ArmSide::kRight, length);
  std::vector<Eigen::Isometry3d> open, fist;
  hand.linkPoses(Eigen::Isometry3d::Identity(), HandModel::openPosture(), open);
  hand.linkPoses(Eigen::Isometry3d::Identity(), HandModel::fistPosture(), fist);
  // The middle fingertip of the open hand lies one hand length from the wrist (Buchholz:
  // palm + phalanges = hand length to within a few per cent).
  const int distal = hand.tree().findLink("rightMiddleDistal");
  const double tip_open = (open[distal] * Eigen::Vector3d(0, 0, -0.108 * length)).norm();
  EXPECT_NEAR(tip_open, length, 0.05 * length);
  // Curling flexes towards the palm side (-x) and brings the tip back towards the wrist.
  const Eigen::Vector3d tip_fist = fist[distal] * Eigen::Vector3d(0, 0, -0.108 * length);
  EXPECT_LT(tip_fist.x(), -0.02);
  EXPECT_LT(tip_fist.norm(), 0.7 * length);
}

TEST(HandModel, LeftHandMirrorsRightHand) {
  const HandModel right(ArmSide::kRight, 0.19), left(ArmSide::kLeft, 0.19);
  std::vector<Eigen::Isometry3d> r, l;
  right.linkPoses(Eigen::Isometry3d::Identity(), HandModel::fistPosture(), r);
  left.linkPoses(Eigen::Isometry3d::Identity(), HandModel::fistPosture(), l);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = -1;
  for (std::size_t k = 0; k < r.size(); ++k)
    EXPECT_TRUE(l[k].matrix().isApprox(m * r[k].matrix() * m, 1e-12));
}

}  // namespace
}  // namespace intent::planner
