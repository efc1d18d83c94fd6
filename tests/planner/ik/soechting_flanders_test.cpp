#include "planner/ik/soechting_flanders.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace intent::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The published example (REFERENCE §1): target (0, 50, 0) cm.
TEST(SoechtingFlanders, PointingInTheDarkExample) {
  const ArmAngles a = soechtingFlanders(Eigen::Vector3d(0, 0.5, 0));
  EXPECT_NEAR(a.theta / kDeg, 51.0, 1e-9);
  EXPECT_NEAR(a.eta / kDeg, 13.2, 1e-9);
  EXPECT_NEAR(a.beta / kDeg, 66.4, 1e-9);
  EXPECT_NEAR(a.alpha / kDeg, -10.0, 1e-9);
  // Elbow flexion = angle between upper arm and forearm, ~66 deg.
  const double flexion = std::acos(upperArmDirection(a).dot(forearmDirection(a)));
  EXPECT_NEAR(flexion / kDeg, 66.0, 1.0);
}

TEST(SoechtingFlanders, AccuratePointingSet) {
  // theta = -6.7 + 1.09 R + 1.10 psi, etc., at R = 50 cm, chi = psi = 0.
  const ArmAngles a =
      soechtingFlanders(Eigen::Vector3d(0, 0.5, 0), SoechtingFlandersSet::kAccuratePointing);
  EXPECT_NEAR(a.theta / kDeg, -6.7 + 54.5, 1e-9);
  EXPECT_NEAR(a.beta / kDeg, 47.6 + 16.5, 1e-9);
  EXPECT_NEAR(a.eta / kDeg, 67.7 - 34.0, 1e-9);
  EXPECT_NEAR(a.alpha / kDeg, -11.5, 1e-9);
}

TEST(SoechtingFlanders, SphericalCoordinatesOfTheTarget) {
  // 45 deg azimuth outward, 30 deg elevation, R = 40 cm.
  const double r = 0.4, chi = 45 * kDeg, psi = 30 * kDeg;
  const Eigen::Vector3d target(r * std::cos(psi) * std::sin(chi), r * std::cos(psi) * std::cos(chi),
                               r * std::sin(psi));
  const ArmAngles a = soechtingFlanders(target);
  EXPECT_NEAR(a.theta / kDeg, -4.0 + 1.10 * 40 + 0.90 * 30, 1e-9);
  EXPECT_NEAR(a.beta / kDeg, 39.4 + 0.54 * 40 - 1.06 * 30, 1e-9);
  EXPECT_NEAR(a.eta / kDeg, 13.2 + 0.86 * 45 + 0.11 * 30, 1e-9);
  EXPECT_NEAR(a.alpha / kDeg, -10.0 + 1.08 * 45 - 0.35 * 30, 1e-9);
}

// With beta measured from straight up, the model's wrist lands near the target
// (REFERENCE §1 measured a median of 8.8 cm for 30/30 cm segments).
TEST(SoechtingFlanders, ModelWristLandsWithinCentimetresOfTheTarget) {
  std::vector<double> errors;
  for (double x = -0.1; x <= 0.3; x += 0.1)
    for (double y = 0.2; y <= 0.5; y += 0.1)
      for (double z = -0.2; z <= 0.2; z += 0.1) {
        const Eigen::Vector3d target(x, y, z);
        if (target.norm() > 0.55 || target.norm() < 0.25) continue;
        const ArmAngles a = soechtingFlanders(target);
        const Eigen::Vector3d wrist = 0.3 * upperArmDirection(a) + 0.3 * forearmDirection(a);
        errors.push_back((wrist - target).norm());
      }
  std::sort(errors.begin(), errors.end());
  ASSERT_FALSE(errors.empty());
  EXPECT_LT(errors[errors.size() / 2], 0.15);
}

}  // namespace
}  // namespace intent::planner
