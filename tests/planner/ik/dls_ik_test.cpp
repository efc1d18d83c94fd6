#include "planner/ik/dls_ik.hpp"

#include <gtest/gtest.h>

#include "planner/common/random.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace intent::planner {
namespace {

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double orientationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

void expectRoundTrips(const KinematicChain& chain, double min_rate) {
  const DlsIk ik(chain);
  Random rng(5);
  int solved = 0;
  const int n = 300;
  const Eigen::VectorXd middle = 0.5 * (chain.lowerLimits() + chain.upperLimits());
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q0(chain.dof());
    for (int j = 0; j < chain.dof(); ++j)
      q0[j] = rng.uniform(chain.lowerLimits()[j], chain.upperLimits()[j]);
    const Eigen::Isometry3d target = chain.tipPose(q0);
    Eigen::VectorXd q;
    if (!ik.solve(target, middle, q).ok()) continue;
    ++solved;
    ASSERT_TRUE(chain.withinLimits(q));
    ASSERT_LT(positionError(chain.tipPose(q), target), 1e-9);
    ASSERT_LT(orientationError(chain.tipPose(q), target), 1e-9);
  }
  EXPECT_GE(solved, min_rate * n);
}

TEST(DlsIk, SolvesPumaPosesWithinLimits) {
  const KinematicTree tree = buildPumaTree(PumaParameters::puma560());
  expectRoundTrips(KinematicChain(tree, 0, tree.findLink("arm_flange")), 0.97);
}

TEST(DlsIk, SolvesHumanArmPosesWithinLimits) {
  const HumanArm arm{HumanArmParameters{}};
  expectRoundTrips(KinematicChain(arm.tree(), 0, arm.handLink()), 0.95);
}

TEST(DlsIk, IsDeterministicAndFailsCleanlyOutsideTheWorkspace) {
  const KinematicTree tree = buildPumaTree(PumaParameters::puma560());
  const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
  DlsIkOptions options;
  options.max_attempts = 5;
  const DlsIk ik(chain, options);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.5, 0, 0.6);
  Eigen::VectorXd q;
  DlsIkReport report;
  EXPECT_EQ(ik.solve(far, Eigen::VectorXd::Zero(6), q, &report).code, StatusCode::kNoSolution);
  EXPECT_EQ(report.attempts, 5);

  Eigen::VectorXd q0(6);
  q0 << 0.4, -1.0, 1.2, 0.3, -0.6, 1.0;
  Eigen::VectorXd a, b;
  ASSERT_TRUE(ik.solve(chain.tipPose(q0), Eigen::VectorXd::Zero(6), a).ok());
  ASSERT_TRUE(ik.solve(chain.tipPose(q0), Eigen::VectorXd::Zero(6), b).ok());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace intent::planner
