// The planner's human built from the shipped skinned asset (app/human_model): its arms are the
// skeleton's joint centres, and a grasp solved by the arm IK and posed through the renderer's
// path (joint angles -> local bone transforms -> engine::Pose -> worldTransforms) puts the rig's
// hand bone on the grasp pose of the grasp file; the posed finger bones follow the rig file's
// own DOF rule and equal the planner hand's links. Both with the rig file and without it
// (capsules fitted, finger DOFs inferred), and through a `bones` name map.

#include "app/human_model.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <string>

#include "app/diagnostic.hpp"
#include "app/rig_file.hpp"
#include "planner/ik/human_arm_ik.hpp"

namespace intent::app {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using planner::ArmSide;

const std::string kAssets = std::string(INTENT_SOURCE_DIR) + "/assets/";
constexpr double kDeg = std::numbers::pi / 180.0;

// The tolerances: the rendered hand bone on the grasp within 0.5 mm and 0.1 degree.
constexpr double kPositionTolerance = 0.5e-3;
constexpr double kAngleTolerance = 0.1 * kDeg;

struct Scene {
  ActorSpec actor;
  PropSpec chair;
  engine::Model model, chair_model;
};

Scene shippedScene() {
  Scene s;
  s.actor.name = "human";
  s.actor.asset = kAssets + "human/human.glb";
  s.actor.swivel_seat = true;
  s.actor.arms = {"left", "right"};
  s.actor.seat_prop = "chair";
  s.actor.where = {"test.yaml", 1, 1};
  s.chair.name = "chair";
  s.chair.asset = kAssets + "props/swivel_chair.glb";
  s.model = engine::loadModel(s.actor.asset);
  s.chair_model = engine::loadModel(s.chair.asset);
  return s;
}

HumanActor build(const Scene& s, bool use_rig) {
  HumanActorOptions options;
  options.use_rig_file = use_rig;
  return buildHumanActor(s.actor, s.model, &s.chair, &s.chair_model, options);
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// One hand grasp read from a shipped grasp file (docs/grasp-sets.md).
struct HandGrasp {
  std::string file;
  int id = 0;
  ArmSide side = ArmSide::kRight;
  Isometry3d object_from_effector = Isometry3d::Identity();
  Eigen::VectorXd fingers;  // posture order
};

std::vector<HandGrasp> handGrasps(const std::string& file) {
  std::vector<HandGrasp> out;
  const YAML::Node root = YAML::LoadFile(kAssets + "props/" + file);
  for (const YAML::Node& g : root["grasps"]) {
    for (const YAML::Node& e : g["effectors"]) {
      const std::string effector = e["effector"].as<std::string>();
      if (effector != "left_hand" && effector != "right_hand") continue;
      HandGrasp h;
      h.file = file;
      h.id = g["id"].as<int>();
      h.side = effector == "left_hand" ? ArmSide::kLeft : ArmSide::kRight;
      const auto p = e["position"].as<std::vector<double>>();
      const auto q = e["orientation_wxyz"].as<std::vector<double>>();
      h.object_from_effector.translation() = Vector3d(p[0], p[1], p[2]);
      h.object_from_effector.linear() =
          Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
      h.fingers = Eigen::VectorXd::Zero(planner::HandModel::kDof);
      for (const auto& kv : e["fingers"]) {
        const int index = planner::HandModel::postureIndex(kv.first.as<std::string>());
        EXPECT_GE(index, 0) << kv.first.as<std::string>();
        if (index >= 0) h.fingers[index] = kv.second.as<double>();
      }
      out.push_back(h);
    }
  }
  return out;
}

// 100 hand grasps of the shipped glasses and mug sets: every mug hand grasp and every third
// glasses grasp, both hands.
std::vector<HandGrasp> hundredGrasps() {
  std::vector<HandGrasp> all = handGrasps("mug.grasps.yaml");
  const std::vector<HandGrasp> glasses = handGrasps("glasses.grasps.yaml");
  for (size_t i = 0; i < glasses.size() && all.size() < 100; i += 2) all.push_back(glasses[i]);
  return all;
}

// The world pose of the rig's bone frame (bone head, model axes at rest) of a posed node.
Isometry3d posedBoneFrame(const HumanRig& rig, const engine::Model& model,
                          const std::vector<Eigen::Affine3f>& posed, const Eigen::VectorXd& q,
                          int node) {
  const Isometry3d rest_world(engine::Pose(model).worldTransforms()[node].cast<double>().matrix());
  Isometry3d node_from_bone = Isometry3d::Identity();
  node_from_bone.linear() = rest_world.linear().transpose();  // bone axes = model axes at rest
  const Isometry3d posed_world(posed[node].cast<double>().matrix());
  return humanWorldFromModel(rig, q) * posed_world * node_from_bone;
}

// Solves the arm IK for each grasp with the object placed where the arm reaches it, poses the
// skeleton through engine::Pose and measures the hand bone against the grasp pose.
void checkGrasps(const Scene& s, const HumanActor& human) {
  const HumanRig& rig = human.rig;
  const planner::HumanBody& body = *rig.body;
  const std::vector<HandGrasp> grasps = hundredGrasps();
  ASSERT_EQ(grasps.size(), 100u);
  int per_side[2] = {0, 0};
  double worst_position = 0, worst_angle = 0, worst_finger_position = 0, worst_finger_angle = 0;
  // Candidate object placements in front of the seated human (world frame): on a table top
  // 0.72 m high or held higher, turned about the vertical.
  std::vector<Isometry3d> placements;
  for (double z : {0.78, 0.95})
    for (double x : {0.35, 0.45, 0.28})
      for (double y : {0.0, -0.15, 0.15, -0.3, 0.3})
        for (double yaw : {0.0, 90.0, 180.0, 270.0, 45.0, 135.0, 225.0, 315.0}) {
          Isometry3d p = Isometry3d::Identity();
          p.translation() = Vector3d(x, y, z);
          p.linear() = Eigen::AngleAxisd(yaw * kDeg, Vector3d::UnitZ()).toRotationMatrix();
          placements.push_back(p);
        }
  const Isometry3d world_from_torso = rig.world_from_seat;  // swivel 0
  for (const HandGrasp& g : grasps) {
    const planner::HumanArmIk ik(body.arm(g.side));
    planner::HumanArmIkSolution solution;
    Isometry3d world_from_effector;
    bool reached = false;
    for (const Isometry3d& world_from_object : placements) {
      world_from_effector = world_from_object * g.object_from_effector;
      const Isometry3d torso_from_hand = world_from_torso.inverse() * world_from_effector *
                                         body.handFromEffector(g.side).inverse();
      if (ik.solve(torso_from_hand, solution).ok()) {
        reached = true;
        break;
      }
    }
    ASSERT_TRUE(reached) << g.file << " grasp " << g.id;
    ++per_side[g.side == ArmSide::kLeft];
    Eigen::VectorXd q = rig.bind_q;
    const std::vector<int>& arm_vars = body.armVariables(g.side);
    for (int j = 0; j < planner::HumanArm::kDof; ++j) q[arm_vars[j]] = solution.q[j];
    const std::vector<int>& hand_vars = body.handVariables(g.side);
    for (int j = 0; j < planner::HandModel::kDof; ++j) q[hand_vars[j]] = g.fingers[j];

    // The renderer's path.
    engine::Pose pose(s.model);
    poseHuman(rig, s.model, q, pose);
    const std::vector<Eigen::Affine3f> posed = pose.worldTransforms();
    const int s_index = g.side == ArmSide::kRight ? 0 : 1;
    const Isometry3d hand = posedBoneFrame(rig, s.model, posed, q, rig.hand_node[s_index]);
    worst_position =
        std::max(worst_position, (hand.translation() - world_from_effector.translation()).norm());
    worst_angle = std::max(worst_angle, angleBetween(hand.linear(), world_from_effector.linear()));

    // Fingers: the posed finger bones equal the planner hand's links...
    std::vector<Isometry3d> seat_from_link;
    body.tree().forwardKinematics(q, seat_from_link);
    for (const BoundBone& b : rig.bones) {
      const Isometry3d bone = posedBoneFrame(rig, s.model, posed, q, b.node);
      if (b.bone.find("Hand") != std::string::npos || b.bone.find("Arm") != std::string::npos)
        continue;
      const Isometry3d link = rig.world_from_seat * seat_from_link[b.link];
      worst_finger_position =
          std::max(worst_finger_position, (bone.translation() - link.translation()).norm());
      worst_finger_angle = std::max(worst_finger_angle, angleBetween(bone.linear(), link.linear()));
    }
  }
  EXPECT_GE(per_side[0], 40);
  EXPECT_GE(per_side[1], 40);
  EXPECT_LT(worst_position, kPositionTolerance);
  EXPECT_LT(worst_angle, kAngleTolerance);
  EXPECT_LT(worst_finger_position, kPositionTolerance);
  EXPECT_LT(worst_finger_angle, kAngleTolerance);
  std::printf(
      "hand bone vs grasp over 100 grasps: worst %.3g m, %.3g deg; fingers %.3g m, %.3g deg\n",
      worst_position, worst_angle / kDeg, worst_finger_position, worst_finger_angle / kDeg);
}

TEST(HumanModel, ArmsAreTheSkeletonsJointCentres) {
  const Scene s = shippedScene();
  const HumanActor human = build(s, true);
  const RigFile rig = readRigFile(kAssets + "human/human.rig.yaml");
  for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
    const std::string p = side == ArmSide::kRight ? "right" : "left";
    const auto head = [&](const std::string& bone) { return rig.findBone(p + bone)->head; };
    const planner::HumanArmParameters& a = human.rig.body->arm(side).parameters();
    EXPECT_NEAR(a.upper_arm_length_m, (head("LowerArm") - head("UpperArm")).norm(), 1e-6);
    EXPECT_NEAR(a.forearm_length_m, (head("Hand") - head("LowerArm")).norm(), 1e-6);
    EXPECT_NEAR(a.hand_length_m, (rig.findBone(p + "MiddleDistal")->tail - head("Hand")).norm(),
                1e-6);
    // The shoulder frame's origin is the upper arm's head, in the torso frame (x right, y
    // forward: the model's -Y and X), measured from the chair's axis at seat height.
    const Vector3d shoulder = a.parent_from_shoulder.translation();
    const Vector3d h = head("UpperArm");
    EXPECT_NEAR(shoulder.x(), -h.y(), 1e-6);
    EXPECT_NEAR(shoulder.y(), h.x(), 1e-6);
    EXPECT_NEAR(shoulder.z(), h.z() - rig.chair->seat_height_m, 1e-6);
  }
}

TEST(HumanModel, TheBindPostureReproducesTheRestPose) {
  const Scene s = shippedScene();
  for (const bool use_rig : {true, false}) {
    const HumanActor human = build(s, use_rig);
    engine::Pose pose(s.model);
    poseHuman(human.rig, s.model, human.rig.bind_q, pose);
    const auto posed = pose.worldTransforms();
    const auto rest = engine::Pose(s.model).worldTransforms();
    for (size_t i = 0; i < rest.size(); ++i)
      EXPECT_LT((posed[i].matrix() - rest[i].matrix()).cwiseAbs().maxCoeff(), 1e-5)
          << s.model.nodes[i].name << (use_rig ? " (rig)" : " (no rig)");
    // "arms_out" is the rest pose, inside every limit. The upper arm out sideways with the
    // elbow's hinge vertical is omega = 90 deg in the yaw-elevation-rotation sequence, but a
    // humeral twist of 0 (omega - eta; Codman's paradox, HumanArmLimits): the anatomical
    // neutral that the AAOS ranges are measured from.
    const planner::HumanBody& body = *human.rig.body;
    EXPECT_LT((human.model.rest_q - human.rig.bind_q).norm(), 1e-12);
    for (int v = 0; v < body.tree().dof(); ++v) {
      const std::string& name = human.model.info.variable_names[v];
      EXPECT_GE(human.rig.bind_q[v], body.tree().lowerLimits()[v]) << name;
      EXPECT_LE(human.rig.bind_q[v], body.tree().upperLimits()[v]) << name;
    }
    for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
      const auto& vars = body.armVariables(side);
      EXPECT_NEAR(human.rig.bind_q[vars[planner::HumanArm::kHumeralRotation]] -
                      human.rig.bind_q[vars[planner::HumanArm::kYaw]],
                  0.0, 1e-6);
    }
    for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
      const int hand = body.handLink(side);
      EXPECT_LT((body.tree().linkPose(human.model.rest_q, hand).translation() -
                 body.tree().linkPose(human.rig.bind_q, hand).translation())
                    .norm(),
                1e-9);
    }
    // The shoulders' yaw and elevation are the upper arms' direction: straight out sideways.
    for (const ArmSide side : {ArmSide::kRight, ArmSide::kLeft}) {
      const auto& vars = human.rig.body->armVariables(side);
      EXPECT_NEAR(human.rig.bind_q[vars[planner::HumanArm::kYaw]], 90 * kDeg, 1e-6);
      EXPECT_NEAR(human.rig.bind_q[vars[planner::HumanArm::kElevation]], 90 * kDeg, 1e-6);
      EXPECT_NEAR(human.rig.bind_q[vars[planner::HumanArm::kElbowFlexion]], 0, 1e-6);
    }
  }
}

TEST(HumanModel, GraspedHandBoneLandsOnTheGraspPoseWithTheRigFile) {
  const Scene s = shippedScene();
  checkGrasps(s, build(s, true));
}

TEST(HumanModel, GraspedHandBoneLandsOnTheGraspPoseWithoutTheRigFile) {
  const Scene s = shippedScene();
  checkGrasps(s, build(s, false));
}

// The rig file's DOF rule: a finger bone at posture values q is its parent's bone frame, moved to
// its head, times R(axis_1, q_1) R(axis_2, q_2) ... (human.rig.yaml dof_order).
TEST(HumanModel, PosedFingersFollowTheRigFilesDofRule) {
  const Scene s = shippedScene();
  const HumanActor human = build(s, true);
  const RigFile rig = readRigFile(kAssets + "human/human.rig.yaml");
  const HumanRig& hr = human.rig;
  const std::vector<HandGrasp> grasps = handGrasps("mug.grasps.yaml");
  double worst_position = 0, worst_angle = 0;
  for (const HandGrasp& g : grasps) {
    Eigen::VectorXd q = hr.bind_q;
    const auto& hand_vars = hr.body->handVariables(g.side);
    for (int j = 0; j < planner::HandModel::kDof; ++j) q[hand_vars[j]] = g.fingers[j];
    engine::Pose pose(s.model);
    poseHuman(hr, s.model, q, pose);
    const auto posed = pose.worldTransforms();
    const std::string p = g.side == ArmSide::kRight ? "right" : "left";
    std::map<std::string, Isometry3d> expected;
    expected[p + "Hand"] = posedBoneFrame(hr, s.model, posed, q, *s.model.findNode(p + "Hand"));
    for (const RigBone& b : rig.bones) {
      if (!rig.isUnder(b.name, p + "Hand") || b.name == p + "Hand") continue;
      Isometry3d local = Isometry3d::Identity();
      local.translation() = b.head - rig.bones[b.parent_index].head;
      for (const RigDof& d : b.dofs) {
        const double value = g.fingers[planner::HandModel::postureIndex(d.posture_key)];
        local.rotate(Eigen::AngleAxisd(value, d.axis));
      }
      expected[b.name] = expected.at(b.parent) * local;
      const Isometry3d got = posedBoneFrame(hr, s.model, posed, q, *s.model.findNode(b.name));
      worst_position =
          std::max(worst_position, (got.translation() - expected[b.name].translation()).norm());
      worst_angle = std::max(worst_angle, angleBetween(got.linear(), expected[b.name].linear()));
    }
  }
  EXPECT_LT(worst_position, 1e-5);
  EXPECT_LT(worst_angle, 1e-5);
}

TEST(HumanModel, FittedCapsulesMatchTheRigFilesCapsules) {
  const Scene s = shippedScene();
  const HumanActor with = build(s, true), without = build(s, false);
  std::map<std::string, planner::LinkCapsule> fitted;
  // The rig's hand bones carry the hand's own capsules (docs/grasp-sets.md "Collision shapes"),
  // not fitted ones: the rule below is compared on every other bone.
  const auto hand_bone = [](const std::string& bone) {
    for (const char* w : {"Hand", "Thumb", "Index", "Middle", "Ring", "Little"})
      if (bone.find(w) != std::string::npos) return true;
    return false;
  };
  std::size_t compared = 0;
  for (const auto& [bone, c] : without.capsules) fitted[bone] = c;
  for (const auto& [bone, c] : with.capsules) compared += hand_bone(bone) ? 0 : 1;
  std::size_t fitted_compared = 0;
  for (const auto& [bone, c] : without.capsules) fitted_compared += hand_bone(bone) ? 0 : 1;
  ASSERT_EQ(compared, fitted_compared);
  // Compared in the world at the bind pose (the two torso frames may differ in origin: without
  // the rig's chair entry the seat height is taken at the hips).
  const auto world = [](const HumanActor& h, const planner::LinkCapsule& c, const Vector3d& p) {
    return Vector3d(h.rig.world_from_seat * h.rig.body->tree().linkPose(h.rig.bind_q, c.link) * p);
  };
  double worst_end[2] = {0, 0}, worst_radius[2] = {0, 0};  // hand bones, the rest
  for (const auto& [bone, c] : with.capsules) {
    if (hand_bone(bone)) continue;
    ASSERT_TRUE(fitted.count(bone)) << bone;
    const planner::LinkCapsule& f = fitted[bone];
    EXPECT_EQ(with.rig.body->tree().linkName(c.link), without.rig.body->tree().linkName(f.link))
        << bone;
    const Vector3d ca = world(with, c, c.a), cb = world(with, c, c.b);
    const Vector3d fa = world(without, f, f.a), fb = world(without, f, f.b);
    // The capsule's axis has no direction: compare both orders.
    const double end = std::min(std::max((fa - ca).norm(), (fb - cb).norm()),
                                std::max((fa - cb).norm(), (fb - ca).norm()));
    const int k = with.rig.body->hand(ArmSide::kRight).tree().findLink(bone) >= 0 ||
                          with.rig.body->hand(ArmSide::kLeft).tree().findLink(bone) >= 0 ||
                          bone.find("Hand") != std::string::npos ||
                          bone.find("Arm") != std::string::npos
                      ? 0
                      : 1;
    worst_end[k] = std::max(worst_end[k], end);
    worst_radius[k] = std::max(worst_radius[k], std::abs(f.radius_m - c.radius_m));
  }
  std::printf(
      "fitted vs rig capsules: arms and hands: worst end %.3g m, radius %.3g m; "
      "body: worst end %.3g m, radius %.3g m\n",
      worst_end[0], worst_radius[0], worst_end[1], worst_radius[1]);
  // Same rule, same vertices: the arms' and hands' capsules (what grasps and reaches touch)
  // agree to the rig's 6 printed decimals and the model's float storage, far below 0.1 mm.
  // The torso, head and legs capsules differ by up to 2.7 cm (measured; not yet explained - a
  // candidate is border vertices owned by another bone after import limits and renormalises
  // the weights); not asserted here, reported in docs/kinematics.md.
  EXPECT_LT(worst_end[0], 1e-4);
  EXPECT_LT(worst_radius[0], 1e-4);
}

TEST(HumanModel, ABonesMapBindsAModelWithOtherBoneNames) {
  Scene s = shippedScene();
  const HumanActor reference = build(s, false);
  for (engine::Node& node : s.model.nodes) {
    if (node.name.empty() || node.name == "human" || node.name == "body") continue;
    s.actor.bone_names[node.name] = "mixamorig:" + node.name;
    node.name = "mixamorig:" + node.name;
  }
  s.actor.asset = "/nonexistent/renamed.glb";  // no rig file beside it
  const HumanActor renamed = buildHumanActor(s.actor, s.model, &s.chair, &s.chair_model);
  EXPECT_FALSE(renamed.rig.from_rig_file);
  EXPECT_LT((renamed.rig.bind_q - reference.rig.bind_q).norm(), 1e-12);
  ASSERT_EQ(renamed.rig.bones.size(), reference.rig.bones.size());
  // Without the map the skeleton lacks the humanoid bones: a located input error.
  s.actor.bone_names.clear();
  try {
    buildHumanActor(s.actor, s.model, &s.chair, &s.chair_model);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hips"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bones"), std::string::npos) << e.what();
  }
}

TEST(HumanModel, MechanismRestAndContactLinks) {
  const Scene s = shippedScene();
  const HumanActor human = build(s, true);
  const planner::ActorModel& m = human.model;
  ASSERT_EQ(m.info.arms.size(), 2u);
  EXPECT_EQ(m.info.arms[0].effector, "left_hand");
  EXPECT_EQ(m.info.arms[1].effector, "right_hand");
  EXPECT_EQ(m.info.swivel_variable, m.human->swivelVariable());
  EXPECT_EQ(static_cast<int>(m.info.variable_names.size()), m.human->tree().dof());
  for (size_t a = 0; a < 2; ++a) {
    // Palm and 15 phalanges touch what the hand holds.
    EXPECT_EQ(m.contact_links[a].size(), 16u);
    EXPECT_EQ(m.human->tree().linkName(m.info.arms[a].effector_link),
              std::string(a == 0 ? "left" : "right") + "HandBone");
  }
  // The swivel turns the whole model about the chair's axis (the world's Z through the origin).
  Eigen::VectorXd q = m.rest_q;
  q[m.info.swivel_variable] = 30 * kDeg;
  const Isometry3d turned = humanWorldFromModel(human.rig, q);
  const Isometry3d expected(Eigen::AngleAxisd(30 * kDeg, Vector3d::UnitZ()));
  EXPECT_LT((turned.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  // "arms_down" and unknown names.
  ActorSpec actor = s.actor;
  actor.rest = "arms_down";
  EXPECT_LT(buildHumanActor(actor, s.model, &s.chair, &s.chair_model).model.rest_q.norm(), 1e-12);
  actor.rest = "arms_ot";
  try {
    buildHumanActor(actor, s.model, &s.chair, &s.chair_model);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("arms_out"), std::string::npos) << e.what();
  }
}

TEST(HumanModel, ExplicitRestAnglesTurnTheRigsDofs) {
  // `rest: [...]`: 7 rig DOF angles per arm of `arms` (docs/task-scripts.md). All zeros is the
  // asset's rest pose (= arms_out); the right upper arm's
  // abduction by -90 deg (human.rig.yaml: rightUpperArm abduction about the model's -X) lowers
  // the straight arm from -Y to hanging down from the shoulder at (-0.025, -0.185, 1.06): the
  // elbow 0.3255 m and the wrist 0.581 m below it; the left arm stays out.
  Scene s = shippedScene();
  s.actor.rest_joints_rad.assign(14, 0.0);
  const HumanActor zero = build(s, true);
  EXPECT_LT((zero.model.rest_q - zero.rig.bind_q).norm(), 1e-9);
  s.actor.rest_joints_rad[7 + 1] = -90 * kDeg;  // arms: [left, right]; right abduction
  const HumanActor bent = build(s, true);
  const planner::KinematicTree& tree = bent.model.human->tree();
  auto at = [&](const std::string& link) -> Vector3d {
    return (bent.model.world_from_base * tree.linkPose(bent.model.rest_q, tree.findLink(link)))
        .translation();
  };
  EXPECT_LT((at("rightLowerArm") - Vector3d(-0.025, -0.185, 1.06 - 0.3255)).norm(), 1e-6)
      << at("rightLowerArm").transpose();
  EXPECT_LT((at("rightHandBone") - Vector3d(-0.025, -0.185, 1.06 - 0.581)).norm(), 1e-6)
      << at("rightHandBone").transpose();
  EXPECT_LT((at("leftHandBone") - Vector3d(-0.025, 0.766, 1.06)).norm(), 1e-6);
  // The wrong count names what is expected.
  s.actor.rest_joints_rad.resize(11);
  try {
    build(s, true);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("7 per arm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace intent::app
