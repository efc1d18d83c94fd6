// Import tests: the node graph as skeleton, skins and inverse binds against a hand-computed
// glTF, Y-up -> Z-up conversion, a third-party rig (minetest), and untrusted-input errors.

#include "engine/assets/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

namespace intent::engine {
namespace {

std::filesystem::path tempDir() {
  auto dir =
      std::filesystem::temp_directory_path() / ("intent_model_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

template <typename T>
void append(std::string& buffer, const std::vector<T>& values) {
  buffer.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// A glTF 2.0 file written by hand: joints j0 at (0,1,0) and j1 one metre further along +Y
// (file axes), a three-vertex triangle weighted 100% j0, 50/50, 100% j1. The inverse bind
// matrices are the inverses of the joints' bind-time globals: translate (0,-1,0) and (0,-2,0).
std::filesystem::path writeTwoJointGltf() {
  std::string buffer;
  append<float>(buffer, {0, 1, 0, 0.1f, 1.5f, 0, 0, 2, 0});                  // positions, 36 B
  append<std::uint16_t>(buffer, {0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0});       // joints, 24 B
  append<float>(buffer, {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0});         // weights, 48 B
  append<float>(buffer, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1,    // IBM j0
                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1});  // IBM j1, 128 B
  const std::string json = R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [
    {"name": "root", "children": [1, 3]},
    {"name": "j0", "translation": [0, 1, 0], "children": [2]},
    {"name": "j1", "translation": [0, 1, 0]},
    {"name": "skinned", "mesh": 0, "skin": 0}
  ],
  "skins": [{"joints": [1, 2], "inverseBindMatrices": 3}],
  "meshes": [{"name": "strip", "primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
  "buffers": [{"byteLength": 236, "uri": "data:application/octet-stream;base64,)" +
                           base64(buffer) + R"("}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 24},
    {"buffer": 0, "byteOffset": 60, "byteLength": 48},
    {"buffer": 0, "byteOffset": 108, "byteLength": 128}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 1, 0], "max": [0.1, 2, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "VEC4"},
    {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
    {"bufferView": 3, "componentType": 5126, "count": 2, "type": "MAT4"}
  ]
})";
  EXPECT_EQ(buffer.size(), 236u);
  const auto path = tempDir() / "two_joint.gltf";
  std::ofstream(path) << json;
  return path;
}

TEST(ModelImport, SkeletonComesFromTheNodeGraph) {
  const Model model = loadModel(writeTwoJointGltf());
  ASSERT_TRUE(model.findNode("j0") && model.findNode("j1") && model.findNode("skinned"));
  const int j0 = *model.findNode("j0"), j1 = *model.findNode("j1");
  EXPECT_EQ(model.nodes[static_cast<size_t>(j1)].parent, j0);
  // Parents are stored before children.
  for (size_t i = 0; i < model.nodes.size(); ++i)
    EXPECT_LT(model.nodes[i].parent, static_cast<int>(i));
}

TEST(ModelImport, InverseBindMatricesMatchTheHandComputedCase) {
  const Model model = loadModel(writeTwoJointGltf());
  ASSERT_EQ(model.skins.size(), 1u);
  const Skin& skin = model.skins[0];
  ASSERT_EQ(skin.joints.size(), 2u);
  Eigen::Matrix4f ibm0 = Eigen::Matrix4f::Identity(), ibm1 = Eigen::Matrix4f::Identity();
  ibm0(1, 3) = -1;
  ibm1(1, 3) = -2;
  for (size_t j = 0; j < 2; ++j) {
    const std::string& name = model.nodes[static_cast<size_t>(skin.joints[j])].name;
    const Eigen::Matrix4f& expected = name == "j0" ? ibm0 : ibm1;
    EXPECT_TRUE(skin.inverse_bind[j].isApprox(expected, 1e-6f)) << name << "\n"
                                                                << skin.inverse_bind[j];
  }
}

TEST(ModelImport, WeightsAreAtMostFourAndSumToOne) {
  const Model model = loadModel(writeTwoJointGltf());
  ASSERT_EQ(model.meshes.size(), 1u);
  const Mesh& mesh = model.meshes[0];
  ASSERT_EQ(mesh.weights.size(), mesh.positions.size());
  for (const auto& w : mesh.weights) {
    EXPECT_NEAR(w.sum(), 1.0f, 1e-6f);
    EXPECT_GE(w.minCoeff(), 0.0f);
  }
}

TEST(ModelImport, YUpFilesBecomeZUp) {
  const Model model = loadModel(writeTwoJointGltf());
  const auto world = Pose(model).worldTransforms();
  // j1 sits two metres up the file's +Y axis: in the Z-up world that is +Z.
  const Eigen::Vector3f j1 = world[static_cast<size_t>(*model.findNode("j1"))].translation();
  EXPECT_TRUE(j1.isApprox(Eigen::Vector3f(0, 0, 2), 1e-6f)) << j1.transpose();
  // Skinned at rest, the vertices land where the file put them, rotated into Z-up.
  const Eigen::AlignedBox3f box = modelBounds(model, world);
  EXPECT_NEAR(box.min().z(), 1.0f, 1e-5f);
  EXPECT_NEAR(box.max().z(), 2.0f, 1e-5f);
}

TEST(ModelImport, ThirdPartyRigFromMinetest) {
  const std::filesystem::path file =
      "/usr/share/games/minetest/games/minetest_game/mods/player_api/models/character.b3d";
  ASSERT_TRUE(std::filesystem::exists(file)) << "install minetest-data (scripts/setup does)";
  const Model model = loadModel(file);
  for (const char* bone : {"Body", "Head", "Arm_Left", "Arm_Right", "Leg_Left", "Leg_Right"})
    EXPECT_TRUE(model.findNode(bone)) << bone;
  EXPECT_EQ(model.nodes[static_cast<size_t>(*model.findNode("Head"))].parent,
            *model.findNode("Body"));
  ASSERT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.skins[0].joints.size(), 6u);
  EXPECT_GT(model.triangleCount(), 50u);
  for (const Mesh& mesh : model.meshes)
    for (const auto& w : mesh.weights) EXPECT_NEAR(w.sum(), 1.0f, 1e-5f);
}

TEST(ModelImport, MissingEmptyAndCorruptFilesAreErrorsNamingTheFile) {
  const auto dir = tempDir();
  const auto expectError = [](const std::filesystem::path& file, const std::string& fragment) {
    try {
      loadModel(file);
      ADD_FAILURE() << "no error for " << file;
    } catch (const AssetError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError(dir / "missing.glb", "no such file");
  std::ofstream(dir / "empty.glb").close();
  expectError(dir / "empty.glb", "empty");
  std::ofstream(dir / "garbage.glb") << "glTF\x02\x00\x00\x00 this is not a binary glTF at all";
  expectError(dir / "garbage.glb", "cannot import");
  // A truncated copy of a valid file.
  std::string text;
  {
    std::ifstream in(writeTwoJointGltf());
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "truncated.gltf") << text.substr(0, text.size() / 2);
  expectError(dir / "truncated.gltf", "cannot import");
}

}  // namespace
}  // namespace intent::engine
