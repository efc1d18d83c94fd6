// Import tests of the grasp-set files (docs/grasp-sets.md): sizes like the paper's (Koga et
// al. 1994, §5: 212 grasps for the glasses, 289 for the chess box), classes that match the
// number of effectors, finite and normalised poses, finger postures with the rig's 19 keys
// inside the joint limits (or the gripper's 3 inside the URDF limits), and contact points that
// lie on the object's surface.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Vector3d;

Vector3d vec3(const YAML::Node& n) {
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

struct Limits {
  std::map<std::string, std::pair<double, double>> hand_rad;     // posture key -> limits
  std::map<std::string, std::pair<double, double>> gripper_rad;  // joint -> limits
};

Limits loadLimits() {
  Limits l;
  const YAML::Node rig = YAML::LoadFile(assetPath("human/human.rig.yaml"));
  for (const auto& b : rig["bones"])
    for (const auto& d : b["dofs"])
      if (d["posture_key"])
        l.hand_rad[d["posture_key"].as<std::string>()] = {d["min_deg"].as<double>() * M_PI / 180,
                                                          d["max_deg"].as<double>() * M_PI / 180};
  const auto model = urdf::parseURDFFile(assetPath("robots/arm6/arm6.urdf"));
  for (int i = 1; i <= 3; ++i) {
    const auto j = model->getJoint("finger" + std::to_string(i) + "_joint");
    l.gripper_rad[j->name] = {j->limits->lower, j->limits->upper};
  }
  return l;
}

class GraspSet : public ::testing::TestWithParam<std::string> {};

TEST_P(GraspSet, EveryGraspIsWellFormed) {
  const std::string object = GetParam();
  const YAML::Node file = YAML::LoadFile(assetPath("props/" + object + ".grasps.yaml"));
  const Limits limits = loadLimits();
  ASSERT_EQ(file["object"].as<std::string>(), object);
  const YAML::Node grasps = file["grasps"];
  ASSERT_TRUE(grasps.IsSequence());
  EXPECT_EQ(file["counts"]["total"].as<std::size_t>(), grasps.size());
  std::map<std::string, std::size_t> classes;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const YAML::Node g = grasps[i];
    EXPECT_EQ(g["id"].as<std::size_t>(), i);
    const std::size_t n = g["effectors"].size();
    const std::string cls = g["class"].as<std::string>();
    ++classes[cls];
    EXPECT_EQ(cls, n == 1 ? "one_arm" : n == 2 ? "two_arm" : "three_arm") << i;
    std::set<std::string> used;
    for (const auto& e : g["effectors"]) {
      const std::string eff = e["effector"].as<std::string>();
      EXPECT_TRUE(eff == "left_hand" || eff == "right_hand" || eff == "gripper") << eff;
      EXPECT_TRUE(used.insert(eff).second) << "effector used twice in grasp " << i;
      const Vector3d p = vec3(e["position"]);
      EXPECT_TRUE(p.allFinite()) << i;
      EXPECT_LT(p.norm(), 1.0) << i;
      const auto q = e["orientation_wxyz"].as<std::vector<double>>();
      ASSERT_EQ(q.size(), 4u);
      double norm2 = 0;
      for (double c : q) {
        EXPECT_TRUE(std::isfinite(c));
        norm2 += c * c;
      }
      EXPECT_NEAR(std::sqrt(norm2), 1.0, 1e-6) << i;
      const YAML::Node fingers = e["fingers"];
      const auto& expected = eff == "gripper" ? limits.gripper_rad : limits.hand_rad;
      EXPECT_EQ(fingers.size(), expected.size()) << i;
      for (const auto& [key, range] : expected) {
        ASSERT_TRUE(fingers[key]) << key << " in grasp " << i;
        const double v = fingers[key].as<double>();
        EXPECT_GE(v, range.first - 1e-4) << key << " in grasp " << i;
        EXPECT_LE(v, range.second + 1e-4) << key << " in grasp " << i;
      }
    }
  }
  EXPECT_EQ(file["counts"]["one_arm"].as<std::size_t>(), classes["one_arm"]);
  EXPECT_EQ(file["counts"]["two_arm"].as<std::size_t>(), classes["two_arm"]);
  EXPECT_EQ(file["counts"]["three_arm"].as<std::size_t>(), classes["three_arm"]);
}

// The hand's contact point (pinch point or palm centre, from the rig file) and the gripper's
// tool origin must lie on, or just inside, the object's mesh.
TEST_P(GraspSet, ContactPointsTouchTheObject) {
  const std::string object = GetParam();
  const YAML::Node file = YAML::LoadFile(assetPath("props/" + object + ".grasps.yaml"));
  const YAML::Node rig = YAML::LoadFile(assetPath("human/human.rig.yaml"));
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(assetPath("props/" + object + ".glb"), aiProcess_Triangulate);
  ASSERT_TRUE(scene);
  const auto tris = worldTriangles(scene);
  int checked = 0;
  for (const auto& g : file["grasps"]) {
    for (const auto& e : g["effectors"]) {
      const std::string eff = e["effector"].as<std::string>();
      const auto q = e["orientation_wxyz"].as<std::vector<double>>();
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
      pose.translation() = vec3(e["position"]);
      const std::string posture = e["posture"].as<std::string>();
      if (eff == "gripper") {
        // The tool origin sits inside the part it closes on (a handle, the bar, the mug).
        const double d = distanceToMesh(pose.translation(), tris);
        EXPECT_LT(d, 0.045) << object << " gripper grasp";
      } else {
        // A coarse placement check of pinches (grasp_physics_test checks every pad of every
        // posture to 1 mm): the pinch point lies within the pinched part's radius (at most the
        // mug handle's 6 mm tube) plus 2 mm of the surface. Palm grasps and wraps are left to
        // the physical check: the hand rolls until the palm's edge and the thenar touch, and a
        // wrap holds the part under the fingers, so the rig's palm_point need not touch.
        if (posture != "pinch") continue;
        const YAML::Node hand = rig["hands"][eff == "left_hand" ? "left" : "right"];
        const double d = distanceToMesh(pose * vec3(hand["pinch_point"]), tris);
        EXPECT_LT(d, 0.008) << object << " " << posture << " " << eff;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Props, GraspSet, ::testing::Values("glasses", "chess_box", "bar", "mug"));

TEST(GraspSetSizes, MatchThePapersGlassesAndChessBox) {
  const YAML::Node glasses = YAML::LoadFile(assetPath("props/glasses.grasps.yaml"));
  const YAML::Node box = YAML::LoadFile(assetPath("props/chess_box.grasps.yaml"));
  // Paper: 212 and 289 candidates; the sets keep the candidates that pass the physical check
  // (docs/grasp-sets.md), which must leave sets of the paper's order.
  EXPECT_GE(glasses["grasps"].size(), 150u);
  EXPECT_GE(box["grasps"].size(), 250u);
  // The glasses are held with one hand per grasp, by either hand, equally (mirror images).
  std::map<std::string, int> hands;
  for (const auto& g : glasses["grasps"]) {
    EXPECT_EQ(g["class"].as<std::string>(), "one_arm");
    ++hands[g["effectors"][0]["effector"].as<std::string>()];
  }
  EXPECT_EQ(hands.size(), 2u);
  EXPECT_EQ(hands["left_hand"], hands["right_hand"]);
  // The chess box needs two hands, or both hands and the robot (Fig. 6).
  std::map<std::string, std::set<std::string>> effectors_by_class;
  for (const auto& g : box["grasps"]) {
    std::set<std::string> e;
    for (const auto& x : g["effectors"]) e.insert(x["effector"].as<std::string>());
    effectors_by_class[g["class"].as<std::string>()].insert(e.begin(), e.end());
    if (g["class"].as<std::string>() == "two_arm") {
      EXPECT_EQ(e, (std::set<std::string>{"left_hand", "right_hand"}));
    }
    if (g["class"].as<std::string>() == "three_arm") {
      EXPECT_EQ(e, (std::set<std::string>{"left_hand", "right_hand", "gripper"}));
    }
  }
  EXPECT_EQ(effectors_by_class.count("one_arm"), 0u);
  EXPECT_EQ(effectors_by_class.count("two_arm"), 1u);
  EXPECT_EQ(effectors_by_class.count("three_arm"), 1u);
}

TEST(GraspSetSizes, BarIsGraspableAtBothEndsAndTheCentre) {
  const YAML::Node bar = YAML::LoadFile(assetPath("props/bar.grasps.yaml"));
  int ends_pos = 0, ends_neg = 0, centre = 0;
  for (const auto& g : bar["grasps"]) {
    const auto x = vec3(g["effectors"][0]["position"]).x();
    if (x > 0.3) ++ends_pos;
    if (x < -0.3) ++ends_neg;
    if (std::abs(x) < 0.1) ++centre;
  }
  EXPECT_GT(ends_pos, 10);
  EXPECT_GT(ends_neg, 10);
  EXPECT_GT(centre, 10);
}

}  // namespace
}  // namespace intent::asset_test
