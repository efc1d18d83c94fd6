// Skinning maths: rest pose is the identity deformation; a bent joint moves vertices where
// a hand computation says; world transforms compose parent-first.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/assets/model.hpp"
#include "engine/assets/primitives.hpp"

namespace intent::engine {
namespace {

// Linear blend skinning on the CPU, written out independently of the shader.
Eigen::Vector3f skinVertex(const Mesh& mesh, size_t v, const std::vector<Eigen::Matrix4f>& joints) {
  Eigen::Vector4f p = Eigen::Vector4f::Zero();
  for (int k = 0; k < 4; ++k)
    p += mesh.weights[v][k] * joints[mesh.joints[v][k]] * mesh.positions[v].homogeneous();
  return p.head<3>();
}

TEST(Pose, RestPoseSkinsToTheBindShape) {
  const Model tube = makeSkinnedTube(0.05f, 1.0f);
  const Pose pose(tube);
  const auto joints = skinMatrices(tube.skins[0], pose.worldTransforms());
  for (const auto& m : joints) EXPECT_TRUE(m.isApprox(Eigen::Matrix4f::Identity(), 1e-6f));
}

TEST(Pose, BendingTheUpperJointMovesTheTipAsComputedByHand) {
  const Model tube = makeSkinnedTube(0.05f, 1.0f);
  Pose pose(tube);
  // Upper joint at z = 0.5; rotating it 90 degrees about +X swings +Z into -Y.
  pose.setLocalRotation(2, Eigen::Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> / 2,
                                                                Eigen::Vector3f::UnitX())));
  const auto joints = skinMatrices(tube.skins[0], pose.worldTransforms());
  const Mesh& mesh = tube.meshes[0];
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Eigen::Vector3f& p = mesh.positions[v];
    const Eigen::Vector3f q = skinVertex(mesh, v, joints);
    if (p.z() > 0.99f) {
      // Fully weighted to "upper": (x, y, 0.5 + d) -> (x, -d * 1 + ... ) exactly: y' = -(z - 0.5),
      // z' = 0.5 + y.
      EXPECT_NEAR(q.x(), p.x(), 1e-5f);
      EXPECT_NEAR(q.y(), -(p.z() - 0.5f), 1e-5f);
      EXPECT_NEAR(q.z(), 0.5f + p.y(), 1e-5f);
    } else if (p.z() < 0.19f) {
      EXPECT_TRUE(q.isApprox(p, 1e-6f));  // fully "lower": unmoved
    }
  }
}

TEST(Pose, WorldTransformsComposeParentFirst) {
  Model model;
  model.nodes.push_back({"a", -1, Eigen::Affine3f(Eigen::Translation3f(1, 0, 0))});
  model.nodes.push_back({"b", 0,
                         Eigen::Affine3f(Eigen::AngleAxisf(std::numbers::pi_v<float> / 2,
                                                           Eigen::Vector3f::UnitZ()))});
  model.nodes.push_back({"c", 1, Eigen::Affine3f(Eigen::Translation3f(1, 0, 0))});
  const auto world = Pose(model).worldTransforms();
  EXPECT_TRUE(world[2].translation().isApprox(Eigen::Vector3f(1, 1, 0), 1e-6f))
      << world[2].translation().transpose();
}

TEST(Pose, SetLocalRotationKeepsTranslationAndScale) {
  Model model;
  Eigen::Affine3f rest = Eigen::Translation3f(0, 2, 0) * Eigen::Scaling(3.0f);
  model.nodes.push_back({"scaled", -1, rest});
  Pose pose(model);
  const Eigen::Quaternionf q(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()));
  pose.setLocalRotation(0, q);
  EXPECT_TRUE(pose.local(0).translation().isApprox(Eigen::Vector3f(0, 2, 0)));
  EXPECT_TRUE(pose.local(0).linear().isApprox(q.toRotationMatrix() * 3.0f, 1e-5f));
}

}  // namespace
}  // namespace intent::engine
