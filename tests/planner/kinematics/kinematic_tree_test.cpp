#include "planner/kinematics/kinematic_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "planner/common/random.hpp"
#include "planner/kinematics/human_body.hpp"
#include "planner/kinematics/kinematic_chain.hpp"
#include "planner/kinematics/puma_arm.hpp"
#include "planner/kinematics/tree_builder.hpp"

namespace intent::planner {
namespace {

// Planar 2R arm in the xy plane plus a prismatic tool along x: closed-form FK is known.
KinematicTree planarArm(double l1, double l2) {
  TreeBuilder b("base");
  b.addJoint(revoluteJoint("j1", Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(), -3, 3),
             "base", "link1");
  b.addJoint(revoluteJoint("j2", translation(l1, 0, 0), Eigen::Vector3d::UnitZ(), -3, 3), "link1",
             "link2");
  JointSpec slide;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.origin = translation(l2, 0, 0);
  slide.axis = Eigen::Vector3d(2, 0, 0);  // normalised by the tree
  slide.lower = 0;
  slide.upper = 0.2;
  b.addJoint(slide, "link2", "tool");
  b.addJoint(fixedJoint("tip_mount", translation(0.05, 0, 0)), "tool", "tip");
  return b.build();
}

TEST(KinematicTree, PlanarArmMatchesClosedForm) {
  const double l1 = 0.4, l2 = 0.3;
  const KinematicTree tree = planarArm(l1, l2);
  ASSERT_EQ(tree.dof(), 3);
  ASSERT_EQ(tree.linkCount(), 5);
  std::vector<Eigen::Isometry3d> poses;
  Eigen::VectorXd q(3);
  q << 0.7, -1.1, 0.15;
  tree.forwardKinematics(q, poses);
  const double a = q[0], b = q[0] + q[1], reach = l2 + q[2] + 0.05;
  const Eigen::Vector3d expected(l1 * std::cos(a) + reach * std::cos(b),
                                 l1 * std::sin(a) + reach * std::sin(b), 0);
  EXPECT_LT((poses[tree.findLink("tip")].translation() - expected).norm(), 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(poses[tree.findLink("tip")].linear()).angle(), std::abs(b), 1e-12);
  // linkPose walks one chain and agrees; a root placement composes on the left.
  Eigen::Isometry3d root = translation(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(tree.linkPose(q, tree.findLink("tip"), root)
                  .isApprox(root * poses[tree.findLink("tip")], 1e-12));
}

TEST(KinematicTree, RejectsMalformedTrees) {
  JointSpec j = revoluteJoint("j", Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(), -1, 1);
  j.parent_link = 0;
  j.child_link = 1;
  EXPECT_NO_THROW(KinematicTree({"a", "b"}, {j}));
  EXPECT_THROW(KinematicTree({"a", "a"}, {j}), std::invalid_argument);  // duplicate link
  JointSpec twice = j;
  twice.name = "k";
  EXPECT_THROW(KinematicTree({"a", "b"}, {j, twice}), std::invalid_argument);  // two parents
  EXPECT_THROW(KinematicTree({"a", "b", "c"}, {j}), std::invalid_argument);    // unconnected
  JointSpec bad_limits = j;
  bad_limits.lower = 2;
  EXPECT_THROW(KinematicTree({"a", "b"}, {bad_limits}), std::invalid_argument);
  JointSpec zero_axis = j;
  zero_axis.axis.setZero();
  EXPECT_THROW(KinematicTree({"a", "b"}, {zero_axis}), std::invalid_argument);
  // b <-> c form a cycle detached from the root.
  JointSpec bc = j, cb = j;
  bc.name = "bc";
  bc.parent_link = 1;
  bc.child_link = 2;
  cb.name = "cb";
  cb.parent_link = 2;
  cb.child_link = 1;
  EXPECT_THROW(KinematicTree({"a", "b", "c"}, {bc, cb}), std::invalid_argument);
}

// Central finite differences of FK against the geometric Jacobian, on a branching tree
// (the seated human: swivel, two arms, two hands) and on the PUMA arm.
void expectJacobianMatchesFiniteDifferences(const KinematicTree& tree, int link,
                                            const Eigen::Vector3d& point, std::uint64_t seed) {
  Random rng(seed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = tree.randomConfiguration(rng);
    const Eigen::MatrixXd jac = tree.jacobian(q, link, point);
    const double h = 1e-6;
    for (int v = 0; v < tree.dof(); ++v) {
      Eigen::VectorXd qp = q, qm = q;
      qp[v] += h;
      qm[v] -= h;
      const Eigen::Isometry3d tp = tree.linkPose(qp, link), tm = tree.linkPose(qm, link);
      const Eigen::Vector3d linear = (tp * point - tm * point) / (2 * h);
      const Eigen::AngleAxisd dr(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d angular = dr.angle() * dr.axis() / (2 * h);
      EXPECT_LT((jac.block<3, 1>(0, v) - linear).norm(), 1e-7) << "variable " << v;
      EXPECT_LT((jac.block<3, 1>(3, v) - angular).norm(), 1e-7) << "variable " << v;
    }
  }
}

TEST(KinematicTree, JacobianMatchesFiniteDifferences) {
  const HumanBody body;
  expectJacobianMatchesFiniteDifferences(body.tree(), body.tree().findLink("leftIndexDistal"),
                                         Eigen::Vector3d(0.01, -0.02, -0.015), 1);
  expectJacobianMatchesFiniteDifferences(body.tree(), body.handLink(ArmSide::kRight),
                                         Eigen::Vector3d::Zero(), 2);
  const KinematicTree puma = buildPumaTree(PumaParameters::puma560());
  expectJacobianMatchesFiniteDifferences(puma, puma.findLink("arm_flange"),
                                         Eigen::Vector3d(0, 0.05, 0.1), 3);
  expectJacobianMatchesFiniteDifferences(planarArm(0.4, 0.3), 4, Eigen::Vector3d(0, 0.1, 0), 4);
}

TEST(KinematicTree, JacobianColumnsOfOtherBranchesAreZero) {
  const HumanBody body;
  const Eigen::VectorXd q = body.tree().midConfiguration();
  const Eigen::MatrixXd jac = body.tree().jacobian(q, body.handLink(ArmSide::kRight));
  for (int v : body.armVariables(ArmSide::kLeft)) EXPECT_EQ(jac.col(v).norm(), 0.0);
  for (int v : body.handVariables(ArmSide::kRight)) EXPECT_EQ(jac.col(v).norm(), 0.0);
  EXPECT_GT(jac.col(body.swivelVariable()).norm(), 0.1);
}

TEST(KinematicChain, AgreesWithTheTree) {
  const HumanBody body;
  const KinematicTree& tree = body.tree();
  const int torso = body.torsoLink(), hand = body.handLink(ArmSide::kLeft);
  const KinematicChain chain(tree, torso, hand);
  ASSERT_EQ(chain.dof(), 7);
  EXPECT_EQ(chain.variables(), body.armVariables(ArmSide::kLeft));
  Random rng(9);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = tree.randomConfiguration(rng);
    const Eigen::Isometry3d expected = tree.linkPose(q, torso).inverse() * tree.linkPose(q, hand);
    Eigen::Isometry3d pose;
    Eigen::Matrix<double, 6, Eigen::Dynamic> jac;
    chain.tipPoseAndJacobian(chain.fromTree(q), pose, jac);
    EXPECT_TRUE(pose.isApprox(expected, 1e-12));
    EXPECT_TRUE(chain.tipPose(chain.fromTree(q)).isApprox(expected, 1e-12));
    // The tree Jacobian in the root frame, rotated into the torso frame, restricted to the arm.
    const Eigen::MatrixXd full = tree.jacobian(q, hand);
    const Eigen::Matrix3d r = tree.linkPose(q, torso).linear().transpose();
    for (int k = 0; k < 7; ++k) {
      EXPECT_LT((r * full.block<3, 1>(0, chain.variables()[k]) - jac.block<3, 1>(0, k)).norm(),
                1e-12);
      EXPECT_LT((r * full.block<3, 1>(3, chain.variables()[k]) - jac.block<3, 1>(3, k)).norm(),
                1e-12);
    }
  }
  EXPECT_THROW(KinematicChain(tree, hand, torso), std::invalid_argument);
}

TEST(KinematicTree, LimitsDistanceAndInterpolation) {
  const KinematicTree tree = planarArm(0.4, 0.3);
  Random rng(1);
  for (int i = 0; i < 100; ++i) {
    const Eigen::VectorXd a = tree.randomConfiguration(rng), b = tree.randomConfiguration(rng),
                          c = tree.randomConfiguration(rng);
    ASSERT_TRUE(tree.withinLimits(a));
    EXPECT_DOUBLE_EQ(KinematicTree::distance(a, b), KinematicTree::distance(b, a));
    EXPECT_LE(KinematicTree::distance(a, c),
              KinematicTree::distance(a, b) + KinematicTree::distance(b, c) + 1e-12);
    EXPECT_EQ(KinematicTree::interpolate(a, b, 0.0), a);
    EXPECT_TRUE(KinematicTree::interpolate(a, b, 1.0).isApprox(b, 1e-15));
    EXPECT_TRUE(tree.withinLimits(KinematicTree::interpolate(a, b, 0.37)));
  }
  Eigen::VectorXd out(3);
  out << 0, 0, 0.5;
  EXPECT_FALSE(tree.withinLimits(out));
  EXPECT_TRUE(tree.withinLimits(out, 0.31));
  EXPECT_DOUBLE_EQ(tree.clampToLimits(out)[2], 0.2);
}

}  // namespace
}  // namespace intent::planner
