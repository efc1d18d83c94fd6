// The rig-file reader: the shipped rig reads completely (numbers checked against the file's
// text and docs/assets.md), and each kind of bad input is refused at its line and column.
#include "app/rig_file.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <regex>

#include "app/yaml_document.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;
const fs::path kRoot = fs::path(INTENT_TEST_DIR).parent_path();
const fs::path kRig = kRoot / "assets" / "human" / "human.rig.yaml";

TEST(RigFile, ReadsTheShippedRig) {
  const RigFile rig = readRigFile(kRig);
  EXPECT_DOUBLE_EQ(rig.stature_m, 1.75);
  EXPECT_EQ(rig.model, (kRoot / "assets" / "human" / "human.glb").lexically_normal());
  ASSERT_TRUE(rig.chair);
  EXPECT_DOUBLE_EQ(rig.chair->seat_height_m, 0.46);
  EXPECT_EQ(rig.chair->asset.filename(), "swivel_chair.glb");
  EXPECT_EQ(rig.bones.size(), 52u);  // grep -c "  - name:" human.rig.yaml
  EXPECT_EQ(rig.bones.front().name, "hips");
  EXPECT_EQ(rig.bones.front().parent_index, -1);
  for (size_t i = 1; i < rig.bones.size(); ++i) {
    ASSERT_GE(rig.bones[i].parent_index, 0);
    EXPECT_LT(rig.bones[i].parent_index, static_cast<int>(i)) << "parents come first";
    EXPECT_TRUE(rig.bones[i].collision) << rig.bones[i].name;
  }
  // leftUpperArm: flexion about -Z, -45..130 degrees; head and tail as written.
  const RigBone* upper = rig.findBone("leftUpperArm");
  ASSERT_TRUE(upper);
  EXPECT_EQ(upper->parent, "leftShoulder");
  EXPECT_TRUE(upper->head.isApprox(Eigen::Vector3d(-0.025, 0.185, 1.06)));
  ASSERT_EQ(upper->dofs.size(), 3u);
  EXPECT_EQ(upper->dofs[0].name, "flexion");
  EXPECT_TRUE(upper->dofs[0].axis.isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(upper->dofs[0].min_rad, -45 * kDeg, 1e-12);
  EXPECT_NEAR(upper->dofs[0].max_rad, 130 * kDeg, 1e-12);
  EXPECT_NEAR(upper->collision->radius_m, 0.069822, 1e-12);
  EXPECT_TRUE(upper->collision_parts.empty());
  // Hand bones carry the hand's own shape as well: the palm 7 capsules of its 13 mm half
  // thickness, a phalanx one (grasp-sets.md "Collision shapes").
  const RigBone* palm = rig.findBone("leftHand");
  ASSERT_TRUE(palm);
  ASSERT_EQ(palm->collision_parts.size(), 7u);
  EXPECT_NEAR(palm->collision_parts[0].radius_m, 0.013, 1e-12);
  EXPECT_TRUE(palm->collision_parts[0].a.isApprox(Eigen::Vector3d(-0.027, 0.016, -0.004)));
  EXPECT_EQ(rig.findBone("rightIndexDistal")->collision_parts.size(), 1u);
  // The paper's hand: 19 side-less keys per hand; the arm: shoulder 3, elbow 2, wrist 2.
  EXPECT_EQ(rig.postureKeys("left").size(), 19u);
  EXPECT_EQ(rig.postureKeys("left"), rig.postureKeys("right"));
  EXPECT_EQ(rig.armDofs("left").size(), 7u);
  EXPECT_EQ(rig.armDofs("right").size(), 7u);
  const RigDof* spread = rig.findPostureDof("right", "indexSpread");
  ASSERT_TRUE(spread);
  EXPECT_TRUE(spread->axis.isApprox(Eigen::Vector3d::UnitZ()));  // mirrored: +Z on the right
  EXPECT_EQ(rig.postureNames(),
            (std::vector<std::string>{"fist", "open", "palm", "pinch", "wrap_30mm", "wrap_82mm"}));
  EXPECT_NEAR(rig.findPosture("pinch")->values.at("thumbDistal"), 1.3963, 1e-12);
  ASSERT_EQ(rig.hands.size(), 2u);
  EXPECT_EQ(rig.findHand("right")->bone, "rightHand");
  EXPECT_NEAR(rig.findHand("left")->pinch_point.y(), 0.124193, 1e-12);
  ASSERT_TRUE(rig.findSite("glasses_worn"));
  EXPECT_EQ(rig.findSite("glasses_worn")->bone, "head");
  EXPECT_TRUE(rig.isUnder("leftIndexDistal", "leftHand"));
  EXPECT_FALSE(rig.isUnder("rightIndexDistal", "leftHand"));
}

TEST(RigFile, FindsTheRigBesideItsModel) {
  EXPECT_EQ(rigFileFor(kRoot / "assets" / "human" / "human.glb"), kRig);
  EXPECT_FALSE(rigFileFor(kRoot / "assets" / "props" / "table.glb"));
}

// A small rig: one root, a left arm and a hand with one finger DOF.
const std::string kSmall =
    "model: small.glb\n"                                                              // 1
    "stature_m: 1.7\n"                                                                // 2
    "bones:\n"                                                                        // 3
    "  - {name: hips, parent: null, head: [0, 0, 1], tail: [0, 0, 1.1], dofs: []}\n"  // 4
    "  - name: leftHand\n"                                                            // 5
    "    parent: hips\n"                                                              // 6
    "    head: [0, 0.7, 1.4]\n"                                                       // 7
    "    tail: [0, 0.8, 1.4]\n"                                                       // 8
    "    dofs: [{name: flexion, axis: [-1, 0, 0], min_deg: -70, max_deg: 80}]\n"      // 9
    "  - name: leftIndexProximal\n"                                                   // 10
    "    parent: leftHand\n"                                                          // 11
    "    head: [0, 0.8, 1.4]\n"                                                       // 12
    "    tail: [0, 0.85, 1.4]\n"                                                      // 13
    "    dofs: [{name: flexion, axis: [-1, 0, 0], min_deg: -20, max_deg: 90, "
    "posture_key: indexProximal}]\n"  // 14
    "hands:\n"                        // 15
    "  left: {bone: leftHand, palm_point: [0, 0.05, 0], palm_normal: [0, 0, -1], "
    "finger_dir: [0, 1, 0], pinch_point: [0, 0.1, 0], pinch_gap_m: 0}\n"  // 16
    "postures:\n"                                                         // 17
    "  open: {indexProximal: 0}\n"                                        // 18
    "  fist: {indexProximal: 1.5}\n";                                     // 19

std::string errorOf(const std::string& text) {
  try {
    parseRigFile(text, "r.rig.yaml", "/tmp");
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

TEST(RigFile, ReadsASmallRig) {
  const RigFile rig = parseRigFile(kSmall, "r.rig.yaml", "/tmp");
  EXPECT_EQ(rig.bones.size(), 3u);
  EXPECT_EQ(rig.postureKeys("left"), std::vector<std::string>{"indexProximal"});
  EXPECT_NEAR(rig.findPosture("fist")->values.at("indexProximal"), 1.5, 1e-12);
  EXPECT_EQ(rig.armDofs("left").size(), 1u);  // only the hand's DOF exists here
}

TEST(RigFile, RefusesBadInputAtItsLineAndColumn) {
  EXPECT_EQ(errorOf(replaced(kSmall, "stature_m", "statue_m")),
            "r.rig.yaml:2:1: error: unknown key 'statue_m' in the rig file (did you mean "
            "'stature_m'?); the keys are model, stature_m, bones, frame, rest_pose, dof_order, "
            "chair, postures, hands, sites");
  EXPECT_EQ(errorOf(replaced(kSmall, "    tail: [0, 0.8, 1.4]\n", "")),
            "r.rig.yaml:5:5: error: a bone needs 'tail'");
  EXPECT_EQ(errorOf(replaced(kSmall, "parent: leftHand", "parent: leftHnd")),
            "r.rig.yaml:11:13: error: the parent 'leftHnd' of bone 'leftIndexProximal' is not a "
            "bone listed before it (did you mean 'leftHand'?)");
  EXPECT_EQ(
      errorOf(replaced(kSmall, "axis: [-1, 0, 0], min_deg: -70", "axis: [-1, 1, 0], min_deg: -70")),
      "r.rig.yaml:9:34: error: the axis of DOF 'flexion' of bone 'leftHand' must be a unit "
      "vector; its length is 1.414214");
  EXPECT_EQ(errorOf(replaced(kSmall, "min_deg: -20, max_deg: 90", "min_deg: 20, max_deg: -90")),
            "r.rig.yaml:14:68: error: max_deg of DOF 'flexion' of bone 'leftIndexProximal' "
            "(-90.000000) is below its min_deg (20.000000)");
  EXPECT_EQ(errorOf(replaced(kSmall, "  open: {indexProximal: 0}", "  open: {}")),
            "r.rig.yaml:18:9: error: posture 'open' needs 'indexProximal'");
  EXPECT_EQ(errorOf(replaced(kSmall, "fist: {indexProximal: 1.5}", "fist: {indexDistal: 1.5}")),
            "r.rig.yaml:19:10: error: unknown key 'indexDistal' in posture 'fist'; the keys are "
            "indexProximal");
  EXPECT_EQ(errorOf(replaced(kSmall, "indexProximal: 1.5", "indexProximal: 1.6")),
            "r.rig.yaml:19:25: error: indexProximal of posture 'fist' is 1.600000 rad, outside "
            "the DOF's limits [-20.000000, 90.000000] degrees");
  EXPECT_EQ(errorOf(replaced(kSmall, "bone: leftHand,", "bone: leftHandd,")),
            "r.rig.yaml:16:16: error: no bone 'leftHandd' for the left hand (did you mean "
            "'leftHand'?)");
  EXPECT_EQ(errorOf(replaced(kSmall, "stature_m: 1.7", "stature_m: 170")),
            "r.rig.yaml:2:12: error: stature_m is a standing height in metres, in (0, 3]");
  EXPECT_EQ(errorOf(replaced(kSmall, "head: [0, 0.7, 1.4]", "head: [0, 0.7]")),
            "r.rig.yaml:7:11: error: head of bone 'leftHand' must be a list of 3 numbers, got 2 "
            "numbers");
  EXPECT_EQ(errorOf(replaced(kSmall, "    parent: hips\n", "    parent: null\n")),
            "r.rig.yaml:6:13: error: bone 'leftHand' has no parent, but 'hips' is already the "
            "root; a rig has one root");
  EXPECT_EQ(errorOf("bones: [\n"),
            "r.rig.yaml:2:1: error: YAML syntax: a '[' is not closed by a "
            "']' before this point");
}

// Posture values are written with 4 decimals: a value may pass its limit by that rounding
// (the shipped wrap_30mm has middleIntermediate 1.9199 against 110 deg = 1.919862 rad), no more.
TEST(RigFile, PostureLimitsAllowOnlyTheRoundingOfFourDecimals) {
  const double limit = 90 * kDeg;  // 1.5707963
  auto with = [&](double value) {
    std::ostringstream text;
    text.precision(8);
    text << value;
    return errorOf(replaced(kSmall, "indexProximal: 1.5", "indexProximal: " + text.str()));
  };
  EXPECT_EQ(with(limit + 0.00005), "no error");
  EXPECT_NE(with(limit + 0.0002), "no error");
}

}  // namespace
}  // namespace intent::app
