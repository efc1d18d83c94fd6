#include "planner/ik/six_r_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/common/random.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace intent::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

double poseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() +
         Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

SixRIk makeSolver(const KinematicTree& tree) {
  const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
  SixRGeometry geometry;
  const Status status = extractSixRGeometry(chain, geometry);
  EXPECT_TRUE(status.ok()) << status.message;
  return SixRIk(geometry);
}

// A PUMA-like arm with other numbers: no zero offsets, a reversed joint 3 axis (alpha2 =
// 180 deg), a long tool.
PumaParameters oddArm() {
  PumaParameters p = PumaParameters::puma560();
  p.rows[1].a = 0.07;
  p.rows[1].d = 0.03;
  p.rows[2] = {M_PI, 0.52, -0.11, 0.3, -200 * kDeg, 200 * kDeg};
  p.rows[3].a = 0.05;
  p.rows[3].d = 0.38;
  p.rows[3].offset = -0.4;
  p.flange_offset_m = 0.21;
  return p;
}

TEST(SixRIk, RoundTripReturnsTheOriginalAndOnlyExactInLimitSolutions) {
  for (const PumaParameters& params : {PumaParameters::puma560(), oddArm()}) {
    const KinematicTree tree = buildPumaTree(params);
    const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
    const SixRIk ik = makeSolver(tree);
    Random rng(11);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::VectorXd q0 = tree.randomConfiguration(rng);
      const Eigen::Isometry3d target = chain.tipPose(q0);
      const Vector6d reference = Vector6d(tree.midConfiguration());
      SixRSolutions solutions;
      ik.solveAll(target, reference, solutions);
      ASSERT_GE(solutions.count, 1);
      ASSERT_LE(solutions.count, 8);
      double nearest = 1e9;
      for (int k = 0; k < solutions.count; ++k) {
        const Eigen::VectorXd q = solutions.q[k];
        ASSERT_TRUE(chain.withinLimits(q));
        ASSERT_LT(poseDistance(chain.tipPose(q), target), 1e-9) << "sample " << i;
        // Joint ranges wider than 2 pi (PUMA joint 6) make q and q +- 2 pi the same
        // solution; the solver returns the representative nearest the reference.
        double difference = 0;
        for (int j = 0; j < 6; ++j)
          difference = std::max(difference, std::abs(std::remainder(q[j] - q0[j], 2 * M_PI)));
        nearest = std::min(nearest, difference);
        if (k > 0) {
          ASSERT_LE((solutions.q[k - 1] - reference).norm(), (solutions.q[k] - reference).norm());
        }
      }
      // The posture the pose came from is among the answers.
      ASSERT_LT(nearest, 1e-6) << "sample " << i;
    }
  }
}

// Property: for arbitrary poses (most unreachable), whatever is returned is exact and
// within limits.
TEST(SixRIk, EveryReturnedSolutionIsExactAndWithinLimits) {
  const KinematicTree tree = buildPumaTree(oddArm());
  const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
  const SixRIk ik = makeSolver(tree);
  int answered = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random rng(seed);
    for (int i = 0; i < 200; ++i) {
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.translation() =
          Eigen::Vector3d(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-0.6, 1.8));
      target.linear() = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal())
                            .normalized()
                            .toRotationMatrix();
      SixRSolutions solutions;
      ik.solveAll(target, Vector6d::Zero(), solutions);
      answered += solutions.count > 0;
      for (int k = 0; k < solutions.count; ++k) {
        ASSERT_TRUE(chain.withinLimits(solutions.q[k]));
        ASSERT_LT(poseDistance(chain.tipPose(solutions.q[k]), target), 1e-9);
      }
    }
  }
  EXPECT_GT(answered, 100);  // the property is not vacuous
}

TEST(SixRIk, GenericPosesHaveEightSolutionsWithoutLimits) {
  PumaParameters p = PumaParameters::puma560();
  for (ModifiedDhRow& row : p.rows) {
    row.lower = -2 * M_PI;
    row.upper = 2 * M_PI;
  }
  const KinematicTree tree = buildPumaTree(p);
  const SixRIk ik = makeSolver(tree);
  const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
  Eigen::VectorXd q0(6);
  q0 << 0.3, -0.7, 0.9, 0.4, 0.8, -0.5;
  SixRSolutions solutions;
  ik.solveAll(chain.tipPose(q0), Vector6d::Zero(), solutions);
  EXPECT_EQ(solutions.count, 8);
  for (int k = 0; k < solutions.count; ++k)
    EXPECT_LT(poseDistance(chain.tipPose(solutions.q[k]), chain.tipPose(q0)), 1e-9);
}

// Wrist centre on joint 1's axis (possible when the shoulder offset d3 is zero): q1 is free,
// the solver keeps the reference's and still reaches the pose.
TEST(SixRIk, ShoulderSingularityKeepsTheReferenceQ1) {
  PumaParameters p = PumaParameters::puma560();
  p.rows[2].d = 0.0;
  const KinematicTree tree = buildPumaTree(p);
  const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
  const SixRIk ik = makeSolver(tree);
  // Joint 2 at -90 deg raises the upper arm; find the joint 3 angle that puts the wrist
  // centre on the vertical axis (x = 0) by bisection.
  Eigen::VectorXd q0(6);
  q0 << 0.0, -M_PI / 2, 0.0, 0.3, 0.5, 0.2;
  const auto wrist_x = [&](double q3) {
    Eigen::VectorXd q = q0;
    q[2] = q3;
    return tree.linkPose(q, tree.findLink("arm_link4")).translation().x();
  };
  double lo = 0.0, hi = 0.0;
  for (double q3 = tree.lowerLimits()[2]; q3 < tree.upperLimits()[2]; q3 += 0.01) {
    if (wrist_x(q3) * wrist_x(q3 + 0.01) <= 0) {
      lo = q3;
      hi = q3 + 0.01;
      break;
    }
  }
  ASSERT_LT(lo, hi);
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (wrist_x(lo) * wrist_x(mid) <= 0 ? hi : lo) = mid;
  }
  q0[2] = 0.5 * (lo + hi);
  const Eigen::Vector3d wrist = tree.linkPose(q0, tree.findLink("arm_link4")).translation();
  ASSERT_LT(std::hypot(wrist.x(), wrist.y()), 1e-9);
  Vector6d reference = Vector6d::Zero();
  reference[0] = 0.7;
  SixRSolutions solutions;
  ik.solveAll(chain.tipPose(q0), reference, solutions);
  ASSERT_GE(solutions.count, 1);
  EXPECT_NEAR(solutions.q[0][0], 0.7, 1e-12);
  EXPECT_LT(poseDistance(chain.tipPose(solutions.q[0]), chain.tipPose(q0)), 1e-9);
}

TEST(SixRIk, ReportsUnreachableAndLimitViolations) {
  const KinematicTree tree = buildPumaTree(PumaParameters::puma560());
  const SixRIk ik = makeSolver(tree);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0, 0.5);
  Vector6d q;
  EXPECT_EQ(ik.solve(far, Vector6d::Zero(), q).code, StatusCode::kUnreachable);
  // Reached only with q1 = 180 deg (outside +-160) or elbow configurations out of range.
  PumaParameters narrow = PumaParameters::puma560();
  narrow.rows[0].lower = -10 * kDeg;
  narrow.rows[0].upper = 10 * kDeg;
  const KinematicTree narrow_tree = buildPumaTree(narrow);
  const SixRIk narrow_ik = makeSolver(narrow_tree);
  Eigen::Isometry3d behind = Eigen::Isometry3d::Identity();
  behind.translation() = Eigen::Vector3d(-0.5, -0.4, 0.5);
  EXPECT_EQ(narrow_ik.solve(behind, Vector6d::Zero(), q).code, StatusCode::kJointLimits);
}

TEST(SixRIk, RejectsChainsOfAnotherForm) {
  SixRGeometry geometry;
  // The 7-DOF human arm.
  const HumanArm arm{HumanArmParameters{}};
  EXPECT_EQ(extractSixRGeometry(KinematicChain(arm.tree(), 0, arm.handLink()), geometry).code,
            StatusCode::kInvalidInput);
  // A 6R arm whose wrist axes do not meet (an offset between joints 4 and 5).
  PumaParameters p = PumaParameters::puma560();
  p.rows[4].a = 0.05;
  const KinematicTree tree = buildPumaTree(p);
  const Status status =
      extractSixRGeometry(KinematicChain(tree, 0, tree.findLink("arm_flange")), geometry);
  EXPECT_EQ(status.code, StatusCode::kInvalidInput);
  EXPECT_NE(status.message.find("wrist"), std::string::npos);
}

}  // namespace
}  // namespace intent::planner
