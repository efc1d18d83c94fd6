#include "planner/ik/robot_ik.hpp"

#include <gtest/gtest.h>

#include "planner/common/random.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace intent::planner {
namespace {

TEST(RobotIk, UsesTheClosedFormForPumaLikeArmsAndDlsOtherwise) {
  const KinematicTree puma = buildPumaTree(PumaParameters::puma560());
  PumaParameters offset_wrist = PumaParameters::puma560();
  offset_wrist.rows[4].a = 0.04;  // joints 4 and 5 no longer meet: no closed form
  const KinematicTree other = buildPumaTree(offset_wrist);
  for (const KinematicTree* tree : {&puma, &other}) {
    const KinematicChain chain(*tree, 0, tree->findLink("arm_flange"));
    const RobotIk ik(chain);
    EXPECT_EQ(ik.closedForm(), tree == &puma) << ik.fallbackReason();
    Random rng(12);
    int solved = 0;
    for (int i = 0; i < 100; ++i) {
      const Eigen::VectorXd q0 = tree->randomConfiguration(rng);
      const Eigen::Isometry3d target = chain.tipPose(q0);
      std::vector<Eigen::VectorXd> solutions;
      if (!ik.solveAll(target, tree->midConfiguration(), solutions).ok()) continue;
      ++solved;
      ASSERT_FALSE(solutions.empty());
      for (const Eigen::VectorXd& q : solutions) {
        ASSERT_TRUE(chain.withinLimits(q));
        ASSERT_LT((chain.tipPose(q).translation() - target.translation()).norm(), 1e-8);
      }
      if (!ik.closedForm()) {
        EXPECT_EQ(solutions.size(), 1u);
      }
    }
    EXPECT_GE(solved, 95);
  }
}

}  // namespace
}  // namespace intent::planner
