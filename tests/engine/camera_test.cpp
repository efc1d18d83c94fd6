#include "engine/render/camera.hpp"

#include <gtest/gtest.h>

namespace intent::engine {
namespace {

Eigen::Vector3f toNdc(const Eigen::Matrix4f& clip_from_world, const Eigen::Vector3f& p) {
  const Eigen::Vector4f c = clip_from_world * p.homogeneous();
  return c.head<3>() / c.w();
}

TEST(Camera, LooksDownMinusZAtTheTargetWithWorldZUp) {
  Camera camera;
  camera.position = {2, -3, 1.5f};
  camera.look_at = {0, 0, 1};
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector4f target = view * camera.look_at.homogeneous();
  EXPECT_NEAR(target.x(), 0, 1e-5f);
  EXPECT_NEAR(target.y(), 0, 1e-5f);
  EXPECT_NEAR(target.z(), -(camera.look_at - camera.position).norm(), 1e-5f);
  // A point above the target appears above it on screen.
  EXPECT_GT((view * Eigen::Vector4f(0, 0, 2, 1)).y(), 0);
}

TEST(Camera, ProjectionMapsNearAndFarToTheDepthRange) {
  Camera camera;
  camera.near_m = 0.1f;
  camera.far_m = 50;
  const Eigen::Matrix4f p = camera.projection(16.0f / 9.0f);
  const auto depth = [&](float z) {
    const Eigen::Vector4f c = p * Eigen::Vector4f(0, 0, -z, 1);
    return c.z() / c.w();
  };
  EXPECT_NEAR(depth(0.1f), -1, 1e-5f);
  EXPECT_NEAR(depth(50), 1, 1e-4f);
}

TEST(Camera, DefaultFramingKeepsTheWholeBoxInView) {
  const Eigen::AlignedBox3f box(Eigen::Vector3f(-0.3f, -0.8f, 0),
                                Eigen::Vector3f(1.4f, 0.6f, 1.8f));
  for (const float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
    const Camera camera = frameBounds(box, aspect);
    const Eigen::Matrix4f clip = camera.projection(aspect) * camera.view();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3f ndc =
          toNdc(clip, box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
      EXPECT_LE(ndc.head<2>().cwiseAbs().maxCoeff(), 1.0f)
          << "aspect " << aspect << " corner " << c;
      EXPECT_GT(ndc.z(), -1.0f);
      EXPECT_LT(ndc.z(), 1.0f);
    }
  }
}

}  // namespace
}  // namespace intent::engine
