#include "planner/kinematics/human_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::planner {
namespace {

TEST(HumanBody, SwivelArmsAndHandsMakeFiftyThreeJoints) {
  const HumanBody body;
  EXPECT_EQ(body.tree().dof(), 1 + 2 * 7 + 2 * 19);
  EXPECT_EQ(body.armVariables(ArmSide::kRight).size(), 7u);
  EXPECT_EQ(body.handVariables(ArmSide::kLeft).size(), 19u);
}

TEST(HumanBody, TheSwivelTurnsBothShouldersAboutTheChairAxis) {
  const HumanBody body;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(body.tree().dof());
  const int right = body.handLink(ArmSide::kRight), left = body.handLink(ArmSide::kLeft);
  const Eigen::Vector3d r0 = body.tree().linkPose(q, right).translation();
  const Eigen::Vector3d l0 = body.tree().linkPose(q, left).translation();
  EXPECT_NEAR(r0.x(), -l0.x(), 1e-12);  // symmetric
  q[body.swivelVariable()] = M_PI / 2;
  const Eigen::Vector3d r1 = body.tree().linkPose(q, right).translation();
  // A quarter turn about +z maps (x, y) to (-y, x); height is unchanged.
  EXPECT_LT((r1 - Eigen::Vector3d(-r0.y(), r0.x(), r0.z())).norm(), 1e-12);
  EXPECT_TRUE(HumanBody::seatFromTorso(M_PI / 2).isApprox(body.tree().linkPose(q, body.torsoLink()),
                                                          1e-12));
}

TEST(HumanBody, ArmSubtreeMatchesTheStandaloneArm) {
  const HumanBody body;
  Eigen::VectorXd q = body.tree().midConfiguration();
  q[body.swivelVariable()] = 0;
  Eigen::VectorXd arm_q(7);
  for (int k = 0; k < 7; ++k) arm_q[k] = q[body.armVariables(ArmSide::kLeft)[k]];
  EXPECT_TRUE(body.tree()
                  .linkPose(q, body.handLink(ArmSide::kLeft))
                  .isApprox(body.arm(ArmSide::kLeft).handPose(arm_q), 1e-12));
}

}  // namespace
}  // namespace intent::planner
