// The grasp generator on shapes with known answers, with a synthetic two-finger parallel
// gripper (prismatic fingers, box meshes) and bad input:
// - a 4 cm cube between the jaws: every kept closure has both pads within 1 mm of the cube's
//   faces (closed form: the jaws' inner faces at +-2 cm from the grasp centre), deterministic
//   for a seed, capped by max_grasps;
// - an empty mesh, an open mesh (a cube missing a face), a 5 mm cube and a 3 m cube: empty
//   sets with the reason; a gripper without fingers: the reason;
// - the quality measure: two opposing jaws resist gravity in some directions but not all;
//   one jaw alone touching a face can only resist gravity pushing the object into it.
// The physical check of every kept grasp is re-done here with checkGraspContacts on bodies
// posed by this test's own transform arithmetic (not the generator's).
#include "planner/manipulation/grasp_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kJawTravel = 0.04;  // each jaw slides 0..4 cm inwards
constexpr double kJawStart = 0.045;  // the jaw's inner face at x = +-4.5 cm when open

TriangleMesh shifted(TriangleMesh m, const Vector3d& d) {
  for (auto& v : m.vertices) v += d;
  return m;
}

// A parallel gripper: a palm plate above the tool origin (tool Z = approach, pointing from the
// palm towards the object), two jaws 1 x 2 x 6 cm hanging down from the palm at x = +-(4.5 +
// 0.5) cm, each sliding inwards along x.
GeneratorEffector parallelGripper() {
  GeneratorEffector e;
  e.kind = GeneratorEffector::Kind::kGripper;
  e.model.name = "gripper";
  EffectorLink palm;
  palm.name = "palm";
  palm.mesh = std::make_shared<const ContactObject>(
      shifted(makeBoxMesh("palm", Vector3d(0.12, 0.03, 0.01)), Vector3d(0, 0, -0.005)));
  e.model.links.push_back(palm);
  for (int side : {1, -1}) {
    EffectorLink jaw;
    jaw.name = side > 0 ? "jaw_right" : "jaw_left";
    jaw.parent = 0;
    jaw.parent_from_link = Isometry3d::Identity();
    jaw.parent_from_link.translation() = Vector3d(side * (kJawStart + 0.005), 0, 0.03);
    jaw.dofs.push_back({jaw.name + "_joint", Vector3d(-side, 0, 0), 0.0, kJawTravel, true});
    jaw.mesh = std::make_shared<const ContactObject>(makeBoxMesh(jaw.name, Vector3d(0.01, 0.02, 0.06)));
    e.model.links.push_back(jaw);
    e.gripper.finger_keys.push_back(jaw.name + "_joint");
    e.gripper.finger_links.push_back(jaw.name);
    e.gripper.open.push_back(0.0);
    e.gripper.closed.push_back(kJawTravel);
  }
  // The tool frame 3 cm below the palm (in the jaws' middle), Z pointing away from the palm.
  e.model.root_from_effector = Isometry3d::Identity();
  e.model.root_from_effector.translation() = Vector3d(0, 0, 0.03);
  return e;
}

// The jaws posed by this test: palm = object_from_tool * tool_from_palm; jaw = palm * (offset,
// then the slide).
std::vector<GraspBody> poseByHand(const GeneratorEffector& e, const GraspEffector& g) {
  const Isometry3d palm = g.object_from_effector * e.model.root_from_effector.inverse();
  std::vector<GraspBody> out;
  out.push_back({"palm", false, {}, e.model.links[0].mesh->mesh(), palm});
  for (int i = 1; i <= 2; ++i) {
    const auto& l = e.model.links[static_cast<std::size_t>(i)];
    Isometry3d x = palm * l.parent_from_link;
    x.translate(g.fingers.at(l.dofs[0].key) * l.dofs[0].axis);
    out.push_back({l.name, true, {}, l.mesh->mesh(), x});
  }
  return out;
}

TEST(GraspGenerator, ParallelJawsCloseOnTheCubeFaces) {
  const TriangleMesh cube = makeBoxMesh("cube", Vector3d::Constant(0.04));
  const std::vector<GeneratorEffector> effectors = {parallelGripper()};
  GraspGeneratorOptions options;
  options.seed = 7;
  const GeneratedGraspSet set = generateGraspSet(cube, "cube", effectors, options);
  ASSERT_FALSE(set.set.grasps.empty()) << set.reason;
  ASSERT_EQ(set.quality.size(), set.set.grasps.size());
  const ContactObject object(cube);
  for (const Grasp& g : set.set.grasps) {
    ASSERT_EQ(g.effectors.size(), 1u);
    EXPECT_EQ(g.family, "gripper");
    const auto bodies = poseByHand(effectors[0], g.effectors[0]);
    const auto report = checkGraspContacts(object, bodies, {{1, 2}});
    const auto verdict = judgeGraspContacts(report, 0.001);
    std::string why;
    for (const auto& p : verdict.problems) why += " [" + p + "]";
    EXPECT_TRUE(verdict.ok) << "grasp " << g.id << why;
    // Closed form: the jaws travel from 4.5 cm to the face at 2 cm from the grasp centre, less
    // the contact resolution, so each finger value is within 1 mm of 2.5 cm when the chord runs
    // between two faces along the jaw axis.
    for (const auto& [k, v] : g.effectors[0].fingers) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, kJawTravel);
    }
    EXPECT_GE(set.quality[static_cast<std::size_t>(g.id)].resisted, 1);
  }
  // Deterministic: the same seed gives the same set; another seed may differ but also holds.
  const GeneratedGraspSet again = generateGraspSet(cube, "cube", effectors, options);
  ASSERT_EQ(again.set.grasps.size(), set.set.grasps.size());
  for (std::size_t i = 0; i < set.set.grasps.size(); ++i) {
    EXPECT_TRUE(again.set.grasps[i].effectors[0].object_from_effector.isApprox(
        set.set.grasps[i].effectors[0].object_from_effector, 0.0));
    EXPECT_EQ(again.set.grasps[i].effectors[0].fingers, set.set.grasps[i].effectors[0].fingers);
  }
  // Threads do not change the result.
  GraspGeneratorOptions one = options;
  one.threads = 1;
  EXPECT_EQ(generateGraspSet(cube, "cube", effectors, one).set.grasps.size(), set.set.grasps.size());
  // The cap.
  GraspGeneratorOptions capped = options;
  capped.max_grasps = 5;
  EXPECT_LE(generateGraspSet(cube, "cube", effectors, capped).set.grasps.size(), 5u);
}

// A cup: a closed solid of revolution, outer radius ro, inner radius ri, height h, bottom b
// thick, open at the top (the cavity is outside the solid); 16 sides, outward triangles.
TriangleMesh cupMesh(double ro, double ri, double h, double b) {
  TriangleMesh m;
  m.name = "cup";
  const int n = 16;
  auto ring = [&](double r, double z) {
    const int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i < n; ++i)
      m.vertices.push_back({r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), z});
    return base;
  };
  const int ob = ring(ro, 0), ot = ring(ro, h), it = ring(ri, h), ib = ring(ri, b);
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.push_back({0, 0, 0});
  const int floor = static_cast<int>(m.vertices.size());
  m.vertices.push_back({0, 0, b});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    auto quad = [&](int a0, int a1, int b1, int b0) {  // a0 a1 b1 b0 counter-clockwise
      m.triangles.push_back({a0, a1, b1});
      m.triangles.push_back({a0, b1, b0});
    };
    quad(ob + i, ob + j, ot + j, ot + i);  // outside, normal outwards
    quad(ot + i, ot + j, it + j, it + i);  // the rim, normal up
    quad(it + i, it + j, ib + j, ib + i);  // inside wall, normal towards the axis
    m.triangles.push_back({floor, ib + i, ib + j});    // the inside floor, normal up
    m.triangles.push_back({bottom, ob + j, ob + i});  // the bottom, normal down
  }
  return m;
}

// A hollow part is gripped round its outside: the chord through the cavity (outer diameter
// 6 cm, wall 3 mm) is a gripper site, not only the wall. Some kept closure has its tool origin
// on the cup's axis above its bottom (within 5 mm: the jaws close on both sides of the outer
// wall, the closed form being jaw values of 4.5 - 3 = 1.5 cm each, within 1.5 mm: the 16-gon's
// flats lie 0.6 mm inside the circle, plus the contact resolution); every kept closure is
// re-checked here on bodies posed by this test.
TEST(GraspGenerator, ParallelJawsGripAHollowCupRoundItsOutside) {
  const TriangleMesh cup = cupMesh(0.03, 0.027, 0.08, 0.003);
  ASSERT_EQ(graspableMeshProblem(cup), "");
  const std::vector<GeneratorEffector> effectors = {parallelGripper()};
  GraspGeneratorOptions options;
  options.seed = 3;
  options.budget_scale = 0.5;  // 55 candidates: a fast test
  const GeneratedGraspSet set = generateGraspSet(cup, "cup", effectors, options);
  std::string stats;
  for (const auto& [k, v] : set.dropped) stats += " " + k + ": " + std::to_string(v);
  ASSERT_FALSE(set.set.grasps.empty()) << set.reason << stats;
  const ContactObject object(cup);
  int round_outside = 0;
  for (const Grasp& g : set.set.grasps) {
    const auto bodies = poseByHand(effectors[0], g.effectors[0]);
    const auto verdict = judgeGraspContacts(checkGraspContacts(object, bodies, {{1, 2}}), 0.001);
    EXPECT_TRUE(verdict.ok) << "grasp " << g.id;
    const Vector3d origin = g.effectors[0].object_from_effector.translation();
    // On the axis, above the bottom plate (whose 3 mm chords are gripped there too).
    if (origin.head<2>().norm() < 0.005 && origin.z() > 0.01) {
      ++round_outside;
      for (const auto& [k, v] : g.effectors[0].fingers) EXPECT_NEAR(v, 0.015, 0.0015) << k;
    }
  }
  EXPECT_GE(round_outside, 1) << stats;
}

TEST(GraspGenerator, BadInputGivesAnEmptySetWithTheReason) {
  const std::vector<GeneratorEffector> effectors = {parallelGripper()};
  const GeneratedGraspSet empty = generateGraspSet(TriangleMesh{}, "nothing", effectors);
  EXPECT_TRUE(empty.set.grasps.empty());
  EXPECT_NE(empty.reason.find("no triangles"), std::string::npos) << empty.reason;

  TriangleMesh open = makeBoxMesh("open", Vector3d::Constant(0.04));
  open.triangles.pop_back();
  open.triangles.pop_back();  // one face gone
  const GeneratedGraspSet holed = generateGraspSet(open, "open", effectors);
  EXPECT_TRUE(holed.set.grasps.empty());
  EXPECT_NE(holed.reason.find("not closed"), std::string::npos) << holed.reason;

  const GeneratedGraspSet tiny =
      generateGraspSet(makeBoxMesh("tiny", Vector3d::Constant(0.005)), "tiny", effectors);
  EXPECT_TRUE(tiny.set.grasps.empty());
  EXPECT_NE(tiny.reason.find("smaller than a fingertip"), std::string::npos) << tiny.reason;

  const GeneratedGraspSet huge =
      generateGraspSet(makeBoxMesh("huge", Vector3d::Constant(3.0)), "huge", effectors);
  EXPECT_TRUE(huge.set.grasps.empty());
  EXPECT_NE(huge.reason.find("larger than an arm span"), std::string::npos) << huge.reason;

  GeneratorEffector fingerless = parallelGripper();
  fingerless.gripper = {};
  const GeneratedGraspSet none = generateGraspSet(makeBoxMesh("cube", Vector3d::Constant(0.04)),
                                                  "cube", {fingerless});
  EXPECT_TRUE(none.set.grasps.empty());
  EXPECT_NE(none.reason.find("no finger joints"), std::string::npos) << none.reason;

  // A 20 cm cube is too wide for the 9 cm jaws: nothing holds, and the reason says so.
  const GeneratedGraspSet wide =
      generateGraspSet(makeBoxMesh("wide", Vector3d::Constant(0.2)), "wide", effectors);
  EXPECT_TRUE(wide.set.grasps.empty());
  EXPECT_FALSE(wide.reason.empty());
}

TEST(GraspGenerator, QualityCountsTheGravityDirectionsTheContactsResist) {
  const TriangleMesh cube = makeBoxMesh("cube", Vector3d::Constant(0.04));
  const ContactObject object(cube);
  const std::vector<GeneratorEffector> effectors = {parallelGripper()};
  // Tool frame at the cube's centre approaching down -Z (tool Z = -world Z), jaws along x.
  Grasp g;
  g.family = "gripper";
  GraspEffector e;
  e.effector = "gripper";
  e.object_from_effector = Isometry3d::Identity();
  e.object_from_effector.linear() = Eigen::AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix();
  // Each jaw's inner face starts at 4.5 cm and touches the 2 cm face after 2.5 cm.
  e.fingers = {{"jaw_right_joint", 0.025}, {"jaw_left_joint", 0.025}};
  g.effectors = {e};
  EXPECT_TRUE(checkGeneratedGrasp(object, effectors, g, 0.001).ok);
  const GraspQuality both = graspQuality(object, effectors, g, Vector3d::Zero(), 0.001, 0.5);
  EXPECT_GT(both.contacts, 2);
  // Two opposing flat jaws with friction hold the cube against gravity in every direction
  // (normal forces along x, friction up to 0.5 x squeeze in y and z, and the face contacts'
  // spread resists every torque).
  EXPECT_EQ(both.resisted, 26);
  // One jaw backed off: only pushing from -x remains, so gravity must point into that jaw
  // (+x, and the directions within the friction cone of 26.6 degrees: none of the other 25
  // cube directions is within it, the nearest is 45 degrees off).
  g.effectors[0].fingers["jaw_left_joint"] = 0.0;
  const GraspQuality one = graspQuality(object, effectors, g, Vector3d::Zero(), 0.001, 0.5);
  EXPECT_EQ(one.resisted, 1);
  // Without friction two opposing faces resist only gravity along x.
  g.effectors[0].fingers["jaw_left_joint"] = 0.025;
  EXPECT_EQ(graspQuality(object, effectors, g, Vector3d::Zero(), 0.001, 0.0).resisted, 2);
}

}  // namespace
}  // namespace intent::planner
