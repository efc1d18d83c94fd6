// Golden images of the shipped assets, with the foundation's comparison rule
// (tests/snapshot/golden.hpp: a pixel differs beyond 3/255, at most 1% may differ):
// the human seated with the arms held out (the non-obstructive rest), the human with elbows
// at 90 deg and both hands pinching, the robot standing vertically, the props on the table,
// and the first frame of every shipped task script (rendered by app::renderShot).
// Goldens live in tests/snapshot/goldens/assets/; regenerate after an intended change with
//   INTENT_UPDATE_GOLDENS=1 ctest --test-dir build -R AssetGolden
// and look at every changed PNG before committing.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "app/render_shot.hpp"
#include "app/task_script.hpp"
#include "engine/assets/model.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::asset_test {
namespace {

namespace fs = std::filesystem;
using snapshot::compareImages;

fs::path assetsDir() {
  return fs::path(INTENT_SOURCE_DIR) / "assets";
}
engine::Renderer& renderer() {
  return snapshot::sharedRenderer();
}

engine::Camera camera(Eigen::Vector3f position, Eigen::Vector3f look_at, float fov_deg) {
  engine::Camera c;
  c.position = position;
  c.look_at = look_at;
  c.vertical_fov_rad = fov_deg * static_cast<float>(M_PI) / 180.0f;
  return c;
}

// The human, posed from the rig file: bone -> DOF values (radians). engine::loadModel turns
// the glTF root into Z-up, so a bone's local frame keeps glTF axes: a rig axis a (model
// frame, Z up) is (a.x, a.z, -a.y) there.
class Human {
 public:
  Human()
      : model_(engine::loadModel(assetsDir() / "human" / "human.glb")),
        rig_(YAML::LoadFile((assetsDir() / "human" / "human.rig.yaml").string())),
        handle_(renderer().upload(model_)) {}

  engine::SceneInstance instance(const std::map<std::string, std::vector<double>>& q) const {
    engine::Pose pose(model_);
    for (const auto& bone : rig_["bones"]) {
      const std::string name = bone["name"].as<std::string>();
      const auto it = q.find(name);
      if (it == q.end()) continue;
      Eigen::Quaternionf r = Eigen::Quaternionf::Identity();
      for (std::size_t k = 0; k < bone["dofs"].size() && k < it->second.size(); ++k) {
        const auto a = bone["dofs"][k]["axis"].as<std::vector<float>>();
        r = r * Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(it->second[k]),
                                                     Eigen::Vector3f(a[0], a[2], -a[1])));
      }
      pose.setLocalRotation(*model_.findNode(name), r);
    }
    return {handle_, Eigen::Affine3f::Identity(), pose.worldTransforms()};
  }
  // Sets both hands' finger DOFs to a named posture of the rig.
  void addPosture(const std::string& posture, std::map<std::string, std::vector<double>>& q) const {
    for (const auto& bone : rig_["bones"]) {
      if (!bone["dofs"].size() || !bone["dofs"][0]["posture_key"]) continue;
      std::vector<double> v;
      for (const auto& d : bone["dofs"])
        v.push_back(rig_["postures"][posture][d["posture_key"].as<std::string>()].as<double>());
      q[bone["name"].as<std::string>()] = v;
    }
  }

 private:
  engine::Model model_;
  YAML::Node rig_;
  engine::ModelHandle handle_;
};

engine::SceneInstance prop(const std::string& file, const Eigen::Vector3f& at, float yaw_deg = 0) {
  static std::map<std::string, engine::ModelHandle> cache;
  if (!cache.count(file))
    cache[file] = renderer().upload(engine::loadModel(assetsDir() / "props" / file));
  Eigen::Affine3f t = Eigen::Affine3f::Identity();
  t.translate(at);
  t.rotate(
      Eigen::AngleAxisf(yaw_deg * static_cast<float>(M_PI) / 180.0f, Eigen::Vector3f::UnitZ()));
  return {cache[file], t, {}};
}

TEST(AssetGolden, HumanSeatedWithArmsOut) {
  static const Human human;
  engine::Scene scene;
  scene.instances.push_back(human.instance({}));
  scene.instances.push_back(prop("swivel_chair.glb", Eigen::Vector3f::Zero()));
  EXPECT_TRUE(snapshot::matchesGolden(
      renderer().render(scene, camera({2.6f, -1.6f, 1.5f}, {0.05f, 0, 0.8f}, 40)),
      "assets/human_arms_out"));
}

TEST(AssetGolden, HumanElbowsAtNinetyPinching) {
  static const Human human;
  const double deg = M_PI / 180;
  std::map<std::string, std::vector<double>> q;
  for (std::string s : {"left", "right"}) {
    q[s + "UpperArm"] = {10 * deg, -75 * deg, 0};
    q[s + "LowerArm"] = {90 * deg, 90 * deg};
  }
  human.addPosture("pinch", q);
  engine::Scene scene;
  scene.instances.push_back(human.instance(q));
  scene.instances.push_back(prop("swivel_chair.glb", Eigen::Vector3f::Zero()));
  EXPECT_TRUE(snapshot::matchesGolden(
      renderer().render(scene, camera({1.5f, -1.0f, 1.3f}, {0.2f, 0, 0.85f}, 40)),
      "assets/human_elbows_90_pinch"));
}

TEST(AssetGolden, RobotStandingVertically) {
  const fs::path dir = assetsDir() / "robots" / "arm6";
  const auto model = urdf::parseURDFFile((dir / "arm6.urdf").string());
  ASSERT_TRUE(model);
  engine::Scene scene;
  for (const auto& [name, link] : model->links_) {
    if (!link->visual) continue;
    // Zero configuration: compose the joint origins up to the root.
    Eigen::Affine3f world = Eigen::Affine3f::Identity();
    for (auto l = link; l && l->parent_joint; l = l->getParent()) {
      const urdf::Pose& p = l->parent_joint->parent_to_joint_origin_transform;
      Eigen::Affine3f j = Eigen::Affine3f::Identity();
      j.translate(Eigen::Vector3f(float(p.position.x), float(p.position.y), float(p.position.z)));
      j.rotate(Eigen::Quaternionf(float(p.rotation.w), float(p.rotation.x), float(p.rotation.y),
                                  float(p.rotation.z)));
      world = j * world;
    }
    const auto mesh = std::dynamic_pointer_cast<urdf::Mesh>(link->visual->geometry);
    ASSERT_TRUE(mesh) << name;
    engine::SceneInstance inst{
        renderer().upload(engine::loadModel(dir / mesh->filename)), world, {}};
    const auto material = model->getMaterial(link->visual->material_name);
    if (material)
      inst.tint =
          Eigen::Vector4f(material->color.r, material->color.g, material->color.b, 1.0f) / 0.8f;
    scene.instances.push_back(inst);
  }
  EXPECT_TRUE(snapshot::matchesGolden(
      renderer().render(scene, camera({2.4f, -1.8f, 1.4f}, {0, 0, 0.85f}, 45)),
      "assets/robot_vertical"));
}

TEST(AssetGolden, PropsOnTheTable) {
  engine::Scene scene;
  const float top = 0.72f;
  scene.instances.push_back(prop("table.glb", Eigen::Vector3f::Zero()));
  scene.instances.push_back(prop("chess_box.glb", {0.05f, -0.22f, top}));
  scene.instances.push_back(prop("glasses.glb", {0.05f, 0.2f, top}, 20));
  scene.instances.push_back(prop("bar.glb", {-0.3f, 0.1f, top}, 90));
  scene.instances.push_back(prop("mug.glb", {0.25f, 0.35f, top}, 30));
  EXPECT_TRUE(snapshot::matchesGolden(
      renderer().render(scene, camera({1.3f, -1.1f, 1.45f}, {0, 0, 0.72f}, 40)),
      "assets/props_on_table"));
}

// The first frame of each shipped task, through the app's own scene assembly.
class TaskInitialScene : public ::testing::TestWithParam<std::string> {};

TEST_P(TaskInitialScene, MatchesGolden) {
  const std::string name = GetParam();
  const app::Shot shot = app::compileTaskScript(assetsDir() / "tasks" / (name + ".yaml"));
  const fs::path out = fs::temp_directory_path() / ("intent_asset_golden_" + name);
  fs::remove_all(out);
  app::RenderRequest request;
  request.output_dir = out;
  request.width = 640;
  request.height = 360;
  app::renderShot(shot, request);
  const engine::Image frame = engine::readImage(out / (shot.name + ".0001.png"));
  fs::remove_all(out);
  EXPECT_TRUE(snapshot::matchesGolden(frame, "assets/task_" + name));
}

INSTANTIATE_TEST_SUITE_P(Tasks, TaskInitialScene,
                         ::testing::Values("glasses_on_head", "chess_box", "bar_swap"));

}  // namespace
}  // namespace intent::asset_test
