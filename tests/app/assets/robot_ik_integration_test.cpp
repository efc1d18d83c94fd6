// The shipped arm6.urdf through the project's own URDF loader and robot IK: the planner's
// closed-form 6R solver must recognise it as PUMA-like (spherical wrist) and recover random
// reachable tool poses, and the gripper's fingers are separate joints outside the arm chain.
#include <gtest/gtest.h>

#include "app/urdf.hpp"
#include "planner/common/random.hpp"
#include "planner/ik/robot_ik.hpp"
#include "planner/kinematics/kinematic_chain.hpp"

namespace intent::asset_test {
namespace {

TEST(Arm6Ik, ClosedFormSolverAcceptsTheArmAndRecoversRandomPoses) {
  const app::UrdfRobot robot =
      app::parseUrdfFile(std::string(INTENT_SOURCE_DIR) + "/assets/robots/arm6/arm6.urdf");
  const planner::KinematicTree tree = app::toKinematicTree(robot);
  const planner::KinematicChain chain(tree, tree.findLink("base_link"), tree.findLink("tool"));
  ASSERT_EQ(chain.dof(), 6);  // the finger joints are not on the base -> tool chain
  const planner::RobotIk ik(chain);
  ASSERT_TRUE(ik.closedForm()) << ik.fallbackReason();

  planner::Random random(42);
  int solved = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i)
      q[i] = random.uniform(0.9 * chain.lowerLimits()[i], 0.9 * chain.upperLimits()[i]);
    const Eigen::Isometry3d target = chain.tipPose(q);
    std::vector<Eigen::VectorXd> solutions;
    if (!ik.solveAll(target, Eigen::VectorXd::Zero(6), solutions)) continue;
    bool reached = false;
    for (const auto& s : solutions) {
      const Eigen::Isometry3d got = chain.tipPose(s);
      const double dp = (got.translation() - target.translation()).norm();
      const double dr = Eigen::AngleAxisd(got.linear().transpose() * target.linear()).angle();
      reached = reached || (dp < 1e-6 && dr < 1e-6);
    }
    solved += reached ? 1 : 0;
  }
  // Every pose came from a configuration inside the limits, so a solution exists.
  EXPECT_EQ(solved, trials);
}

}  // namespace
}  // namespace intent::asset_test
