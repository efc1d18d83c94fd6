#include "planner/kinematics/puma_arm.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::planner {
namespace {

// Craig, Introduction to Robotics, §3.7 (PUMA 560): the wrist centre at q = 0
// lies at (a2 + a3, d3, -d4) from the shoulder in frame 1 (here z up, base height added).
TEST(PumaArm, ZeroConfigurationMatchesCraigsGeometry) {
  const PumaParameters p = PumaParameters::puma560();
  const KinematicTree tree = buildPumaTree(p);
  ASSERT_EQ(tree.dof(), 6);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const Eigen::Vector3d wrist = tree.linkPose(q, tree.findLink("arm_link4")).translation();
  // Frame 1 = base frame rotated by alpha1 = -90 deg about x: y1 = -z0, z1 = y0.
  const double a2 = 0.4318, a3 = -0.0203, d3 = 0.15, d4 = 0.4318;
  EXPECT_LT((wrist - Eigen::Vector3d(a2 + a3, d3, p.base_height_m - d4)).norm(), 1e-12);
  // Joint 2 at -90 deg lifts the upper arm to vertical: the elbow is a2 above the shoulder.
  Eigen::VectorXd up = q;
  up[1] = -M_PI / 2;
  const Eigen::Vector3d elbow = tree.linkPose(up, tree.findLink("arm_link3")).translation();
  EXPECT_LT((elbow - Eigen::Vector3d(0, d3, p.base_height_m + a2)).norm(), 1e-12);
}

}  // namespace
}  // namespace intent::planner
