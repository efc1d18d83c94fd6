// ObjectPoseSpace::uniformRotationVector draws orientations uniformly over SO(3): the rotation
// angle of a Haar-uniform rotation has the CDF (theta - sin theta) / pi, and its axis is uniform
// on the sphere. A uniform draw from the rotation-vector box fails the angle test.

#include "planner/collision/object_pose_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace intent::planner {
namespace {

TEST(ObjectPoseSpace, UniformRotationVectorFollowsTheHaarMeasure) {
  Random random(11);
  constexpr int kSamples = 40000, kBins = 10;
  int angle_bins[kBins] = {}, positive_z = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector3d r = ObjectPoseSpace::uniformRotationVector(random);
    const double angle = r.norm();
    ASSERT_LE(angle, std::numbers::pi + 1e-12);
    ++angle_bins[std::min(kBins - 1, static_cast<int>(angle / std::numbers::pi * kBins))];
    positive_z += r.z() > 0;
  }
  auto cdf = [](double theta) { return (theta - std::sin(theta)) / std::numbers::pi; };
  for (int k = 0; k < kBins; ++k) {
    const double p = cdf(std::numbers::pi * (k + 1) / kBins) - cdf(std::numbers::pi * k / kBins);
    const double sigma = std::sqrt(p * (1 - p) / kSamples);
    EXPECT_NEAR(static_cast<double>(angle_bins[k]) / kSamples, p, 5 * sigma) << "bin " << k;
  }
  const double half_sigma = 0.5 / std::sqrt(static_cast<double>(kSamples));
  EXPECT_NEAR(static_cast<double>(positive_z) / kSamples, 0.5, 5 * half_sigma);
}

}  // namespace
}  // namespace intent::planner
