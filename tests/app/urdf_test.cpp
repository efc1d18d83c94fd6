#include "app/urdf.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/diagnostic.hpp"
#include "app/loaded_shot.hpp"
#include "app/shot_scene.hpp"
#include "app/task_script.hpp"
#include "engine/assets/model.hpp"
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

// URDF's <mesh scale> is honoured downstream, not only parsed: the link's rendered visual
// (app/shot_scene) and its collision mesh for the planner (app/loaded_shot) are the mesh
// scaled per axis, under the visual's origin. Float vertices under 1 m: 1e-6 m.
namespace intent::app {
namespace {

Eigen::AlignedBox3d boundsOf(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box;
}

TEST(Urdf, MeshScaleIsHonouredByTheRendererAndTheCollisionMeshes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("intent-urdf-scale-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path mug = std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "props" /
                                    "mug.glb";  // a solid (tests/app/files/box.glb is flat)
  if (!std::filesystem::exists(mug)) GTEST_SKIP() << "assets not generated";
  std::filesystem::copy_file(mug, dir / "box.glb", std::filesystem::copy_options::overwrite_existing);
  auto bounds = [&](const std::string& scale) {
    std::ofstream(dir / "robot.urdf")
        << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"base\">\n"
        << "    <visual><origin xyz=\"0 0 0.5\"/><geometry><mesh filename=\"box.glb\"" << scale
        << "/></geometry></visual>\n"
        << "    <collision><origin xyz=\"0 0 0.5\"/><geometry><mesh filename=\"box.glb\"" << scale
        << "/></geometry></collision>\n  </link>\n</robot>\n";
    const Shot shot = compileTaskScriptText("actors:\n  - {name: robot, urdf: robot.urdf}\n",
                                            dir / "scene.yaml");
    const LoadedShot loaded = loadShot(shot);
    EXPECT_EQ(loaded.actors.at(0).collision.size(), 1u);
    const Eigen::AlignedBox3d collision = boundsOf(loaded.actors.at(0).collision.at(0).mesh.vertices);
    const ShotScene scene = loadShotScene(shot);
    const int i = scene.find("robot/base");
    EXPECT_GE(i, 0);
    const engine::ShotInstance& instance = scene.instances.at(static_cast<size_t>(i));
    const engine::Model& model = scene.models.at(static_cast<size_t>(instance.model));
    const Eigen::AlignedBox3f local = engine::modelBounds(model, engine::Pose(model).worldTransforms());
    Eigen::AlignedBox3d visual;
    for (int c = 0; c < 8; ++c)
      visual.extend((instance.world_from_model *
                     local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)))
                        .cast<double>());
    return std::make_pair(collision, visual);
  };
  const auto [collision_1, visual_1] = bounds("");
  const auto [collision_s, visual_s] = bounds(" scale=\"2 1 0.5\"");
  const Eigen::Vector3d scale(2, 1, 0.5);
  EXPECT_TRUE(collision_s.sizes().isApprox(scale.cwiseProduct(collision_1.sizes()), 1e-6));
  EXPECT_TRUE(visual_s.sizes().isApprox(scale.cwiseProduct(visual_1.sizes()), 1e-6));
  // The scale is about the mesh's own origin, then the visual's origin lifts it by 0.5 m.
  EXPECT_NEAR(collision_s.min().z(), 0.5 + 0.5 * (collision_1.min().z() - 0.5), 1e-6);
  EXPECT_NEAR(visual_s.min().z(), collision_s.min().z(), 1e-6);
  EXPECT_GT(collision_1.sizes().minCoeff(), 0.01);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intent::app
