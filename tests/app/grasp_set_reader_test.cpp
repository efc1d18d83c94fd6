// The grasp-set reader: the shipped sets read completely against the shipped human and robot
// (grasp counts from the files' text, not from the reader), and each kind of bad input is
// refused at its line and column inside the grasp file.
#include "app/grasp_set_reader.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "app/yaml_document.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = fs::path(INTENT_TEST_DIR).parent_path();

// The shipped scene: both hands of the shipped human and the shipped robot's gripper.
GraspEffectorCatalogue shippedScene() {
  static const RigFile rig = readRigFile(kRoot / "assets" / "human" / "human.rig.yaml");
  static const UrdfRobot robot =
      parseUrdfFile((kRoot / "assets" / "robots" / "arm6" / "arm6.urdf").string());
  GraspEffectorCatalogue scene;
  scene.arms["left_hand"].push_back(humanHandArm("human", "left", &rig));
  scene.arms["right_hand"].push_back(humanHandArm("human", "right", &rig));
  scene.arms["gripper"].push_back(robotGripperArm("robot", robot));
  return scene;
}

TEST(GraspSetReader, TheShippedRobotsFingersAreItsThreeFingerJoints) {
  const EffectorArm gripper = shippedScene().arms.at("gripper").front();
  EXPECT_EQ(gripper.finger_keys,
            (std::vector<std::string>{"finger1_joint", "finger2_joint", "finger3_joint"}));
  EXPECT_DOUBLE_EQ(gripper.finger_min[0], -0.6);  // arm6.urdf <limit lower="-0.6" ...>
  EXPECT_DOUBLE_EQ(gripper.finger_max[0], 1.2);
  EXPECT_EQ(shippedScene().arms.at("left_hand").front().finger_keys.size(), 19u);
}

TEST(GraspSetReader, ReadsEveryShippedSet) {
  for (const char* name : {"glasses", "chess_box", "bar", "mug"}) {
    SCOPED_TRACE(name);
    const fs::path file = kRoot / "assets" / "props" / (std::string(name) + ".grasps.yaml");
    const std::string text = readTextFile(file.string());
    const GraspSetReading reading = readGraspSet(file, shippedScene());
    // Independent counts from the text: one "- id:" line per grasp, one "- effector:" per
    // effector.
    const auto count = [&](const std::regex& pattern) {
      return std::distance(std::sregex_iterator(text.begin(), text.end(), pattern),
                           std::sregex_iterator());
    };
    EXPECT_EQ(static_cast<long>(reading.set.grasps.size()), count(std::regex("\n  - id: ")));
    long effectors = 0;
    for (size_t i = 0; i < reading.set.grasps.size(); ++i) {
      const planner::Grasp& g = reading.set.grasps[i];
      EXPECT_EQ(g.id, static_cast<int>(i));
      EXPECT_EQ(static_cast<size_t>(g.grasp_class), g.effectors.size());
      for (const planner::GraspEffector& e : g.effectors) {
        EXPECT_NEAR(Eigen::Quaterniond(e.object_from_effector.linear()).norm(), 1.0, 1e-12);
        EXPECT_EQ(e.fingers.size(), e.effector == "gripper" ? 3u : 19u);
        ++effectors;
      }
    }
    EXPECT_EQ(effectors, count(std::regex("\n      - effector: ")));
    EXPECT_EQ(reading.set.object, name);
    EXPECT_DOUBLE_EQ(reading.set.made_for_scale, 1.0);
    EXPECT_EQ(reading.usable.size(), reading.set.grasps.size());  // every arm is here
    EXPECT_TRUE(reading.warnings.empty());
  }
}

// The first pose of glasses.grasps.yaml, as written in the file, parsed by hand.
TEST(GraspSetReader, KeepsThePoseAsWritten) {
  const fs::path file = kRoot / "assets" / "props" / "glasses.grasps.yaml";
  const std::string text = readTextFile(file.string());
  const std::smatch match = [&] {
    std::smatch m;
    std::regex_search(text, m,
                      std::regex("position: \\[([^,]+), ([^,]+), ([^\\]]+)\\]\\s*"
                                 "orientation_wxyz: \\[([^,]+), ([^,]+), ([^,]+), ([^\\]]+)\\]"));
    return m;
  }();
  ASSERT_EQ(match.size(), 8u);
  const GraspSetReading reading = readGraspSet(file, shippedScene());
  const Eigen::Isometry3d& pose = reading.set.grasps[0].effectors[0].object_from_effector;
  EXPECT_NEAR(pose.translation().x(), std::stod(match[1]), 1e-12);
  EXPECT_NEAR(pose.translation().z(), std::stod(match[3]), 1e-12);
  const Eigen::Quaterniond q(std::stod(match[4]), std::stod(match[5]), std::stod(match[6]),
                             std::stod(match[7]));
  EXPECT_LT(Eigen::Quaterniond(pose.linear()).angularDistance(q.normalized()), 1e-9);
}

// A small scene and set for the error cases: a left hand with one finger DOF and a gripper.
GraspEffectorCatalogue smallScene() {
  GraspEffectorCatalogue scene;
  EffectorArm hand;
  hand.description = "the left arm of actor 'human'";
  hand.source = "human.rig.yaml";
  hand.finger_keys = {"indexProximal"};
  hand.finger_min = {-0.35};
  hand.finger_max = {1.57};
  hand.postures = {"pinch", "palm"};
  scene.arms["left_hand"].push_back(hand);
  return scene;
}

const std::string kSmall =
    "object: cup\n"                                               // 1
    "counts: {total: 2, one_arm: 1, two_arm: 1, three_arm: 0}\n"  // 2
    "grasps:\n"                                                   // 3
    "  - id: 0\n"                                                 // 4
    "    class: one_arm\n"                                        // 5
    "    family: side\n"                                          // 6
    "    effectors:\n"                                            // 7
    "      - effector: left_hand\n"                               // 8
    "        position: [0, 0.05, 0.02]\n"                         // 9
    "        orientation_wxyz: [0.7071, 0, 0, 0.7071]\n"          // 10
    "        posture: pinch\n"                                    // 11
    "        fingers: {indexProximal: 0.6}\n"                     // 12
    "  - id: 1\n"                                                 // 13
    "    class: two_arm\n"                                        // 14
    "    family: both\n"                                          // 15
    "    effectors:\n"                                            // 16
    "      - {effector: left_hand, position: [0, 0.1, 0], orientation_wxyz: [1, 0, 0, 0], "
    "posture: palm, fingers: {indexProximal: 0.1}}\n"  // 17
    "      - {effector: right_hand, position: [0, -0.1, 0], orientation_wxyz: [1, 0, 0, 0], "
    "posture: palm, fingers: {indexProximal: 0.1}}\n";  // 18

std::string errorOf(const std::string& text, const GraspEffectorCatalogue& scene = smallScene()) {
  try {
    parseGraspSet(text, "g.yaml", scene);
  } catch (const InputError& e) {
    return e.format();
  }
  return "no error";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(GraspSetReader, ReadsASmallSetAndSaysWhatTheSceneCannotUse) {
  const GraspSetReading reading = parseGraspSet(kSmall, "g.yaml", smallScene());
  ASSERT_EQ(reading.set.grasps.size(), 2u);
  EXPECT_EQ(reading.set.grasps[1].grasp_class, planner::GraspClass::kTwoArm);
  EXPECT_EQ(reading.usable, std::vector<int>{0});  // grasp 1 needs a right hand
  ASSERT_EQ(reading.warnings.size(), 1u);
  EXPECT_EQ(reading.warnings[0].message,
            "1 of the 2 grasps need right_hand, which no arm of the scene ends in; they are "
            "left out");
  // A 4-decimal quaternion is accepted and normalised: 90 degrees about Z.
  const Eigen::Matrix3d r = reading.set.grasps[0].effectors[0].object_from_effector.linear();
  EXPECT_TRUE(
      r.isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-4));
  EXPECT_NEAR(Eigen::Quaterniond(r).norm(), 1.0, 1e-12);
}

TEST(GraspSetReader, RefusesBadInputAtItsLineAndColumn) {
  EXPECT_EQ(errorOf(replaced(kSmall, "object: cup", "objet: cup")),
            "g.yaml:1:1: error: unknown key 'objet' in the grasp set (did you mean 'object'?); "
            "the keys are object, counts, grasps, asset, frame, poses, rule, scale");
  EXPECT_EQ(errorOf(replaced(kSmall, "    family: side\n", "")),
            "g.yaml:4:5: error: grasp 0 needs 'family'");
  EXPECT_EQ(errorOf(replaced(kSmall, "[0.7071, 0, 0, 0.7071]", "[0.7071, 0, 0, 0.7]")),
            "g.yaml:10:27: error: orientation_wxyz of left_hand of grasp 0 is not a unit "
            "quaternion: its norm is 0.994983 (at most 0.0001 from 1)");
  EXPECT_EQ(errorOf(replaced(kSmall, "[0.7071, 0, 0, 0.7071]", "[-0.7071, 0, 0, -0.7071]")),
            "g.yaml:10:28: error: orientation_wxyz of left_hand of grasp 0 has w < 0; the files "
            "write w >= 0 (negate all four)");
  EXPECT_EQ(
      errorOf(replaced(kSmall, "{indexProximal: 0.6}", "{indexProximal: 0.6, ringSpread: 0}")),
      "g.yaml:12:39: error: finger key 'ringSpread' of left_hand of grasp 0 is not a finger "
      "DOF of the left arm of actor 'human' (human.rig.yaml has indexProximal)");
  EXPECT_EQ(errorOf(replaced(kSmall, "{indexProximal: 0.6}", "{}")),
            "g.yaml:12:18: error: fingers of left_hand of grasp 0 lack 'indexProximal': the left "
            "arm of actor 'human' has 1 finger DOFs (human.rig.yaml), give every one");
  EXPECT_EQ(errorOf(replaced(kSmall, "{indexProximal: 0.6}", "{indexProximal: 1.6}")),
            "g.yaml:12:34: error: indexProximal of left_hand of grasp 0 is 1.6, outside its "
            "limits [-0.35, 1.57] (human.rig.yaml)");
  EXPECT_EQ(errorOf(replaced(kSmall, "posture: pinch", "posture: pintch")),
            "g.yaml:11:18: error: unknown posture 'pintch' for the left arm of actor 'human' (did "
            "you mean 'pinch'?); human.rig.yaml has pinch, palm");
  EXPECT_EQ(errorOf(replaced(kSmall, "effector: left_hand\n", "effector: left_foot\n")),
            "g.yaml:8:19: error: unknown effector 'left_foot'; effectors are left_hand, "
            "right_hand, gripper");
  EXPECT_EQ(errorOf(replaced(kSmall, "total: 2", "total: 3")),
            "g.yaml:2:17: error: counts.total is 3 but the file has 2 grasps");
  EXPECT_EQ(errorOf(replaced(kSmall, "two_arm: 1", "two_arm: 0")),
            "g.yaml:2:41: error: counts.two_arm is 0 but the file has 1 grasps of that class");
  EXPECT_EQ(errorOf(replaced(kSmall, "  - id: 1", "  - id: 7")),
            "g.yaml:13:9: error: grasp ids count 0, 1, 2, ... in file order: this is grasp 1, "
            "its id is 7");
  EXPECT_EQ(errorOf(replaced(kSmall, "class: two_arm", "class: one_arm")),
            "g.yaml:17:7: error: grasp 1 is one_arm (1 effector) but lists 2");
  EXPECT_EQ(errorOf(replaced(kSmall, "class: two_arm", "class: two_arms")),
            "g.yaml:14:12: error: unknown class 'two_arms' (did you mean 'two_arm'?); a class is "
            "one_arm, two_arm, three_arm");
  EXPECT_EQ(errorOf(replaced(kSmall, "effector: right_hand", "effector: left_hand")),
            "g.yaml:18:9: error: grasp 1 uses left_hand twice; a grasp uses each effector at "
            "most once");
  EXPECT_EQ(errorOf(replaced(kSmall, "position: [0, 0.05, 0.02]", "position: [0, 50, 20]")),
            "g.yaml:9:23: error: position of left_hand of grasp 0 is 50 m from the object's "
            "origin; grasp positions are metres");
  EXPECT_EQ(errorOf(replaced(kSmall, "object: cup\n", "object: cup\nscale: 0\n")),
            "g.yaml:2:8: error: scale must be positive (the uniform object scale the poses were "
            "made for)");
  EXPECT_EQ(errorOf("grasps: [\n"),
            "g.yaml:2:1: error: YAML syntax: a '[' is not closed by a ']' before this point");
}

TEST(GraspSetReader, RefusesASetNoArmOfTheSceneCanUse) {
  GraspEffectorCatalogue robot_only;
  EffectorArm gripper;
  gripper.description = "the gripper of robot 'robot'";
  gripper.source = "arm.urdf";
  robot_only.arms["gripper"].push_back(gripper);
  EXPECT_EQ(errorOf(kSmall, robot_only),
            "g.yaml:8:19: error: none of the 2 grasps can be used here: each needs an effector "
            "the scene has no arm for (this one needs left_hand; the scene's arms end in "
            "gripper; human arms end in left_hand/right_hand, robots in gripper)");
  // A scene without arms cannot use any grasp either, but nothing acts there: a warning.
  const GraspSetReading reading = parseGraspSet(kSmall, "g.yaml", GraspEffectorCatalogue{});
  EXPECT_TRUE(reading.usable.empty());
  ASSERT_EQ(reading.warnings.size(), 1u);
}

// The quaternion tolerance separates rounding from error: 4-decimal rounding of a unit
// quaternion (norm within 1e-4) passes, a norm 2e-4 off is refused.
TEST(GraspSetReader, QuaternionToleranceIsTheRoundingOfFourDecimals) {
  EXPECT_EQ(errorOf(replaced(kSmall, "[0.7071, 0, 0, 0.7071]", "[0.70715, 0, 0, 0.70715]")),
            "no error");  // norm 1.0000636
  EXPECT_NE(errorOf(replaced(kSmall, "[0.7071, 0, 0, 0.7071]", "[0.70725, 0, 0, 0.70725]")),
            "no error");  // norm 1.0002051
}

}  // namespace
}  // namespace intent::app
