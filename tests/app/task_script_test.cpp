// The task-script compiler: values (units, poses, defaults), sentences and their map forms,
// and error locations. Expected numbers are worked out by hand from the scripts' text.
#include "app/task_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/common/random.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;
const fs::path kScripts = fs::path(INTENT_TEST_DIR) / "app" / "scripts";

// Compiles `text` as if it were tests/app/scripts/inline.yaml (so ../files/ resolves).
Shot compileText(const std::string& text) {
  return compileTaskScriptText(text, kScripts / "inline.yaml");
}

// The error `text` produces, as "LINE:COL: message".
std::string errorOf(const std::string& text) {
  try {
    compileText(text);
  } catch (const InputError& e) {
    return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ": " +
           e.what();
  }
  return "no error";
}

const std::string kScene =
    "props:\n"
    "  - {name: table, asset: ../files/box.glb, position: [0.5, 0, 0], top: 0.72}\n"
    "actors:\n"
    "  - {name: robot, urdf: ../files/arm.urdf}\n"
    "objects:\n"
    "  - {name: cup, asset: ../files/tri.obj, grasps: ../files/grasps.yaml, on: {surface: "
    "table}}\n"
    "sites:\n"
    "  goal: {position: [0.3, 0.3, 1.0]}\n";

TEST(TaskScript, CompilesTheDesignSketch) {
  const Shot shot = compileTaskScript(kScripts / "sketch.yaml");
  EXPECT_EQ(shot.name, "glasses_on_head");
  EXPECT_DOUBLE_EQ(shot.fps, 24.0);
  ASSERT_TRUE(shot.camera);
  EXPECT_NEAR(shot.camera->vertical_fov_rad, 40 * kDeg, 1e-12);
  EXPECT_TRUE(shot.camera->position.isApprox(Eigen::Vector3d(1.9, -1.5, 1.5)));
  ASSERT_EQ(shot.props.size(), 1u);
  EXPECT_TRUE(shot.props[0].world_from_prop.translation().isApprox(Eigen::Vector3d(0.55, 0, 0)));
  EXPECT_TRUE(shot.props[0].asset.is_absolute());
  EXPECT_TRUE(fs::exists(shot.props[0].asset));
  ASSERT_EQ(shot.actors.size(), 2u);
  EXPECT_TRUE(shot.actors[0].swivel_seat);
  EXPECT_EQ(shot.actors[0].arms, (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(shot.actors[0].rest, "arms_out");
  EXPECT_FALSE(shot.actors[1].urdf.empty());
  EXPECT_TRUE(
      shot.actors[1].world_from_base.translation().isApprox(Eigen::Vector3d(0.9, 0.4, 0.72)));

  // on: {surface: table, at: [0.45, 0.10], yaw: 90}: the table states no `top`, so its top is
  // its model's highest point: box.glb's triangle reaches y = 0.1 in glTF's Y-up frame,
  // which is z = 0.1 in Intent's Z-up world.
  ASSERT_EQ(shot.objects.size(), 1u);
  const ObjectSpec& glasses = shot.objects[0];
  EXPECT_EQ(glasses.support, "table");
  EXPECT_TRUE(glasses.support_height_known);
  EXPECT_TRUE(glasses.support_xy_m.isApprox(Eigen::Vector2d(0.45, 0.10)));
  EXPECT_TRUE(
      glasses.world_from_object.translation().isApprox(Eigen::Vector3d(1.0, 0.10, 0.1), 1e-6));
  // Yaw 90 degrees turns the object's x axis onto the world's y axis.
  EXPECT_TRUE((glasses.world_from_object.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));

  ASSERT_EQ(shot.sites.size(), 1u);
  EXPECT_EQ(shot.sites[0].actor, "human");
  EXPECT_EQ(shot.sites[0].bone, "head");
  EXPECT_TRUE(shot.sites[0].offset.translation().isApprox(Eigen::Vector3d(0, 0.09, 0.03)));

  ASSERT_EQ(shot.tasks.size(), 1u);
  EXPECT_EQ(shot.tasks[0].verb, TaskVerb::kPut);
  EXPECT_EQ(shot.tasks[0].object, "glasses");
  EXPECT_EQ(shot.tasks[0].target, "head");
  EXPECT_EQ(shot.tasks[0].where.line, 24);
  EXPECT_EQ(shot.tasks[0].where.column, 5);
}

TEST(TaskScript, ConvertsUnitsAndResolvesSurfacePlacement) {
  const Shot shot = compileTaskScript(kScripts / "every_verb.yaml");
  EXPECT_DOUBLE_EQ(shot.fps, 30.0);  // "30 fps"
  ASSERT_EQ(shot.props.size(), 2u);
  ASSERT_TRUE(shot.props[0].top_height_m);
  EXPECT_NEAR(*shot.props[0].top_height_m, 0.72, 1e-12);  // "72 cm"
  // cup: on table (at x 0.5, yaw 90, top 0.72) at [10 cm, -50 mm]:
  // world = (0.5, 0, 0) + Rz(90) (0.1, -0.05, 0.72) = (0.5 + 0.05, 0.1, 0.72).
  const ObjectSpec& cup = shot.objects[0];
  EXPECT_TRUE(cup.support_height_known);
  EXPECT_TRUE(
      cup.world_from_object.translation().isApprox(Eigen::Vector3d(0.55, 0.1, 0.72), 1e-12));
  // book: rpy [90, 0, 0] is a quarter turn about x: its y axis points up.
  const ObjectSpec& book = shot.objects[1];
  EXPECT_TRUE((book.world_from_object.linear() * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // The shelf's "180 deg" yaw turns x onto -x.
  EXPECT_TRUE((shot.props[1].world_from_prop.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  // Robot rest [45, -30 deg, 10 cm]: two revolute joints in radians, the prismatic in metres.
  const ActorSpec& robot = shot.actors[1];
  ASSERT_EQ(robot.rest_joints_rad.size(), 3u);
  EXPECT_NEAR(robot.rest_joints_rad[0], std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(robot.rest_joints_rad[1], -std::numbers::pi / 6, 1e-12);
  EXPECT_NEAR(robot.rest_joints_rad[2], 0.10, 1e-12);
  EXPECT_EQ(shot.actors[0].seat_prop, "shelf");
  EXPECT_EQ(shot.actors[0].arms, std::vector<std::string>{"right"});
  EXPECT_EQ(shot.sites[2].bone, "tool");
}

TEST(TaskScript, SentencesAndMapFormsCompileToTheSameTasks) {
  const Shot shot = compileTaskScript(kScripts / "every_verb.yaml");
  ASSERT_EQ(shot.tasks.size(), 13u);
  // Pairs (sentence, map form) in every_verb.yaml: 0-1, 3-4, 5-6, 7-8, 9-10, 11-12.
  for (auto [a, b] : {std::pair{0, 1}, {3, 4}, {5, 6}, {7, 8}, {9, 10}, {11, 12}}) {
    SCOPED_TRACE(shot.tasks[a].text);
    const TaskSpec& s = shot.tasks[a];
    const TaskSpec& m = shot.tasks[b];
    EXPECT_EQ(s.verb, m.verb);
    EXPECT_EQ(s.object, m.object);
    EXPECT_EQ(s.target, m.target);
    EXPECT_EQ(s.text, m.text);
    EXPECT_EQ(s.goal.has_value(), m.goal.has_value());
    if (s.goal && m.goal) {
      EXPECT_TRUE(s.goal->position_m.isApprox(m.goal->position_m));
      ASSERT_TRUE(s.goal->rotation && m.goal->rotation);
      EXPECT_TRUE(s.goal->rotation->isApprox(*m.goal->rotation));
    }
    EXPECT_EQ(s.at_xy_m.has_value(), m.at_xy_m.has_value());
    EXPECT_EQ(s.yaw_rad.has_value(), m.yaw_rad.has_value());
  }
  EXPECT_EQ(shot.tasks[0].verb, TaskVerb::kPut);
  EXPECT_EQ(shot.tasks[2].verb, TaskVerb::kMove);
  EXPECT_EQ(shot.tasks[2].target, "above");
  ASSERT_TRUE(shot.tasks[3].goal);
  EXPECT_TRUE(shot.tasks[3].goal->position_m.isApprox(Eigen::Vector3d(0.4, 0.1, 1.0)));
  EXPECT_EQ(shot.tasks[3].text, "move cup to [0.4, 0.1, 1] rpy [0, 0, 90]");
  EXPECT_EQ(shot.tasks[5].verb, TaskVerb::kGive);
  EXPECT_EQ(shot.tasks[7].verb, TaskVerb::kPickUp);
  EXPECT_EQ(shot.tasks[9].verb, TaskVerb::kPlace);
  ASSERT_TRUE(shot.tasks[9].at_xy_m && shot.tasks[9].yaw_rad);
  EXPECT_TRUE(shot.tasks[9].at_xy_m->isApprox(Eigen::Vector2d(0.2, -0.1)));
  EXPECT_NEAR(*shot.tasks[9].yaw_rad, 30 * kDeg, 1e-12);
  EXPECT_EQ(shot.tasks[11].verb, TaskVerb::kHold);
}

TEST(TaskScript, DefaultsApplyWhenKeysAreLeftOut) {
  const Shot shot = compileText(kScene);
  EXPECT_EQ(shot.name, "inline");  // the script's file stem
  EXPECT_DOUBLE_EQ(shot.fps, 24.0);
  EXPECT_FALSE(shot.camera);
  EXPECT_TRUE(shot.tasks.empty());
  EXPECT_EQ(shot.actors[0].rest, "home");
  EXPECT_TRUE(shot.actors[0].arms.empty());
  EXPECT_TRUE(shot.objects[0].support_xy_m.isZero());
  EXPECT_TRUE(
      shot.objects[0].world_from_object.translation().isApprox(Eigen::Vector3d(0.5, 0, 0.72)));
}

TEST(TaskScript, ObjectsCarryTheirParsedGraspSet) {
  // kScene's only arm is a robot: of grasps.yaml's three grasps (left hand, right hand,
  // gripper) only the gripper's is usable, and check -v is told about the other two.
  const Shot shot = compileText(kScene);
  const planner::GraspSet& set = shot.objects[0].grasp_set;
  ASSERT_EQ(set.grasps.size(), 3u);
  EXPECT_EQ(set.object, "cup");
  EXPECT_EQ(set.grasps[2].effectors[0].effector, "gripper");
  // orientation_wxyz [0, 1, 0, 0]: a half turn about x.
  EXPECT_TRUE(set.grasps[2].effectors[0].object_from_effector.linear().isApprox(
      Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()));
  EXPECT_EQ(shot.objects[0].usable_grasps, std::vector<int>{2});
  EXPECT_EQ(shot.warnings.size(), 2u);  // one per effector the scene lacks
}

TEST(TaskScript, RestNamesAConfigurationTheActorHas) {
  const fs::path arm6 = fs::path(INTENT_TEST_DIR).parent_path() / "assets/robots/arm6/arm6.urdf";
  const Shot shot =
      compileText("actors:\n  - {name: robot, urdf: " + arm6.string() + ", rest: vertical}\n");
  EXPECT_EQ(shot.actors[0].rest, "vertical");
  // arm6.limits.yaml: vertical = joint1..joint6 all 0.
  EXPECT_EQ(shot.actors[0].rest_named_joints.size(), 6u);
  EXPECT_DOUBLE_EQ(shot.actors[0].rest_named_joints.at("joint3"), 0.0);
  EXPECT_EQ(errorOf("actors:\n  - {name: robot, urdf: ../files/arm.urdf, rest: banana}\n"),
            "2:50: unknown rest configuration 'banana' for actor 'robot'; this robot has "
            "'home', or give the joint values as a list");
  EXPECT_EQ(errorOf("actors:\n  - {name: robot, urdf: ../files/arm.urdf, rest: [1, 2]}\n"),
            "2:50: rest of actor 'robot' gives 2 joint values, but its robot (arm.urdf) has 1 "
            "movable joint: shoulder");
  // arm.urdf's shoulder is limited to [-3, 3] rad = [-171.9, 171.9] deg.
  EXPECT_EQ(compileText("actors:\n  - {name: robot, urdf: ../files/arm.urdf, rest: [171 deg]}\n")
                .actors[0]
                .rest_joints_rad.size(),
            1u);
  EXPECT_EQ(errorOf("actors:\n  - {name: robot, urdf: ../files/arm.urdf, rest: [172]}\n"),
            "2:51: rest value of joint 'shoulder' is 172 deg, outside its limits [-171.887, "
            "171.887] deg");
}

TEST(TaskScript, ArticlesAndQuotedSentencesAreAccepted) {
  const Shot shot = compileText(kScene +
                                "tasks:\n"
                                "  - put the cup on the goal\n"
                                "  - \"Move cup to goal\"\n");
  ASSERT_EQ(shot.tasks.size(), 2u);
  EXPECT_EQ(shot.tasks[0].text, "put cup on goal");
  EXPECT_EQ(shot.tasks[1].verb, TaskVerb::kMove);
}

TEST(TaskScript, AQuoteLeftOpenIsASyntaxErrorAtTheQuote) {
  // yaml-cpp ends an unclosed quoted scalar at the end of the text without complaint.
  const std::string open_double = " is never closed; the quoted text runs to the end of the file";
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - \"put cup on goal"),
            "10:5: YAML syntax: this quote (\")" + open_double);
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - 'put cup on goal\n"),
            "10:5: YAML syntax: this quote (')" + open_double);
  // Left open in the middle, it swallows the rest of the file: still an error at the quote.
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - \"put cup on goal\n  - put cup on table\n"),
            "10:5: YAML syntax: this quote (\")" + open_double);
  // Escaped and doubled quotes inside closed scalars are not openings.
  EXPECT_EQ(compileText(kScene + "description: \"a \\\" b\"\ntasks:\n  - 'put cup on goal'\n")
                .tasks.size(),
            1u);
  EXPECT_EQ(compileText(kScene + "description: 'it''s'\n").tasks.size(), 0u);
}

TEST(TaskScript, ErrorsPointAtTheOffendingWord) {
  // Line 10 is the task; the plain scalar starts at column 5; "cupp" at offset 4.
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - put cupp on goal\n"),
            "10:9: unknown object 'cupp' as the object to act on (did you mean 'cup'?)");
  // In a double-quoted sentence the quote shifts every word by one column.
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - \"put cup on gaol\"\n"),
            "10:17: unknown site or prop 'gaol' as where to put it (did you mean 'goal'?)");
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - move cup to [0.1, 0.2, oops]\n"),
            "10:28: the goal position: expected a length (m, cm or mm; default m), got 'oops'");
  EXPECT_EQ(errorOf(kScene + "tasks:\n  - {give: cup, to: table}\n"),
            "10:21: 'table' is a prop, but who to give it to must be an actor");
}

TEST(TaskScript, ErrorsNameTheFileAsGiven) {
  try {
    compileTaskScriptText("fps: 0\n", "some/dir/shot.yaml");
    FAIL() << "fps 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(),
              "some/dir/shot.yaml:1:6: error: fps is 0; frame rates are between 1 and 240");
  }
}

TEST(TaskScript, MissingScriptIsAnInputError) {
  try {
    compileTaskScript(kScripts / "no_such_script.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such task script"), std::string::npos);
  }
}

// Seeded mutation property test: random edits of a valid script either compile or throw
// InputError with a 1-based location - never another exception, never a crash.
TEST(TaskScript, RandomMutationsFailOnlyWithInputErrors) {
  const std::string seed_text = kScene + "camera: {position: [2, 0, 1], look_at: [0, 0, 1]}\n" +
                                "tasks:\n  - put cup on goal\n  - {place: cup, on: table, at: "
                                "[0.1, 0.1], yaw: 30}\n";
  const std::string alphabet = " \n\t:-[]{},#&*!|>'\"%@`0123456789.abcxyz";
  planner::Random random(42);
  int compiled = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = seed_text;
    const int edits = static_cast<int>(random.uniformInt(1, 4));
    for (int e = 0; e < edits; ++e) {
      const size_t at =
          static_cast<size_t>(random.uniformInt(0, static_cast<std::int64_t>(text.size()) - 1));
      const char c = alphabet[static_cast<size_t>(
          random.uniformInt(0, static_cast<std::int64_t>(alphabet.size()) - 1))];
      switch (random.uniformInt(0, 2)) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<long>(at), c);
          break;
        default:
          text.erase(at, 1);
          break;
      }
    }
    try {
      compileText(text);
      ++compiled;
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_GE(e.where().line, 1) << text;
      EXPECT_GE(e.where().column, 1) << text;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(compiled, 0);
}

}  // namespace
}  // namespace intent::app
