// `intent grasps` (issue 14; docs/cli.md): the written file loads back through
// app/grasp_set_reader for the scene's arms, the same input and seed write the same bytes,
// --max-grasps caps the set; bad input is a located error, exit 2 and nothing written: an empty
// model file, a mesh with holes, an object smaller than a fingertip or larger than an arm span,
// an actor model without a rig file (no finger bones), a URDF without finger joints; a usable
// object no given effector can hold (the chess box, heavy-looking, for the gripper alone) exits
// 1 with the reason, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/grasp_set_reader.hpp"
#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;
using testing::runIntent;

std::string asset(const std::string& rel) { return std::string(INTENT_SOURCE_DIR) + "/assets/" + rel; }
const std::string kModels = "/usr/share/assimp/models/";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("intent-grasps-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

GraspEffectorCatalogue scene() {
  static const RigFile rig = readRigFile(asset("human/human.rig.yaml"));
  static const UrdfRobot robot = parseUrdfFile(asset("robots/arm6/arm6.urdf"));
  GraspEffectorCatalogue c;
  c.arms["left_hand"].push_back(humanHandArm("human", "left", &rig));
  c.arms["right_hand"].push_back(humanHandArm("human", "right", &rig));
  c.arms["gripper"].push_back(robotGripperArm("robot", robot));
  return c;
}

TEST(GraspsCommand, WritesASetThatLoadsBackAndIsDeterministic) {
  const fs::path out = scratch("bar.grasps.yaml"), again = scratch("bar2.grasps.yaml");
  const std::vector<std::string> args = {"grasps", asset("props/bar.glb"), "--for", asset("human/human.glb"),
                                         "--for", asset("robots/arm6/arm6.urdf"), "-o"};
  auto a = args, b = args;
  a.push_back(out.string());
  b.push_back(again.string());
  const auto r = runIntent(a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  const GraspSetReading reading = readGraspSet(out, scene());
  EXPECT_GT(reading.set.grasps.size(), 0u);
  EXPECT_EQ(reading.usable.size(), reading.set.grasps.size());
  ASSERT_EQ(runIntent(b).exit_code, 0);
  EXPECT_EQ(testing::readWholeFile(out), testing::readWholeFile(again));
  const fs::path capped = scratch("capped.grasps.yaml");
  auto c = args;
  c.push_back(capped.string());
  c.insert(c.end(), {"--max-grasps", "4"});
  ASSERT_EQ(runIntent(c).exit_code, 0);
  EXPECT_LE(readGraspSet(capped, scene()).set.grasps.size(), 4u);
}

// Runs a bad case: exit `code`, stderr mentions `what`, nothing written.
void expectRefused(std::vector<std::string> args, int code, const std::string& what) {
  const fs::path out = scratch("refused.grasps.yaml");
  fs::remove(out);
  args.insert(args.end(), {"-o", out.string()});
  const auto r = runIntent(args);
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(GraspsCommand, BadInputIsRefusedWithTheReason) {
  const std::string arm6 = asset("robots/arm6/arm6.urdf"), human = asset("human/human.glb");
  expectRefused({"grasps", kModels + "invalid/empty.off", "--for", arm6}, 2, "empty");
  expectRefused({"grasps", kModels + "OFF/Wuson.off", "--for", arm6}, 2,
                "not closed (412 edges bound only one triangle)");
  expectRefused({"grasps", kModels + "OFF/Cube.off", "--scale", "0.005", "--for", arm6}, 2,
                "smaller than a fingertip");
  expectRefused({"grasps", kModels + "OFF/Cube.off", "--scale", "3", "--for", arm6}, 2,
                "larger than an arm span");
  expectRefused({"grasps", asset("props/mug.glb"), "--for", asset("props/mug.glb")}, 2, "rig file");
  // A URDF whose tool has no finger joints.
  const fs::path urdf = scratch("nofingers.urdf");
  std::ofstream(urdf) << "<robot name=\"stick\"><link name=\"base\"/><link name=\"tool\"/>"
                         "<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"tool\"/></joint></robot>";
  expectRefused({"grasps", asset("props/mug.glb"), "--for", urdf.string()}, 2, "no finger joints");
  expectRefused({"grasps", asset("props/mug.glb")}, 2, "--for");
  expectRefused({"grasps", asset("props/mug.glb"), "--for", arm6, "--max-grasps", "0"}, 2, "--max-grasps");
  // Usable, but too heavy-looking for the gripper alone: exit 1 with the reason.
  expectRefused({"grasps", asset("props/chess_box.glb"), "--for", arm6}, 1, "too large or heavy for one hand");
}

}  // namespace
}  // namespace intent::app
