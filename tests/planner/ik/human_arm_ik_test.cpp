#include "planner/ik/human_arm_ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "planner/common/random.hpp"

namespace intent::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

HumanArm makeArm(ArmSide side) {
  const double x = side == ArmSide::kRight ? 0.18 : -0.18;
  Eigen::Isometry3d shoulder = Eigen::Isometry3d::Identity();
  shoulder.translation() = Eigen::Vector3d(x, 0.02, 1.3);
  return HumanArm(HumanArmParameters::fromStature(1.75, side, shoulder));
}

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double orientationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(HumanArmIk, RoundTripOnRandomInLimitPostures) {
  for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const HumanArm arm = makeArm(side);
    const HumanArmIk ik(arm);
    Random rng(42);
    int solved = 0, reachable = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      // In limits: the box and the humeral twist (HumanArmLimits).
      Eigen::VectorXd q0 = arm.tree().randomConfiguration(rng);
      while (!arm.withinLimits(q0)) q0 = arm.tree().randomConfiguration(rng);
      const Eigen::Isometry3d target = arm.handPose(q0);
      HumanArmIkSolution solution;
      const Status status = ik.solve(target, solution);
      ++reachable;
      if (!status.ok()) continue;
      ++solved;
      ASSERT_TRUE(arm.withinLimits(solution.q)) << "sample " << i;
      const Eigen::Isometry3d reached = arm.handPose(solution.q);
      ASSERT_LT(positionError(reached, target), 1e-8);
      ASSERT_LT(orientationError(reached, target), 1e-8);
    }
    // Every target came from an in-limit posture, so nearly all must be solved.
    EXPECT_GE(solved, 0.999 * reachable) << (side == ArmSide::kRight ? "right" : "left");
  }
}

// The model's published example (REFERENCE §1): wrist at (0, 50, 0) cm.
TEST(HumanArmIk, PublishedExampleGivesTheModelsElbow) {
  HumanArmParameters p;
  p.upper_arm_length_m = 0.30;
  p.forearm_length_m = 0.30;
  const HumanArm arm(p);
  const HumanArmIk ik(arm);
  HumanArmIkSolution solution;
  ASSERT_TRUE(ik.solvePosition(Eigen::Vector3d(0, 0.5, 0), solution).ok());
  EXPECT_NEAR(solution.model_angles.theta / kDeg, 51.0, 1e-9);
  EXPECT_NEAR(solution.model_angles.eta / kDeg, 13.2, 1e-9);
  EXPECT_NEAR(solution.model_angles.beta / kDeg, 66.4, 1e-9);
  EXPECT_NEAR(solution.model_angles.alpha / kDeg, -10.0, 1e-9);
  // The exact elbow flexion for D = 50 cm with 30/30 cm segments (law of cosines).
  const double elbow = M_PI - std::acos((0.09 + 0.09 - 0.25) / (2 * 0.09));
  EXPECT_NEAR(solution.q[HumanArm::kElbowFlexion], elbow, 1e-12);
  // The wrist lands exactly, and the elbow is the swivel-circle point nearest the model's.
  Eigen::VectorXd q = solution.q;
  EXPECT_LT((arm.handPose(q).translation() - Eigen::Vector3d(0, 0.5, 0)).norm(), 1e-12);
  const ArmAngles got = arm.armAngles(q);
  EXPECT_NEAR(got.eta / kDeg, 13.2, 6.0);
  EXPECT_NEAR(got.theta / kDeg, 51.0, 10.0);
}

TEST(HumanArmIk, LeftArmMirrorsRightArm) {
  const HumanArm right = makeArm(ArmSide::kRight), left = makeArm(ArmSide::kLeft);
  const HumanArmIk right_ik(right), left_ik(left);
  Random rng(7);
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(0, 0) = -1;
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q0 = right.tree().randomConfiguration(rng);
    const Eigen::Isometry3d target = right.handPose(q0);
    // Mirror the whole pose about the body's mid-sagittal plane (x -> -x).
    Eigen::Isometry3d mirrored;
    mirrored.matrix() = mirror * target.matrix() * mirror;
    HumanArmIkSolution a, b;
    const bool ok_right = right_ik.solve(target, a).ok();
    const bool ok_left = left_ik.solve(mirrored, b).ok();
    ASSERT_EQ(ok_right, ok_left);
    if (ok_right) {
      EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(HumanArmIk, IsDeterministic) {
  const HumanArm arm = makeArm(ArmSide::kRight);
  const HumanArmIk ik(arm);
  Random rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Isometry3d target = arm.handPose(arm.tree().randomConfiguration(rng));
    HumanArmIkSolution a, b;
    const Status sa = ik.solve(target, a), sb = ik.solve(target, b);
    ASSERT_EQ(sa.code, sb.code);
    if (sa.ok()) {
      ASSERT_EQ(a.q, b.q);
    }
  }
}

// The arm's redundancy on request (solveAtSwivel): for in-limit postures q0 of either arm, the
// answer at q0's own swivel angle (swivelOf) reaches q0's hand pose exactly and puts the elbow
// where asked - it is q0's posture (the elbow and the hand fix every joint up to the shoulder's
// Euler branch, so the elbow and the hand pose are compared). At the model's swivel angle it is
// solve()'s answer, bit for bit.
TEST(HumanArmIk, SolveAtSwivelPutsTheElbowWhereAsked) {
  for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const HumanArm arm = makeArm(side);
    const HumanArmIk ik(arm);
    Random rng(11);
    int solved = 0, tried = 0, placed = 0;
    for (int i = 0; i < 500; ++i) {
      Eigen::VectorXd q0 = arm.tree().randomConfiguration(rng);
      while (!arm.withinLimits(q0)) q0 = arm.tree().randomConfiguration(rng);
      const Eigen::Isometry3d target = arm.handPose(q0);
      const double phi = ik.swivelOf(q0, target);
      HumanArmIkSolution at;
      ++tried;
      if (!ik.solveAtSwivel(target, phi, at).ok()) continue;
      ++solved;
      ASSERT_TRUE(arm.withinLimits(at.q)) << "sample " << i;
      const Eigen::Isometry3d reached = arm.handPose(at.q);
      ASSERT_LT(positionError(reached, target), 1e-8) << "sample " << i;
      ASSERT_LT(orientationError(reached, target), 1e-8) << "sample " << i;
      // The elbow where asked: 1e-6 rad of swivel is 0.3 um of elbow on a 0.3 m upper arm.
      placed += std::abs(std::remainder(ik.swivelOf(at.q, target) - phi, 2 * M_PI)) < 1e-6 &&
                std::abs(at.swivel_rad - phi) < 1e-9;
      // At the model's swivel: solve()'s answer.
      HumanArmIkSolution natural, again;
      if (ik.solve(target, natural).ok()) {
        ASSERT_TRUE(ik.solveAtSwivel(target, natural.model_swivel_rad, again).ok());
        ASSERT_EQ(again.q, natural.q) << "sample " << i;
      }
    }
    // q0 itself is an answer at its swivel, so nearly every target must be solved, with the
    // elbow at q0's.
    EXPECT_GE(solved, 0.99 * tried) << (side == ArmSide::kRight ? "right" : "left");
    EXPECT_GE(placed, 0.99 * solved) << (side == ArmSide::kRight ? "right" : "left");
  }
}

// Other swivel angles move the elbow round its circle and keep the hand where asked: the
// redundancy an obstacle-avoiding caller uses (GraspAssigner's alternatives, 30 and 60 degrees
// either way).
TEST(HumanArmIk, SolveAtSwivelMovesTheElbowAndKeepsTheHand) {
  const HumanArm arm = makeArm(ArmSide::kRight);
  const HumanArmIk ik(arm);
  Random rng(5);
  int moved = 0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd q0 = arm.tree().randomConfiguration(rng);
    while (!arm.withinLimits(q0)) q0 = arm.tree().randomConfiguration(rng);
    const Eigen::Isometry3d target = arm.handPose(q0);
    HumanArmIkSolution natural;
    if (!ik.solve(target, natural).ok()) continue;
    for (double offset : {30 * kDeg, -30 * kDeg, 60 * kDeg, -60 * kDeg}) {
      HumanArmIkSolution other;
      if (!ik.solveAtSwivel(target, natural.swivel_rad + offset, other).ok()) continue;
      ASSERT_LT(positionError(arm.handPose(other.q), target), 1e-8);
      ASSERT_LT(orientationError(arm.handPose(other.q), target), 1e-8);
      ASSERT_TRUE(arm.withinLimits(other.q));
      // Where the limits allow the asked angle itself (no sweep), the elbow is there.
      if (other.swivel_candidates == 1) {
        ASSERT_NEAR(std::remainder(other.swivel_rad - natural.swivel_rad - offset, 2 * M_PI),
                    0.0, 1e-9);
        ++moved;
      }
    }
  }
  EXPECT_GT(moved, 100);
}

TEST(HumanArmIk, ReportsUnreachableTargets) {
  const HumanArm arm = makeArm(ArmSide::kRight);
  const HumanArmIk ik(arm);
  Eigen::Isometry3d far = arm.parameters().parent_from_shoulder;
  far.translation() += Eigen::Vector3d(0, 0.7, 0);  // beyond 0.326 + 0.256 m
  HumanArmIkSolution solution;
  EXPECT_EQ(ik.solve(far, solution).code, StatusCode::kUnreachable);
  // Closer than the 150 deg elbow flexion allows.
  Eigen::Isometry3d near = arm.parameters().parent_from_shoulder;
  near.translation() += Eigen::Vector3d(0, 0.1, 0);
  EXPECT_EQ(ik.solve(near, solution).code, StatusCode::kJointLimits);
}

// A hand bent back towards the shoulder needs more wrist deflection than the limits give
// at every swivel angle: the IK says so instead of answering outside the limits.
TEST(HumanArmIk, InfeasibleHandOrientationIsAJointLimitFailure) {
  const HumanArm arm(
      HumanArmParameters::fromStature(1.75, ArmSide::kRight, Eigen::Isometry3d::Identity()));
  const HumanArmIk ik(arm);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.1, 0.4, 0.0);
  // The fingers (hand -z) point from the wrist back at the shoulder.
  const Eigen::Vector3d fingers = -target.translation().normalized();
  target.linear() =
      Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), fingers).toRotationMatrix();
  HumanArmIkSolution solution;
  const Status status = ik.solve(target, solution);
  EXPECT_EQ(status.code, StatusCode::kJointLimits) << status.message;
  EXPECT_GT(solution.swivel_candidates, 100);  // the whole swivel circle was tried
  // The same position with the hand continuing the forearm's line is fine.
  target.linear() =
      Eigen::Quaterniond::FromTwoVectors(-Eigen::Vector3d::UnitZ(), -fingers).toRotationMatrix();
  EXPECT_TRUE(ik.solve(target, solution).ok());
}

// Property: whatever the target, an answer is exact and within limits.
TEST(HumanArmIk, EveryAnswerIsWithinLimits) {
  const HumanArm arm = makeArm(ArmSide::kLeft);
  const HumanArmIk ik(arm);
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Random rng(seed);
    for (int i = 0; i < 100; ++i) {
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.translation() =
          arm.parameters().parent_from_shoulder.translation() +
          Eigen::Vector3d(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));
      target.linear() = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal())
                            .normalized()
                            .toRotationMatrix();
      HumanArmIkSolution solution;
      if (!ik.solve(target, solution).ok()) continue;
      ++solved;
      ASSERT_TRUE(arm.withinLimits(solution.q));
      ASSERT_LT(positionError(arm.handPose(solution.q), target), 1e-8);
      ASSERT_LT(orientationError(arm.handPose(solution.q), target), 1e-8);
    }
  }
  // Not vacuous: the checks above ran on enough answers. Random orientations make most targets
  // unreachable within the wrist's limits: 123 of the 2000 are solved with these seeds since the
  // humeral limits bound the anatomical twist (omega - eta; 156 when they bounded omega, Dec
  // 2026); the floor leaves room for small changes in the IK and catches one that stops answering.
  EXPECT_GE(solved, 110) << "of 2000 random targets";
}

// Fit y(t) = c + a cos t + b sin t; returns R^2 and the phase atan2(b, a).
struct SineFit {
  double r2 = 0, phase = 0, amplitude = 0;
};
SineFit fitSine(const std::vector<double>& t, const std::vector<double>& y) {
  Eigen::MatrixXd a(t.size(), 3);
  Eigen::VectorXd b(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    a.row(i) << 1.0, std::cos(t[i]), std::sin(t[i]);
    b[i] = y[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const double mean = b.mean();
  const double total = (b.array() - mean).square().sum();
  const double residual = (a * c - b).squaredNorm();
  return {1.0 - residual / total, std::atan2(c[2], c[1]), std::hypot(c[1], c[2])};
}

// Soechting & Terzuolo (REFERENCE §3): for wrist circles in planes of elevation 0-45 deg
// the four arm angles vary close to sinusoidally, upper-arm and forearm elevation in
// anti-phase.
TEST(HumanArmIk, CircularWristPathsGiveSinusoidalAnglesInAntiPhase) {
  const HumanArm arm(
      HumanArmParameters::fromStature(1.75, ArmSide::kRight, Eigen::Isometry3d::Identity()));
  const HumanArmIk ik(arm);
  const Eigen::Vector3d centre(0.05, 0.38, -0.12);  // in front of the shoulder, below it
  const double radius = 0.08;
  for (double elevation_deg : {0.0, 15.0, 30.0, 45.0}) {
    // The plane holds the shoulder line (x) and a direction tilted from vertical (z)
    // towards forward by the elevation: 0 = the frontal plane.
    const double e = elevation_deg * kDeg;
    const Eigen::Vector3d in_plane_1 = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d in_plane_2(0, std::sin(e), std::cos(e));
    std::vector<double> t, theta, eta, beta, alpha;
    for (int k = 0; k < 72; ++k) {
      const double s = 2 * M_PI * k / 72;
      const Eigen::Vector3d wrist =
          centre + radius * (std::cos(s) * in_plane_1 + std::sin(s) * in_plane_2);
      HumanArmIkSolution solution;
      ASSERT_TRUE(ik.solvePosition(wrist, solution).ok()) << elevation_deg << " " << k;
      const ArmAngles angles = arm.armAngles(solution.q);
      t.push_back(s);
      theta.push_back(angles.theta);
      eta.push_back(angles.eta);
      beta.push_back(angles.beta);
      alpha.push_back(angles.alpha);
    }
    const SineFit ft = fitSine(t, theta), fe = fitSine(t, eta), fb = fitSine(t, beta),
                  fa = fitSine(t, alpha);
    EXPECT_GE(ft.r2, 0.9) << "theta, plane elevation " << elevation_deg;
    EXPECT_GE(fe.r2, 0.9) << "eta, plane elevation " << elevation_deg;
    EXPECT_GE(fb.r2, 0.9) << "beta, plane elevation " << elevation_deg;
    EXPECT_GE(fa.r2, 0.9) << "alpha, plane elevation " << elevation_deg;
    const double phase = std::abs(std::remainder(ft.phase - fb.phase, 2 * M_PI)) / kDeg;
    EXPECT_NEAR(phase, 180.0, 30.0) << "plane elevation " << elevation_deg;
    std::printf(
        "plane %4.0f deg: R^2 theta %.3f eta %.3f beta %.3f alpha %.3f; theta-beta %.1f deg\n",
        elevation_deg, ft.r2, fe.r2, fb.r2, fa.r2, phase);
  }
}

}  // namespace
}  // namespace intent::planner
