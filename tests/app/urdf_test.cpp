#include "app/urdf.hpp"

#include <gtest/gtest.h>

#include "app/diagnostic.hpp"
#include "planner/common/random.hpp"
#include "planner/ik/six_r_ik.hpp"
#include "planner/kinematics/kinematic_chain.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace intent::app {
namespace {

const std::string kData = std::string(INTENT_TEST_DIR) + "/app/data/urdf/";

TEST(Urdf, ParsesLinksJointsLimitsAndGeometry) {
  const UrdfRobot robot = parseUrdfFile(kData + "puma_gripper.urdf");
  EXPECT_EQ(robot.name, "puma_gripper");
  EXPECT_EQ(robot.root_link, "base");
  ASSERT_EQ(robot.links.size(), 11u);
  EXPECT_EQ(robot.links[0].name, "base");
  ASSERT_EQ(robot.joints.size(), 10u);
  EXPECT_EQ(robot.joints[0].name, "joint1");  // file order
  EXPECT_EQ(robot.joints[9].name, "finger3_joint");
  const UrdfJoint& j3 = robot.joints[2];
  EXPECT_EQ(j3.type, planner::JointType::kRevolute);
  EXPECT_NEAR(j3.lower, -45 * M_PI / 180, 1e-12);
  EXPECT_NEAR(j3.upper, 225 * M_PI / 180, 1e-12);
  EXPECT_NEAR(j3.max_velocity, 2.0, 1e-12);
  EXPECT_TRUE(j3.origin.translation().isApprox(Eigen::Vector3d(0.4318, 0, 0.15)));
  // Visual mesh: package:// resolved next to the file, scale kept.
  const UrdfLink& base = robot.links[0];
  ASSERT_EQ(base.visuals.size(), 1u);
  EXPECT_EQ(base.visuals[0].kind, UrdfGeometry::Kind::kMesh);
  EXPECT_EQ(base.visuals[0].mesh_uri, "package://test_robots/meshes/base.stl");
  EXPECT_NE(base.visuals[0].mesh_path.find("app/data/urdf/meshes/base.stl"), std::string::npos);
  EXPECT_TRUE(base.visuals[0].scale.isApprox(Eigen::Vector3d(1, 1, 2)));
  EXPECT_NEAR(base.visuals[0].origin.translation().z(), 0.1, 1e-12);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, UrdfGeometry::Kind::kCylinder);
  EXPECT_NEAR(base.collisions[0].size.x(), 0.1, 1e-12);
  EXPECT_NEAR(base.collisions[0].size.y(), 0.6, 1e-12);
}

// The URDF arm and the same arm built from DH numbers are two independent descriptions:
// their forward kinematics must agree, and the closed-form 6R IK must accept the URDF tree.
TEST(Urdf, TreeMatchesTheDhDescriptionAndSupportsClosedFormIk) {
  const planner::KinematicTree tree = toKinematicTree(parseUrdfFile(kData + "puma_gripper.urdf"));
  ASSERT_EQ(tree.dof(), 9);
  const planner::KinematicTree dh = buildPumaTree(planner::PumaParameters::puma560());
  const planner::KinematicChain urdf_chain(tree, 0, tree.findLink("flange"));
  const planner::KinematicChain dh_chain(dh, 0, dh.findLink("arm_flange"));
  planner::Random rng(2);
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j)
      q[j] = rng.uniform(urdf_chain.lowerLimits()[j], urdf_chain.upperLimits()[j]);
    EXPECT_TRUE(urdf_chain.tipPose(q).isApprox(dh_chain.tipPose(q), 1e-9));
  }
  planner::SixRGeometry geometry;
  EXPECT_TRUE(planner::extractSixRGeometry(urdf_chain, geometry).ok());
}

// The shipped robot (assets/robots/arm6, written by the asset generator) must keep the
// PUMA-like form the closed-form IK needs, from its base to the gripper's tool frame.
TEST(Urdf, ShippedArm6HasAClosedFormIk) {
  const UrdfRobot robot =
      parseUrdfFile(std::string(INTENT_SOURCE_DIR) + "/assets/robots/arm6/arm6.urdf");
  const planner::KinematicTree tree = toKinematicTree(robot);
  EXPECT_EQ(tree.dof(), 9);  // 6 arm joints + a 3-DOF gripper
  const int tip = tree.findLink("tool") >= 0 ? tree.findLink("tool") : tree.findLink("link6");
  const planner::KinematicChain chain(tree, 0, tip);
  ASSERT_EQ(chain.dof(), 6);
  planner::SixRGeometry geometry;
  const planner::Status status = planner::extractSixRGeometry(chain, geometry);
  ASSERT_TRUE(status.ok()) << status.message;
  const planner::SixRIk ik(geometry);
  planner::Random rng(6);
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd q0(6);
    for (int j = 0; j < 6; ++j) q0[j] = rng.uniform(chain.lowerLimits()[j], chain.upperLimits()[j]);
    planner::SixRSolutions solutions;
    ik.solveAll(chain.tipPose(q0), planner::Vector6d(q0), solutions);
    ASSERT_GE(solutions.count, 1);
    EXPECT_TRUE(chain.tipPose(solutions.q[0]).isApprox(chain.tipPose(q0), 1e-9));
  }
}

TEST(Urdf, ErrorsNameTheFileAndTheElement) {
  try {
    parseUrdfFile(kData + "floating_joint.urdf");
    FAIL() << "floating joint accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.format().find("floating_joint.urdf:5:3: error:"), std::string::npos) << e.format();
    EXPECT_NE(e.format().find("'free'"), std::string::npos);
  }
  try {
    parseUrdfFile(kData + "missing_mesh.urdf");
    FAIL() << "missing mesh accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.format().find("missing_mesh.urdf:3:3: error:"), std::string::npos) << e.format();
    EXPECT_NE(e.format().find("does_not_exist.stl"), std::string::npos);
  }
  try {
    parseUrdfFile(kData + "malformed.urdf");  // a revolute joint without <limit>
    FAIL() << "malformed URDF accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.format().find("malformed.urdf: error: invalid URDF"), std::string::npos)
        << e.format();
  }
  EXPECT_THROW(parseUrdfFile(kData + "no_such_file.urdf"), InputError);
  EXPECT_THROW(parseUrdfString("<robot", "inline.urdf"), InputError);
}

TEST(Urdf, ContinuousJointsGetAFullTurn) {
  const std::string xml = R"(<robot name="wheel">
    <link name="a"/><link name="b"/>
    <joint name="spin" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 2"/></joint>
  </robot>)";
  const UrdfRobot robot = parseUrdfString(xml, "inline.urdf");
  ASSERT_EQ(robot.joints.size(), 1u);
  EXPECT_TRUE(robot.joints[0].continuous);
  EXPECT_NEAR(robot.joints[0].upper - robot.joints[0].lower, 2 * M_PI, 1e-12);
  EXPECT_TRUE(robot.joints[0].axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(toKinematicTree(robot).dof(), 1);
}

}  // namespace
}  // namespace intent::app

namespace intent::app {
namespace {

TEST(Urdf, VisualsCarryTheirMaterialColour) {
  const std::string xml = R"(<robot name="r">
  <material name="orange"><color rgba="0.85 0.45 0.1 1"/></material>
  <link name="base"><visual><geometry><box size="1 1 1"/></geometry><material name="orange"/></visual></link>
  <link name="tip"><visual><geometry><sphere radius="0.1"/></geometry></visual></link>
  <joint name="j" type="fixed"><parent link="base"/><child link="tip"/></joint>
</robot>)";
  const UrdfRobot robot = parseUrdfString(xml, "inline.urdf");
  ASSERT_EQ(robot.links.size(), 2u);
  EXPECT_TRUE(robot.links[0].visuals.at(0).color.isApprox(Eigen::Vector4d(0.85, 0.45, 0.1, 1), 1e-6))  // urdfdom stores floats
      << robot.links[0].name << " " << robot.links[0].visuals.at(0).color.transpose();
  EXPECT_TRUE(robot.links[1].visuals.at(0).color.isApprox(Eigen::Vector4d(0.8, 0.8, 0.8, 1)));  // none given
}

}  // namespace
}  // namespace intent::app
