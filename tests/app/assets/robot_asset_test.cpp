// Import tests of assets/robots/arm6: urdfdom parses it; 6 revolute arm joints plus a 3-DOF
// gripper (Koga et al. 1994, §5: "six revolute joints ... a 3-DOF end-effector"); limits;
// PUMA 560 geometry (Craig: a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m) with a
// spherical wrist; the zero ("vertical") configuration stands straight up; every link's
// visual and collision meshes load with assimp and the collision meshes are closed.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

class RobotAsset : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = urdf::parseURDFFile(assetPath("robots/arm6/arm6.urdf"));
    ASSERT_TRUE(model_);
    limits_ = YAML::LoadFile(assetPath("robots/arm6/arm6.limits.yaml"));
  }
  // World pose of a link at the zero configuration.
  Isometry3d linkPose(const std::string& name) const {
    Isometry3d t = Isometry3d::Identity();
    for (auto link = model_->getLink(name); link && link->parent_joint; link = link->getParent()) {
      const urdf::Pose& p = link->parent_joint->parent_to_joint_origin_transform;
      Isometry3d j = Isometry3d::Identity();
      j.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
      j.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                       .toRotationMatrix();
      t = j * t;
    }
    return t;
  }
  // A joint's axis as a world line (point, direction) at the zero configuration.
  std::pair<Vector3d, Vector3d> axisLine(const std::string& joint) const {
    const auto j = model_->getJoint(joint);
    const Isometry3d child = linkPose(j->child_link_name);
    return {child.translation(), child.linear() * Vector3d(j->axis.x, j->axis.y, j->axis.z)};
  }
  static double lineDistance(const std::pair<Vector3d, Vector3d>& a,
                             const std::pair<Vector3d, Vector3d>& b) {
    const Vector3d n = a.second.cross(b.second);
    if (n.norm() < 1e-12)
      return (b.first - a.first - (b.first - a.first).dot(a.second) * a.second).norm();
    return std::abs((b.first - a.first).dot(n.normalized()));
  }
  urdf::ModelInterfaceSharedPtr model_;
  YAML::Node limits_;
};

TEST_F(RobotAsset, HasSixArmJointsAndThreeGripperJoints) {
  int revolute = 0;
  for (const auto& [name, joint] : model_->joints_)
    if (joint->type == urdf::Joint::REVOLUTE) ++revolute;
  EXPECT_EQ(revolute, 9);
  for (int i = 1; i <= 6; ++i) EXPECT_TRUE(model_->getJoint("joint" + std::to_string(i))) << i;
  for (int i = 1; i <= 3; ++i) {
    const auto j = model_->getJoint("finger" + std::to_string(i) + "_joint");
    ASSERT_TRUE(j);
    EXPECT_EQ(j->parent_link_name, "gripper_palm");
  }
  EXPECT_TRUE(model_->getLink("tool"));
}

TEST_F(RobotAsset, EveryJointHasPositionVelocityAndAccelerationLimits) {
  for (const auto& [name, joint] : model_->joints_) {
    if (joint->type != urdf::Joint::REVOLUTE) continue;
    ASSERT_TRUE(joint->limits) << name;
    EXPECT_LT(joint->limits->lower, joint->limits->upper) << name;
    EXPECT_GT(joint->limits->velocity, 0) << name;
    EXPECT_GT(joint->limits->effort, 0) << name;
    const YAML::Node l = limits_["joint_limits"][name];
    ASSERT_TRUE(l) << name;
    EXPECT_NEAR(l["min_position"].as<double>(), joint->limits->lower, 1e-5) << name;
    EXPECT_NEAR(l["max_position"].as<double>(), joint->limits->upper, 1e-5) << name;
    EXPECT_NEAR(l["max_velocity"].as<double>(), joint->limits->velocity, 1e-9) << name;
    EXPECT_TRUE(l["has_acceleration_limits"].as<bool>()) << name;
    EXPECT_GT(l["max_acceleration"].as<double>(), 0) << name;
    // The vertical configuration (all zeros) lies inside the limits.
    EXPECT_LE(joint->limits->lower, 0.0);
    EXPECT_GE(joint->limits->upper, 0.0);
  }
  for (int i = 1; i <= 6; ++i)
    EXPECT_EQ(limits_["named_configurations"]["vertical"]["joint" + std::to_string(i)].as<double>(),
              0.0);
}

TEST_F(RobotAsset, HasPuma560GeometryWithASphericalWrist) {
  const auto j1 = axisLine("joint1"), j2 = axisLine("joint2"), j3 = axisLine("joint3");
  const auto j4 = axisLine("joint4"), j5 = axisLine("joint5"), j6 = axisLine("joint6");
  // Joint 1 vertical, 2 and 3 parallel and horizontal.
  EXPECT_NEAR(std::abs(j1.second.z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(j2.second.dot(j3.second)), 1.0, 1e-9);
  EXPECT_NEAR(j2.second.z(), 0.0, 1e-9);
  // a2: distance between the parallel axes 2 and 3, measured along the upper arm.
  EXPECT_NEAR(std::abs((j3.first - j2.first).z()), 0.4318, 1e-6);
  // d3: lateral offset of the forearm along the joint-2 axis.
  EXPECT_NEAR(std::abs((j3.first - j2.first).dot(j2.second)), 0.15005, 1e-6);
  // Spherical wrist: axes 4, 5, 6 meet at one point.
  EXPECT_LT(lineDistance(j4, j5), 1e-9);
  EXPECT_LT(lineDistance(j5, j6), 1e-9);
  EXPECT_LT(lineDistance(j4, j6), 1e-9);
  const Vector3d wrist = j5.first;
  // a3 (offset of the forearm axis from joint 3) and d4 (joint 3 to the wrist centre).
  EXPECT_NEAR(std::abs((wrist - j3.first).x()), 0.0203, 1e-6);
  EXPECT_NEAR((wrist - j3.first).z(), 0.4318, 1e-6);
}

TEST_F(RobotAsset, ZeroConfigurationStandsVertically) {
  const Isometry3d tool = linkPose("tool");
  EXPECT_NEAR(tool.linear().col(2).z(), 1.0, 1e-9);  // the tool points straight up
  EXPECT_GT(tool.translation().z(), 1.5);
  EXPECT_LT(tool.translation().head<2>().norm(), 0.2);  // above the base (PUMA offsets only)
}

TEST_F(RobotAsset, EveryLinkWithGeometryHasLoadableVisualAndClosedCollisionMeshes) {
  int finger_collisions = 0;
  for (const auto& [name, link] : model_->links_) {
    if (name == "tool") continue;
    ASSERT_TRUE(link->visual) << name;
    ASSERT_TRUE(link->collision) << name;
    const auto visual = std::dynamic_pointer_cast<urdf::Mesh>(link->visual->geometry);
    const auto collision = std::dynamic_pointer_cast<urdf::Mesh>(link->collision->geometry);
    ASSERT_TRUE(visual && collision) << name;
    Assimp::Importer vi, ci;
    const aiScene* vs =
        vi.ReadFile(assetPath("robots/arm6/" + visual->filename), aiProcess_Triangulate);
    const aiScene* cs =
        ci.ReadFile(assetPath("robots/arm6/" + collision->filename), aiProcess_Triangulate);
    ASSERT_TRUE(vs && cs) << name;
    unsigned vt = 0, ct = 0;
    for (unsigned m = 0; m < vs->mNumMeshes; ++m) vt += vs->mMeshes[m]->mNumFaces;
    for (unsigned m = 0; m < cs->mNumMeshes; ++m) {
      ct += cs->mMeshes[m]->mNumFaces;
      std::vector<Eigen::Vector3d> pts;
      const auto tris = weldedTriangles(cs->mMeshes[m], &pts);
      EXPECT_EQ(openEdges(tris), 0) << name;
      EXPECT_GT(signedVolume(tris, pts), 0) << name;
    }
    EXPECT_GT(ct, 0u) << name;
    EXPECT_LT(ct, vt) << name << ": collision meshes are the simpler ones";
    if (name.rfind("finger", 0) == 0) ++finger_collisions;
  }
  EXPECT_EQ(finger_collisions, 3);
}

}  // namespace
}  // namespace intent::asset_test
