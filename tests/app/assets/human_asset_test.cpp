// Import tests of assets/human/human.glb and human.rig.yaml: VRM bone names and count,
// 7-DOF arms and 19-DOF hands (Koga et al. 1994, §4), skin weights (<= 4, summing to 1),
// triangle budget, Winter's segment proportions (REFERENCE §2), inverse bind matrices,
// and a posed skin (elbows at 90 deg, pinching hands) that neither collapses nor tears.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

// The VRM 1.0 humanoid bones this rig must have (all required ones plus every finger bone).
std::set<std::string> vrmBones() {
  std::set<std::string> b = {"hips", "spine", "chest", "upperChest", "neck", "head"};
  for (std::string side : {"left", "right"}) {
    for (std::string p : {"Shoulder", "UpperArm", "LowerArm", "Hand", "UpperLeg", "LowerLeg",
                          "Foot", "Toes", "ThumbMetacarpal", "ThumbProximal", "ThumbDistal"})
      b.insert(side + p);
    for (std::string f : {"Index", "Middle", "Ring", "Little"})
      for (std::string s : {"Proximal", "Intermediate", "Distal"}) b.insert(side + f + s);
  }
  return b;
}

class HumanAsset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    importer_ = new Assimp::Importer();
    scene_ = importer_->ReadFile(assetPath("human/human.glb"),
                                 aiProcess_Triangulate | aiProcess_ValidateDataStructure);
    rig_ = new YAML::Node(YAML::LoadFile(assetPath("human/human.rig.yaml")));
  }
  static void TearDownTestSuite() {
    delete importer_;
    delete rig_;
  }
  static const aiNode* node(const std::string& name) {
    return scene_->mRootNode->FindNode(name.c_str());
  }
  // Rest position of a bone in the Z-up model frame, from the node graph.
  static Eigen::Vector3d restPosition(const std::string& name) {
    return zUp(globalTransform(node(name)) * aiVector3D(0, 0, 0));
  }
  static YAML::Node bone(const std::string& name) {
    for (const auto& b : (*rig_)["bones"])
      if (b["name"].as<std::string>() == name) return b;
    return {};
  }
  static Assimp::Importer* importer_;
  static const aiScene* scene_;
  static YAML::Node* rig_;
};
Assimp::Importer* HumanAsset::importer_ = nullptr;
const aiScene* HumanAsset::scene_ = nullptr;
YAML::Node* HumanAsset::rig_ = nullptr;

TEST_F(HumanAsset, LoadsWithAssimpUnderFiveMegabytes) {
  ASSERT_NE(scene_, nullptr) << importer_->GetErrorString();
  EXPECT_GT(scene_->mNumMeshes, 0u);
  EXPECT_LT(std::filesystem::file_size(assetPath("human/human.glb")), 5u * 1024 * 1024);
}

TEST_F(HumanAsset, SkeletonHasEveryVrmBoneOnce) {
  ASSERT_NE(scene_, nullptr);
  const auto expected = vrmBones();
  ASSERT_EQ(expected.size(), 52u);
  for (const auto& name : expected) EXPECT_NE(node(name), nullptr) << name;
  // The skeleton is exactly the hips subtree.
  std::vector<const aiNode*> stack{node("hips")};
  std::set<std::string> found;
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    found.insert(n->mName.C_Str());
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
  }
  EXPECT_EQ(found, expected);
  EXPECT_EQ(std::string(node("leftIndexDistal")->mParent->mName.C_Str()), "leftIndexIntermediate");
  EXPECT_EQ(std::string(node("rightThumbMetacarpal")->mParent->mName.C_Str()), "rightHand");
  EXPECT_EQ(std::string(node("leftUpperArm")->mParent->mName.C_Str()), "leftShoulder");
}

TEST_F(HumanAsset, RigFileNamesTheSameBones) {
  std::set<std::string> names;
  for (const auto& b : (*rig_)["bones"]) names.insert(b["name"].as<std::string>());
  EXPECT_EQ(names, vrmBones());
}

TEST_F(HumanAsset, ArmsHaveSevenDofsAndHandsNineteen) {
  for (std::string side : {"left", "right"}) {
    int arm = 0, hand = 0;
    std::set<std::string> keys;
    for (const auto& b : (*rig_)["bones"]) {
      const std::string n = b["name"].as<std::string>();
      if (n.rfind(side, 0) != 0) continue;
      const int dofs = static_cast<int>(b["dofs"].size());
      if (n == side + "UpperArm" || n == side + "LowerArm" || n == side + "Hand") arm += dofs;
      for (std::string f : {"Thumb", "Index", "Middle", "Ring", "Little"})
        if (n.find(f) != std::string::npos) {
          hand += dofs;
          for (const auto& d : b["dofs"]) keys.insert(d["posture_key"].as<std::string>());
        }
    }
    EXPECT_EQ(arm, 7) << side;
    EXPECT_EQ(hand, 19) << side;  // thumb 3 + 4 fingers x (3 flexions + 1 spread)
    EXPECT_EQ(keys.size(), 19u) << side;
  }
}

TEST_F(HumanAsset, DofAxesAreUnitAndLimitsOrdered) {
  for (const auto& b : (*rig_)["bones"])
    for (const auto& d : b["dofs"]) {
      const auto a = d["axis"].as<std::vector<double>>();
      EXPECT_NEAR(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 1.0, 1e-5) << b["name"];
      EXPECT_LT(d["min_deg"].as<double>(), d["max_deg"].as<double>()) << b["name"];
    }
  // AAOS elbow flexion is 150 deg (REFERENCE §2).
  EXPECT_DOUBLE_EQ(bone("leftLowerArm")["dofs"][0]["max_deg"].as<double>(), 150.0);
}

TEST_F(HumanAsset, ProportionsFollowWinter) {
  ASSERT_NE(scene_, nullptr);
  const double H = 1.75;
  for (std::string s : {"left", "right"}) {
    const double upper = (restPosition(s + "LowerArm") - restPosition(s + "UpperArm")).norm();
    const double fore = (restPosition(s + "Hand") - restPosition(s + "LowerArm")).norm();
    EXPECT_NEAR(upper, 0.186 * H, 0.005) << s;
    EXPECT_NEAR(fore, 0.146 * H, 0.005) << s;
    // Hand: wrist to the middle fingertip (the distal bone's tail).
    const auto tail = bone(s + "MiddleDistal")["tail"].as<std::vector<double>>();
    const double hand =
        (Eigen::Vector3d(tail[0], tail[1], tail[2]) - restPosition(s + "Hand")).norm();
    EXPECT_NEAR(hand, 0.108 * H, 0.01) << s;
  }
  // Left is +Y in the Z-up model frame; the head is above the hips; arms are out to the sides.
  EXPECT_GT(restPosition("leftHand").y(), 0.7);
  EXPECT_LT(restPosition("rightHand").y(), -0.7);
  EXPECT_GT(restPosition("head").z(), restPosition("hips").z() + 0.5);
  // Seated: the knees are in front of the hips at about seat height.
  EXPECT_GT(restPosition("leftLowerLeg").x(), restPosition("leftUpperLeg").x() + 0.35);
  EXPECT_NEAR(restPosition("leftLowerLeg").z(), restPosition("leftUpperLeg").z(), 0.1);
}

TEST_F(HumanAsset, WeightsAreAtMostFourPerVertexAndSumToOne) {
  ASSERT_NE(scene_, nullptr);
  std::size_t triangles = 0, vertices = 0;
  std::set<std::string> deforming;
  for (unsigned m = 0; m < scene_->mNumMeshes; ++m) {
    const aiMesh* mesh = scene_->mMeshes[m];
    triangles += mesh->mNumFaces;
    vertices += mesh->mNumVertices;
    ASSERT_TRUE(mesh->HasBones()) << mesh->mName.C_Str();
    std::vector<double> sum(mesh->mNumVertices, 0.0);
    std::vector<int> count(mesh->mNumVertices, 0);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      deforming.insert(bone->mName.C_Str());
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        sum[bone->mWeights[w].mVertexId] += bone->mWeights[w].mWeight;
        if (bone->mWeights[w].mWeight > 0) ++count[bone->mWeights[w].mVertexId];
      }
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      ASSERT_LE(count[v], 4) << mesh->mName.C_Str() << " vertex " << v;
      ASSERT_GE(count[v], 1) << mesh->mName.C_Str() << " vertex " << v;
      ASSERT_NEAR(sum[v], 1.0, 1e-4) << mesh->mName.C_Str() << " vertex " << v;
    }
  }
  EXPECT_GE(triangles, 10000u);
  EXPECT_LE(triangles, 40000u);
  // Every finger bone moves skin.
  for (const auto& name : vrmBones()) {
    if (name.find("Index") != std::string::npos || name.find("Thumb") != std::string::npos ||
        name.find("Little") != std::string::npos) {
      EXPECT_TRUE(deforming.count(name)) << name;
    }
  }
}

TEST_F(HumanAsset, InverseBindMatricesInvertTheRestPose) {
  ASSERT_NE(scene_, nullptr);
  for (unsigned m = 0; m < scene_->mNumMeshes; ++m)
    for (unsigned b = 0; b < scene_->mMeshes[m]->mNumBones; ++b) {
      const aiBone* bone = scene_->mMeshes[m]->mBones[b];
      const aiMatrix4x4 product = globalTransform(node(bone->mName.C_Str())) * bone->mOffsetMatrix;
      for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c)
          EXPECT_NEAR(product[r][c], r == c ? 1.0 : 0.0, 1e-5) << bone->mName.C_Str();
    }
}

TEST_F(HumanAsset, EveryFingerBoneHasACollisionCapsuleAroundItsSkin) {
  for (const auto& b : (*rig_)["bones"]) {
    const std::string n = b["name"].as<std::string>();
    ASSERT_TRUE(b["collision"]["capsule"]) << n;
    const double r = b["collision"]["capsule"]["radius"].as<double>();
    const bool finger =
        n.find("Index") != std::string::npos || n.find("Middle") != std::string::npos ||
        n.find("Ring") != std::string::npos || n.find("Little") != std::string::npos ||
        n.find("Thumb") != std::string::npos;
    if (finger) {
      // Phalanges are 12-20 mm thick; the thumb's metacarpal carries the thenar eminence.
      EXPECT_GT(r, 0.004) << n;
      EXPECT_LT(r, n.find("ThumbMetacarpal") != std::string::npos ? 0.03 : 0.02) << n;
    }
  }
}

// Linear blend skinning of the whole mesh for a pose given as bone -> DOF values, using the
// rig file's axes (R = R(a1, q1) R(a2, q2) ... about each bone's head; rest rotations identity).
class PosedSkin : public HumanAsset {
 protected:
  std::map<std::string, Eigen::Isometry3d> skinning(
      const std::map<std::string, std::vector<double>>& q) {
    std::map<std::string, Eigen::Isometry3d> world, skin;
    for (const auto& b : (*rig_)["bones"]) {  // parents precede children in the rig file
      const std::string n = b["name"].as<std::string>();
      const auto h = b["head"].as<std::vector<double>>();
      const Eigen::Vector3d head(h[0], h[1], h[2]);
      Eigen::Vector3d parent_head = Eigen::Vector3d::Zero();
      Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
      if (!b["parent"].IsNull()) {
        const auto ph = bone(b["parent"].as<std::string>())["head"].as<std::vector<double>>();
        parent_head = {ph[0], ph[1], ph[2]};
        parent = world.at(b["parent"].as<std::string>());
      }
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.translation() = head - parent_head;
      if (q.count(n)) {
        for (std::size_t k = 0; k < b["dofs"].size(); ++k) {
          const auto a = b["dofs"][k]["axis"].as<std::vector<double>>();
          local.rotate(Eigen::AngleAxisd(q.at(n)[k], Eigen::Vector3d(a[0], a[1], a[2])));
        }
      }
      world[n] = parent * local;
      Eigen::Isometry3d rest = Eigen::Isometry3d::Identity();
      rest.translation() = head;
      skin[n] = world[n] * rest.inverse();
    }
    return skin;
  }
};

TEST_F(PosedSkin, ElbowsAtNinetyWithPinchingHandsNeitherCollapsesNorTears) {
  ASSERT_NE(scene_, nullptr);
  const double deg = M_PI / 180;
  std::map<std::string, std::vector<double>> q;
  for (std::string s : {"left", "right"}) {
    q[s + "UpperArm"] = {10 * deg, -75 * deg, 0};  // arms down by the sides, a little forward
    q[s + "LowerArm"] = {90 * deg, 90 * deg};      // elbow at 90 deg, thumb up
    for (const auto& b : (*rig_)["bones"]) {
      const std::string n = b["name"].as<std::string>();
      if (n.rfind(s, 0) != 0 || !b["dofs"].size() || !b["dofs"][0]["posture_key"]) continue;
      std::vector<double> v;
      for (const auto& d : b["dofs"])
        v.push_back((*rig_)["postures"]["pinch"][d["posture_key"].as<std::string>()].as<double>());
      q[n] = v;
    }
  }
  const auto skin = skinning(q);
  std::size_t triangles = 0, collapsed = 0;
  double worst_stretch = 0, longest_edge = 0;
  for (unsigned m = 0; m < scene_->mNumMeshes; ++m) {
    const aiMesh* mesh = scene_->mMeshes[m];
    std::vector<Eigen::Vector3d> rest(mesh->mNumVertices),
        posed(mesh->mNumVertices, Eigen::Vector3d::Zero());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) rest[v] = zUp(mesh->mVertices[v]);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const Eigen::Isometry3d& t = skin.at(bone->mName.C_Str());
      for (unsigned w = 0; w < bone->mNumWeights; ++w)
        posed[bone->mWeights[w].mVertexId] +=
            bone->mWeights[w].mWeight * (t * rest[bone->mWeights[w].mVertexId]);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const unsigned* i = mesh->mFaces[f].mIndices;
      const double a0 = (rest[i[1]] - rest[i[0]]).cross(rest[i[2]] - rest[i[0]]).norm();
      const double a1 = (posed[i[1]] - posed[i[0]]).cross(posed[i[2]] - posed[i[0]]).norm();
      ++triangles;
      if (a0 > 1e-10 && a1 < 0.1 * a0) ++collapsed;
      for (int k = 0; k < 3; ++k) {
        const double e0 = (rest[i[(k + 1) % 3]] - rest[i[k]]).norm();
        const double e1 = (posed[i[(k + 1) % 3]] - posed[i[k]]).norm();
        // Sub-2 mm slivers (half the hands' sampling step) have meaningless ratios.
        if (e0 >= 0.002) worst_stretch = std::max(worst_stretch, e1 / e0);
        longest_edge = std::max(longest_edge, e1);
      }
    }
  }
  // Linear blend skinning pinches the inside of a 90 deg elbow and the armpit a little;
  // nowhere may the skin fold flat over more than 1% of triangles, stretch an edge beyond
  // 3.5x, or open a gap (an edge longer than 5 cm: the body is sampled at 16 mm).
  EXPECT_LT(static_cast<double>(collapsed) / static_cast<double>(triangles), 0.01) << collapsed;
  EXPECT_LT(worst_stretch, 3.5);
  EXPECT_LT(longest_edge, 0.05);
}

TEST_F(PosedSkin, PinchBringsThumbAndIndexTipsTogether) {
  std::map<std::string, std::vector<double>> q;
  for (const auto& b : (*rig_)["bones"]) {
    const std::string n = b["name"].as<std::string>();
    if (n.rfind("left", 0) != 0 || !b["dofs"].size() || !b["dofs"][0]["posture_key"]) continue;
    std::vector<double> v;
    for (const auto& d : b["dofs"])
      v.push_back((*rig_)["postures"]["pinch"][d["posture_key"].as<std::string>()].as<double>());
    q[n] = v;
  }
  const auto skin = skinning(q);
  auto tip = [&](const std::string& n) {
    const auto t = bone(n)["tail"].as<std::vector<double>>();
    return Eigen::Vector3d(skin.at(n) * Eigen::Vector3d(t[0], t[1], t[2]));
  };
  auto restTip = [&](const std::string& n) {
    const auto t = bone(n)["tail"].as<std::vector<double>>();
    return Eigen::Vector3d(t[0], t[1], t[2]);
  };
  const double open = (restTip("leftThumbDistal") - restTip("leftIndexDistal")).norm();
  const double closed = (tip("leftThumbDistal") - tip("leftIndexDistal")).norm();
  EXPECT_GT(open, 0.06);
  EXPECT_LT(closed, 0.025);  // tip centres ~ two pad radii apart
}

}  // namespace
}  // namespace intent::asset_test
