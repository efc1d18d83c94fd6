// Every shipped grasp is physically valid (issue 9, docs/grasp-sets.md "Physical check"): the
// hand is posed from the rig file alone (bones, DOF axes in dof_order, the 19 finger values of
// the grasp, each bone's collision capsules: the palm's several, one per other bone) and the
// gripper from arm6.urdf alone (its finger joints and collision meshes), at the grasp pose on the
// prop's mesh read from its .glb. Then: nothing but a contact pad penetrates the object by more
// than 1 mm, every pad of the posture (thumb and index tips for a pinch, the palm for a palm grasp,
// every finger phalanx for a wrap, the three fingers for the gripper) lies within 1 mm of the
// surface, and opposing pads do not overlap. Nothing here uses the generator's code; only the
// measuring (planner:: checkGraspContacts) is shared, and it has its own closed-form tests.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "planner/manipulation/grasp_contact_check.hpp"
#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double kTolerance_m = 0.001;  // the 1 mm

Vector3d vec3(const YAML::Node& n) {
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

// The rig as the test reads it: bones in file order (parents first).
struct RigBone {
  std::string name;
  int parent = -1;
  Vector3d head;
  std::vector<std::pair<Vector3d, std::string>> dofs;  // axis, posture_key ("" for arm DOFs)
  std::vector<planner::Capsule> capsules;  // bone frame: `capsules` where given, else `capsule`
};

std::vector<RigBone> loadRig() {
  const YAML::Node rig = YAML::LoadFile(assetPath("human/human.rig.yaml"));
  std::vector<RigBone> bones;
  std::map<std::string, int> index;
  for (const auto& b : rig["bones"]) {
    RigBone r;
    r.name = b["name"].as<std::string>();
    if (!b["parent"].IsNull()) r.parent = index.at(b["parent"].as<std::string>());
    r.head = vec3(b["head"]);
    for (const auto& d : b["dofs"])
      r.dofs.emplace_back(vec3(d["axis"]),
                          d["posture_key"] ? d["posture_key"].as<std::string>() : "");
    if (b["collision"]) {
      auto capsule = [](const YAML::Node& c) {
        return planner::Capsule{vec3(c["a"]), vec3(c["b"]), c["radius"].as<double>()};
      };
      if (b["collision"]["capsules"])
        for (const auto& c : b["collision"]["capsules"]) r.capsules.push_back(capsule(c));
      else
        r.capsules.push_back(capsule(b["collision"]["capsule"]));
    }
    index[r.name] = static_cast<int>(bones.size());
    bones.push_back(r);
  }
  return bones;
}

// World transforms of every bone with finger DOFs set from a posture (dof_order: a bone rotates
// by R(axis_1, q_1) R(axis_2, q_2) ... about its head; rest rotations are identity).
std::vector<Isometry3d> poseRig(const std::vector<RigBone>& bones,
                                const std::map<std::string, double>& fingers,
                                const std::string& side) {
  std::vector<Isometry3d> world(bones.size());
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const RigBone& b = bones[i];
    Isometry3d local = Isometry3d::Identity();
    local.translation() = b.head - (b.parent < 0 ? Vector3d::Zero() : bones[b.parent].head);
    if (b.name.rfind(side, 0) == 0)
      for (const auto& [axis, key] : b.dofs)
        if (!key.empty())
          local.linear() =
              local.linear() * Eigen::AngleAxisd(fingers.at(key), axis).toRotationMatrix();
    world[i] = b.parent < 0 ? local : world[static_cast<std::size_t>(b.parent)] * local;
  }
  return world;
}

bool descendsFrom(const std::vector<RigBone>& bones, int bone, int ancestor) {
  for (int b = bone; b >= 0; b = bones[static_cast<std::size_t>(b)].parent)
    if (b == ancestor) return true;
  return false;
}

// The gripper as arm6.urdf describes it.
struct Gripper {
  Isometry3d palm_from_tool;
  std::vector<Isometry3d> palm_from_pivot;  // finger1..3 joint origins
  std::vector<Vector3d> axes;               // in the joint frames
  planner::TriangleMesh palm, finger;       // collision meshes, link frames
};

Isometry3d toIsometry(const urdf::Pose& p) {
  Isometry3d x = Isometry3d::Identity();
  x.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  x.linear() = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
  return x;
}

planner::TriangleMesh linkMesh(const urdf::ModelInterface& model, const std::string& link) {
  const auto l = model.getLink(link);
  const auto m = std::dynamic_pointer_cast<urdf::Mesh>(l->collision->geometry);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(assetPath("robots/arm6/" + m->filename),
                                           aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  EXPECT_TRUE(scene) << link;
  planner::TriangleMesh out;
  out.name = link;
  const Isometry3d origin = toIsometry(l->collision->origin);
  for (unsigned i = 0; scene && i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      out.vertices.push_back(
          origin * Vector3d(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z));
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      out.triangles.emplace_back(base + static_cast<int>(mesh->mFaces[f].mIndices[0]),
                                 base + static_cast<int>(mesh->mFaces[f].mIndices[1]),
                                 base + static_cast<int>(mesh->mFaces[f].mIndices[2]));
  }
  return out;
}

Gripper loadGripper() {
  const auto model = urdf::parseURDFFile(assetPath("robots/arm6/arm6.urdf"));
  Gripper g;
  g.palm_from_tool = toIsometry(model->getJoint("tool_frame")->parent_to_joint_origin_transform);
  for (int i = 1; i <= 3; ++i) {
    const auto j = model->getJoint("finger" + std::to_string(i) + "_joint");
    EXPECT_EQ(j->parent_link_name, "gripper_palm");
    g.palm_from_pivot.push_back(toIsometry(j->parent_to_joint_origin_transform));
    g.axes.emplace_back(j->axis.x, j->axis.y, j->axis.z);
  }
  g.palm = linkMesh(*model, "gripper_palm");
  g.finger = linkMesh(*model, "finger1");
  return g;
}

planner::TriangleMesh propMesh(const std::string& object) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(assetPath("props/" + object + ".glb"), aiProcess_Triangulate);
  EXPECT_TRUE(scene);
  planner::TriangleMesh m;
  m.name = object;
  for (const auto& t : worldTriangles(scene)) {
    const int base = static_cast<int>(m.vertices.size());
    for (const auto& p : t) m.vertices.push_back(p);
    m.triangles.emplace_back(base, base + 1, base + 2);
  }
  return m;
}

Isometry3d poseOf(const YAML::Node& e) {
  const auto q = e["orientation_wxyz"].as<std::vector<double>>();
  Isometry3d x = Isometry3d::Identity();
  x.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  x.translation() = vec3(e["position"]);
  return x;
}

class GraspPhysics : public ::testing::TestWithParam<std::string> {};

TEST_P(GraspPhysics, EveryGraspHoldsWithoutPenetration) {
  const std::string object = GetParam();
  const YAML::Node file = YAML::LoadFile(assetPath("props/" + object + ".grasps.yaml"));
  const std::vector<RigBone> rig = loadRig();
  const Gripper gripper = loadGripper();
  const planner::ContactObject mesh(propMesh(object));
  int failures = 0, checked = 0;
  for (const auto& g : file["grasps"]) {
    std::vector<planner::GraspBody> bodies;
    std::vector<std::pair<int, int>> opposing;
    std::vector<int> palms;
    for (const auto& e : g["effectors"]) {
      const std::string effector = e["effector"].as<std::string>();
      const std::string posture = e["posture"].as<std::string>();
      const Isometry3d object_from_effector = poseOf(e);
      const auto fingers = e["fingers"].as<std::map<std::string, double>>();
      if (effector == "gripper") {
        const Isometry3d palm = object_from_effector * gripper.palm_from_tool.inverse();
        const int first = static_cast<int>(bodies.size());
        bodies.push_back({"gripper_palm", false, {}, gripper.palm, palm});
        for (int i = 0; i < 3; ++i) {
          const std::string joint = "finger" + std::to_string(i + 1) + "_joint";
          Isometry3d x = palm * gripper.palm_from_pivot[static_cast<std::size_t>(i)];
          x.rotate(Eigen::AngleAxisd(fingers.at(joint), gripper.axes[static_cast<std::size_t>(i)]));
          bodies.push_back({"finger" + std::to_string(i + 1), true, {}, gripper.finger, x});
        }
        opposing.insert(opposing.end(),
                        {{first + 1, first + 2}, {first + 1, first + 3}, {first + 2, first + 3}});
        continue;
      }
      const std::string side = effector == "left_hand" ? "left" : "right";
      const auto world = poseRig(rig, fingers, side);
      int hand = -1;
      for (std::size_t i = 0; i < rig.size(); ++i)
        if (rig[i].name == side + "Hand") hand = static_cast<int>(i);
      ASSERT_GE(hand, 0);
      const Isometry3d object_from_world =
          object_from_effector * world[static_cast<std::size_t>(hand)].inverse();
      int thumb_tip = -1, index_tip = -1;
      for (std::size_t i = 0; i < rig.size(); ++i) {
        if (rig[i].capsules.empty() || !descendsFrom(rig, static_cast<int>(i), hand)) continue;
        const Isometry3d x = object_from_world * world[i];
        const std::string part = rig[i].name.substr(side.size());
        const bool phalanx = part.find("Proximal") != std::string::npos ||
                             part.find("Intermediate") != std::string::npos ||
                             part.find("Distal") != std::string::npos;
        bool pad = false;
        if (posture.rfind("pinch", 0) == 0)
          pad = part == "ThumbDistal" || part == "IndexDistal";
        else if (posture == "palm")
          pad = part == "Hand";
        else if (posture.rfind("wrap", 0) == 0)
          pad = phalanx && part.rfind("Thumb", 0) != 0;
        else
          ADD_FAILURE() << "unknown hand posture " << posture;
        if (part == "ThumbDistal") thumb_tip = static_cast<int>(bodies.size());
        if (part == "IndexDistal") index_tip = static_cast<int>(bodies.size());
        if (part == "Hand") palms.push_back(static_cast<int>(bodies.size()));
        std::vector<planner::Capsule> posed;
        for (const auto& c : rig[i].capsules) posed.push_back({x * c.a, x * c.b, c.radius_m});
        bodies.push_back({rig[i].name, pad, posed, {}, {}});
      }
      if (posture.rfind("pinch", 0) == 0) opposing.push_back({thumb_tip, index_tip});
    }
    if (palms.size() == 2) opposing.push_back({palms[0], palms[1]});  // two palms squeezing
    const auto verdict = planner::judgeGraspContacts(
        planner::checkGraspContacts(mesh, bodies, opposing), kTolerance_m);
    ++checked;
    if (!verdict.ok && ++failures <= 8) {
      std::string why;
      for (const auto& p : verdict.problems) why += "\n    " + p;
      ADD_FAILURE() << object << " grasp " << g["id"].as<int>() << " ("
                    << g["family"].as<std::string>() << "):" << why;
    }
  }
  EXPECT_EQ(failures, 0) << "of " << checked << " " << object << " grasps";
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Props, GraspPhysics,
                         ::testing::Values("glasses", "chess_box", "bar", "mug"));

}  // namespace
}  // namespace intent::asset_test
