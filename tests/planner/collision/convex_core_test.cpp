// convexPlanes / reachesDeeperThan: the penetration measure of allowed contacts, against
// geometry whose overlap is known exactly - including the deep overlaps of a finely tessellated
// sphere that FCL 0.7's per-triangle contact depths report as about 1 mm (docs/planning.md).

#include "planner/collision/convex_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace intent::planner {
namespace {

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

// A UV sphere of `rings` x 2 rings quads (closed, outward triangles).
TriangleMesh sphere(double radius, int rings) {
  TriangleMesh mesh{"sphere", {}, {}};
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j < 2 * rings; ++j) {
      const double theta = std::numbers::pi * i / rings, phi = std::numbers::pi * j / rings;
      mesh.vertices.emplace_back(radius * std::sin(theta) * std::cos(phi),
                                 radius * std::sin(theta) * std::sin(phi),
                                 radius * std::cos(theta));
    }
  }
  auto id = [&](int i, int j) { return i * 2 * rings + (j % (2 * rings)); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < 2 * rings; ++j) {
      mesh.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return mesh;
}

TEST(ConvexCore, PlanesOfConvexMeshesOnly) {
  const auto box = convexPlanes(makeBoxMesh("b", {0.1, 0.2, 0.3}));
  ASSERT_TRUE(box);
  EXPECT_EQ(box->planes.size(), 6u);  // two triangles per face, one plane
  EXPECT_NEAR(box->radius_m, 0.5 * std::sqrt(0.01 + 0.04 + 0.09), 1e-12);
  const auto capsule = convexPlanes(makeCapsuleMesh("c", 0.01, 0.05, 8));
  ASSERT_TRUE(capsule);
  EXPECT_EQ(capsule->planes.size(), 8u + 16u);  // 8 sides, 8 triangles per cap
  // An L of two boxes is concave.
  TriangleMesh l_shape = makeBoxMesh("l", {0.1, 0.1, 0.1});
  const TriangleMesh second = makeBoxMesh("x", {0.1, 0.1, 0.1});
  for (const auto& t : second.triangles) {
    l_shape.triangles.emplace_back(t + Eigen::Vector3i::Constant(8));
  }
  for (const auto& v : second.vertices)
    l_shape.vertices.push_back(v + Eigen::Vector3d(0.1, 0.05, 0));
  EXPECT_FALSE(convexPlanes(l_shape));
  // Too many triangles for the test.
  EXPECT_FALSE(convexPlanes(sphere(0.1, 8), 10));
}

TEST(ConvexCore, BoxSunkIntoATableReachesItsDepth) {
  const auto table = convexPlanes(makeBoxMesh("table", {1.0, 1.0, 0.04}));
  ASSERT_TRUE(table);
  const TriangleMesh object = makeBoxMesh("object", {0.1, 0.05, 0.04});
  const Eigen::Isometry3d table_pose = at({0, 0, -0.02});  // top at z = 0
  for (double sink : {0.0, 0.0005, 0.0009, 0.0011, 0.005}) {
    const Eigen::Isometry3d pose = at({0.1, 0.2, 0.02 - sink});
    EXPECT_EQ(reachesDeeperThan(*table, table_pose, object, pose, 0.001), sink > 0.001) << sink;
  }
  // Rotated: a 45 deg yaw changes nothing; a tilt sinks the lowest edge deeper.
  Eigen::Isometry3d yawed = at({0.0, 0.0, 0.02 - 0.0005});
  yawed.linear() = Eigen::AngleAxisd(0.785, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(reachesDeeperThan(*table, table_pose, object, yawed, 0.001));
  Eigen::Isometry3d tilted = yawed;
  tilted.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // Lowest edge: 0.025 sin 0.1 + 0.02 cos 0.1 - 0.0195 below the centre... sunk ~2.4 mm.
  EXPECT_TRUE(reachesDeeperThan(*table, table_pose, object, tilted, 0.001));
}

TEST(ConvexCore, ThinPlateThroughACubeIsDeep) {
  // A 2 mm plate has no 1 mm core, but it reaches 5 mm into a 1 cm cube it cuts in half.
  const TriangleMesh plate = makeBoxMesh("plate", {0.002, 1.0, 1.0});
  const auto cube = convexPlanes(makeBoxMesh("cube", {0.01, 0.01, 0.01}));
  ASSERT_TRUE(cube);
  EXPECT_TRUE(reachesDeeperThan(*cube, at({0, 0, 0}), plate, at({0, 0, 0}), 0.001));
  EXPECT_TRUE(reachesDeeperThan(*cube, at({0.0035, 0, 0}), plate, at({0, 0, 0}), 0.001));
  // The plate 0.5 mm into the cube's face.
  EXPECT_FALSE(reachesDeeperThan(*cube, at({0.0055, 0, 0}), plate, at({0, 0, 0}), 0.001));
}

TEST(ConvexCore, FinelyTessellatedSphereDeepInABoxIsDeep) {
  // FCL 0.7 reports ~1.2 mm for this 1.5 cm overlap (its depths are per triangle pair).
  const TriangleMesh ball = sphere(0.01, 24);
  const auto table = convexPlanes(makeBoxMesh("table", {1.0, 1.0, 0.04}));
  ASSERT_TRUE(table);
  const Eigen::Isometry3d table_pose = at({0, 0, -0.02});
  EXPECT_TRUE(reachesDeeperThan(*table, table_pose, ball, at({0, 0, 0.01 - 0.015}), 0.001));
  EXPECT_TRUE(reachesDeeperThan(*table, table_pose, ball, at({0, 0, 0.01 - 0.002}), 0.001));
  EXPECT_FALSE(reachesDeeperThan(*table, table_pose, ball, at({0, 0, 0.01 - 0.0005}), 0.001));
}

}  // namespace
}  // namespace intent::planner
