#include "app/planning_world.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "app/diagnostic.hpp"
#include "planner/kinematics/human_body.hpp"

namespace intent::app {

namespace {

using planner::ActorModel;
using planner::ArmSide;
using planner::LinkGeometrySpec;
using planner::TriangleMesh;

constexpr double kDeg = M_PI / 180.0;

// The seated human's shoulders sit 0.34 H above the seat (HumanBodyParameters' convention).
constexpr double kShoulderAboveSeatPerStature = 0.34;

std::string sideName(ArmSide side) {
  return side == ArmSide::kLeft ? "left" : "right";
}

// A capsule hull along the link's -z from the origin (the human arm's segment convention).
LinkGeometrySpec downwardCapsule(int link, const std::string& name, double radius_m,
                                 double length_m) {
  LinkGeometrySpec spec;
  spec.link = link;
  spec.mesh = planner::makeCapsuleMesh(name, radius_m, length_m, 8);
  spec.link_from_mesh = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());  // +z -> -z
  return spec;
}

// Model-from-node transforms of a model at rest, by node name.
std::optional<Eigen::Isometry3d> restNodePose(const engine::Model& model, const std::string& name) {
  const auto node = model.findNode(name);
  if (!node) return std::nullopt;
  const auto world = engine::Pose(model).worldTransforms();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = world[static_cast<size_t>(*node)].matrix().cast<double>();
  return pose;
}

// How the seated human is built and placed; kept for the sites.
struct HumanFrames {
  Eigen::Isometry3d world_from_model;  // the actor's asset frame
  Eigen::Isometry3d world_from_seat;   // HumanBody's root
  Eigen::Isometry3d model_from_torso;  // torso at swivel 0, in the model frame
};

// The seated human as HumanBody (docs/kinematics.md), its shoulders taken from the asset's
// upper-arm bones, placed so that the torso frame (x right, y forward, z up) matches the
// asset's model frame (X forward, Y left, Z up) turned by the swivel.
ActorModel humanActor(const ActorSpec& spec, const LoadedActor& loaded, const PropSpec* seat_spec,
                      const LoadedProp* seat, HumanFrames& frames) {
  planner::HumanBodyParameters parameters = planner::HumanBodyParameters::fromStature(1.75);
  const auto left = restNodePose(*loaded.model, spec.bone_names.count("leftUpperArm")
                                                    ? spec.bone_names.at("leftUpperArm")
                                                    : "leftUpperArm");
  const auto right = restNodePose(*loaded.model, spec.bone_names.count("rightUpperArm")
                                                     ? spec.bone_names.at("rightUpperArm")
                                                     : "rightUpperArm");
  if (!left || !right)
    throw InputError(spec.where, "actor '" + spec.name +
                                     "': its model has no leftUpperArm/rightUpperArm bones to "
                                     "place the shoulders (map them with bone_names)");
  const double shoulder_z = 0.5 * (left->translation().z() + right->translation().z());
  const double seat_z = shoulder_z - kShoulderAboveSeatPerStature * parameters.stature_m;
  // model_from_torso: origin on the model's vertical axis at seat height; x = -Y, y = X.
  Eigen::Isometry3d model_from_torso = Eigen::Isometry3d::Identity();
  model_from_torso.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  model_from_torso.translation() = Eigen::Vector3d(0, 0, seat_z);
  const Eigen::Isometry3d torso_from_model = model_from_torso.inverse();
  parameters.left_shoulder_m = torso_from_model * left->translation();
  parameters.right_shoulder_m = torso_from_model * right->translation();
  auto body = std::make_shared<const planner::HumanBody>(parameters);
  const planner::KinematicTree& tree = body->tree();

  frames.world_from_model = spec.world_from_base;
  frames.model_from_torso = model_from_torso;
  frames.world_from_seat = spec.world_from_base * model_from_torso;

  ActorModel actor;
  actor.human = body;
  actor.world_from_base = frames.world_from_seat;
  actor.info.name = spec.name;
  actor.info.kind = planner::MechanismKind::kHuman;
  for (int v = 0; v < tree.dof(); ++v)
    actor.info.variable_names.push_back(tree.joint(tree.jointOfVariable(v)).name);
  actor.info.swivel_variable = spec.swivel_seat ? body->swivelVariable() : -1;

  // Collision geometry: torso, upper arms, forearms, palms, phalanges; the seat prop rides on
  // the torso (the swivel chair turns with it).
  const int torso = body->torsoLink();
  {
    LinkGeometrySpec chest;
    chest.link = torso;
    chest.mesh = planner::makeCapsuleMesh(spec.name + ".torso", 0.13, 0.42 - 0.13, 8);
    chest.link_from_mesh = Eigen::Translation3d(0, -0.02, 0.13);
    actor.links.push_back(chest);
  }
  if (seat) {
    // The chair, in its prop frame, on the torso link at swivel 0: it turns with the person.
    LinkGeometrySpec chair;
    chair.link = torso;
    chair.mesh = seat->mesh;
    chair.mesh.name = spec.name + "." + seat_spec->name;
    chair.link_from_mesh = frames.world_from_seat.inverse() * seat_spec->world_from_prop;
    actor.links.push_back(chair);
  }
  for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
    const std::string s = sideName(side);
    if (std::find(spec.arms.begin(), spec.arms.end(), s) == spec.arms.end() && !spec.arms.empty())
      continue;
    const std::string prefix = s;
    const int upper = tree.findLink(prefix + "UpperArm");
    const int lower = tree.findLink(prefix + "LowerArm");
    const int hand = body->handLink(side);
    const auto& arm_parameters = body->arm(side).parameters();
    actor.links.push_back(downwardCapsule(upper, spec.name + "." + prefix + "UpperArm", 0.045,
                                          arm_parameters.upper_arm_length_m - 0.045));
    actor.links.push_back(downwardCapsule(lower, spec.name + "." + prefix + "LowerArm", 0.035,
                                          arm_parameters.forearm_length_m - 0.035));
    LinkGeometrySpec palm;
    palm.link = hand;
    palm.mesh =
        planner::makeBoxMesh(spec.name + "." + prefix + "Palm", Eigen::Vector3d(0.025, 0.08, 0.08));
    palm.link_from_mesh = Eigen::Translation3d(0, 0, -0.04 - 0.01);
    actor.links.push_back(palm);
    std::vector<int> contact = {hand};
    const planner::HandModel& hand_model = body->hand(side);
    for (const planner::FingerSegment& segment : hand_model.segments()) {
      const std::string name = hand_model.tree().linkName(segment.link);
      const int link = tree.findLink(name);
      actor.links.push_back(
          downwardCapsule(link, spec.name + "." + name, segment.radius_m, segment.length_m));
      contact.push_back(link);
    }
    planner::PlanArm arm;
    arm.name = spec.name + "." + s;
    arm.effector = s + "_hand";
    arm.arm_variables = body->armVariables(side);
    arm.finger_variables = body->handVariables(side);
    arm.effector_link = hand;
    actor.info.arms.push_back(arm);
    actor.contact_links.push_back(contact);
  }

  // Rest: the script's joints, else "arms_out" (upper arms straight out to the sides, elbows
  // straight, the asset's rest pose) or "arms_down" (hanging).
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(tree.dof());
  if (static_cast<int>(spec.rest_joints_rad.size()) == tree.dof()) {
    rest = Eigen::Map<const Eigen::VectorXd>(spec.rest_joints_rad.data(), tree.dof());
  } else if (spec.rest != "arms_down") {
    for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
      const std::vector<int>& vars = body->armVariables(side);
      rest[vars[0]] = 90 * kDeg;  // shoulder yaw: outward
      rest[vars[1]] = 90 * kDeg;  // elevation: horizontal
    }
  }
  actor.rest_q = tree.clampToLimits(rest);
  return actor;
}

// The link subtree below `link` (itself included).
std::vector<int> subtree(const planner::KinematicTree& tree, int link) {
  std::vector<int> out;
  for (int l = 0; l < tree.linkCount(); ++l) {
    int at = l;
    while (at >= 0 && at != link) {
      const int j = tree.parentJoint(at);
      at = j < 0 ? -1 : tree.joint(j).parent_link;
    }
    if (at == link) out.push_back(l);
  }
  return out;
}

// A URDF robot: the arm chain to link `tool` (the grasp files' gripper frame), the other
// movable joints as the gripper's fingers, URDF collision meshes per link.
ActorModel robotActor(const ActorSpec& spec, const LoadedActor& loaded) {
  auto tree = std::make_shared<const planner::KinematicTree>(toKinematicTree(*loaded.robot));
  const int tool = tree->findLink("tool");
  if (tool < 0)
    throw InputError(spec.where, "robot '" + spec.name + "' (" + spec.urdf.string() +
                                     ") has no link 'tool': the gripper frame its grasps use "
                                     "(docs/grasp-sets.md)");
  ActorModel actor;
  actor.robot_tree = tree;
  actor.world_from_base = spec.world_from_base;
  actor.info.name = spec.name;
  actor.info.kind = planner::MechanismKind::kRobot;
  for (int v = 0; v < tree->dof(); ++v)
    actor.info.variable_names.push_back(tree->joint(tree->jointOfVariable(v)).name);
  planner::PlanArm arm;
  arm.name = spec.name;
  arm.effector = "gripper";
  arm.arm_variables = tree->variablesToLink(tool);
  arm.effector_link = tool;
  for (int v = 0; v < tree->dof(); ++v)
    if (std::find(arm.arm_variables.begin(), arm.arm_variables.end(), v) == arm.arm_variables.end())
      arm.finger_variables.push_back(v);
  // Contact links: the subtree of the link the fingers hang from (palm, fingers, tool).
  int hub = tree->joint(tree->parentJoint(tool)).parent_link;
  if (!arm.finger_variables.empty())
    hub = tree->joint(tree->jointOfVariable(arm.finger_variables.front())).parent_link;
  actor.contact_links.push_back(subtree(*tree, hub));
  actor.info.arms.push_back(arm);
  for (const LoadedLinkGeometry& geometry : loaded.collision) {
    LinkGeometrySpec link;
    link.link = tree->findLink(geometry.link);
    link.mesh = geometry.mesh;
    actor.links.push_back(link);
  }
  // Rest: the script's joint values, else the zero configuration ("vertical" for the shipped
  // arm), clamped into the limits.
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(tree->dof());
  if (static_cast<int>(spec.rest_joints_rad.size()) == tree->dof())
    rest = Eigen::Map<const Eigen::VectorXd>(spec.rest_joints_rad.data(), tree->dof());
  actor.rest_q = tree->clampToLimits(rest);
  return actor;
}

const planner::KinematicTree& treeOf(const ActorModel& actor) {
  return actor.human ? actor.human->tree() : *actor.robot_tree;
}

}  // namespace

Eigen::Matrix3d humanHandLinkFromRigHand(const std::string& side) {
  // Columns: the rig hand's X (thumb side), Y (along the fingers on the left hand, against
  // them on the right) and Z (back of the hand) in the HumanBody hand link frame.
  Eigen::Matrix3d r;
  if (side == "left")
    r << 0, 0, -1,  //
        1, 0, 0,    //
        0, -1, 0;
  else
    r << 0, 0, 1,  //
        1, 0, 0,   //
        0, 1, 0;
  return r;
}

planner::ManipulationProblem buildManipulationProblem(const LoadedShot& loaded) {
  const Shot& shot = loaded.shot;
  planner::ManipulationProblem problem;

  // Seat props ride with their actors; every other prop is a static obstacle.
  std::set<std::string> seats;
  for (const ActorSpec& actor : shot.actors)
    if (!actor.seat_prop.empty() && !actor.asset.empty()) seats.insert(actor.seat_prop);
  std::vector<int> obstacle_of_prop(shot.props.size(), -1);
  for (size_t p = 0; p < shot.props.size(); ++p) {
    if (seats.count(shot.props[p].name)) continue;
    planner::ObstacleModel obstacle;
    obstacle.name = shot.props[p].name;
    obstacle.mesh = loaded.props[p].mesh;
    obstacle.world_from_prop = shot.props[p].world_from_prop;
    obstacle.top_z_m = loaded.props[p].top_z_m;
    obstacle_of_prop[p] = static_cast<int>(problem.obstacles.size());
    problem.obstacles.push_back(std::move(obstacle));
  }

  std::vector<HumanFrames> human_frames(shot.actors.size());
  for (size_t a = 0; a < shot.actors.size(); ++a) {
    const ActorSpec& spec = shot.actors[a];
    if (loaded.actors[a].robot) {
      problem.actors.push_back(robotActor(spec, loaded.actors[a]));
      continue;
    }
    const PropSpec* seat_spec = nullptr;
    const LoadedProp* seat = nullptr;
    for (size_t p = 0; p < shot.props.size(); ++p)
      if (shot.props[p].name == spec.seat_prop) {
        seat_spec = &shot.props[p];
        seat = &loaded.props[p];
      }
    ActorModel actor = humanActor(spec, loaded.actors[a], seat_spec, seat, human_frames[a]);
    problem.actors.push_back(std::move(actor));
  }

  for (size_t o = 0; o < shot.objects.size(); ++o) {
    const ObjectSpec& spec = shot.objects[o];
    planner::ObjectModel object;
    object.name = spec.name;
    object.mesh = loaded.objects[o].mesh;
    object.world_from_object = loaded.objects[o].world_from_object;
    object.support = spec.support;
    object.grasps = loaded.objects[o].grasps;
    // Hand grasps are written for the rig's hand-bone frames: re-express them for the hand
    // links of the HumanBody trees.
    for (planner::Grasp& grasp : object.grasps.grasps)
      for (planner::GraspEffector& effector : grasp.effectors) {
        if (effector.effector != "left_hand" && effector.effector != "right_hand") continue;
        Eigen::Isometry3d rig_from_link = Eigen::Isometry3d::Identity();
        rig_from_link.linear() =
            humanHandLinkFromRigHand(effector.effector == "left_hand" ? "left" : "right")
                .transpose();
        effector.object_from_effector = effector.object_from_effector * rig_from_link;
      }
    problem.objects.push_back(std::move(object));
  }

  for (const SiteSpec& spec : shot.sites) {
    planner::SiteModel site;
    site.name = spec.name;
    if (!spec.actor.empty()) {
      const auto it = std::find_if(shot.actors.begin(), shot.actors.end(),
                                   [&](const ActorSpec& a) { return a.name == spec.actor; });
      if (it == shot.actors.end())
        throw InputError(spec.where, "site '" + spec.name + "': no actor '" + spec.actor + "'");
      const size_t a = static_cast<size_t>(it - shot.actors.begin());
      site.actor = static_cast<int>(a);
      const planner::KinematicTree& tree = treeOf(problem.actors[a]);
      if (loaded.actors[a].robot) {
        site.link = tree.findLink(spec.bone);
        if (site.link < 0)
          throw InputError(spec.where, "site '" + spec.name + "': robot '" + spec.actor +
                                           "' has no link '" + spec.bone + "'");
        site.parent_from_site = spec.offset;
      } else {
        // A bone of the asset: hands map to HumanBody's hand links, every other bone rides on
        // the torso (this body's spine, neck and head do not bend).
        const std::string bone =
            it->bone_names.count(spec.bone) ? it->bone_names.at(spec.bone) : spec.bone;
        const auto model_from_bone = restNodePose(*loaded.actors[a].model, bone);
        if (!model_from_bone)
          throw InputError(spec.where, "site '" + spec.name + "': actor '" + spec.actor +
                                           "' has no bone '" + spec.bone + "'");
        const HumanFrames& frames = human_frames[a];
        if (spec.bone == "leftHand" || spec.bone == "rightHand") {
          const std::string side = spec.bone == "leftHand" ? "left" : "right";
          site.link =
              problem.actors[a].human->handLink(side == "left" ? ArmSide::kLeft : ArmSide::kRight);
          Eigen::Isometry3d link_from_rig = Eigen::Isometry3d::Identity();
          link_from_rig.linear() = humanHandLinkFromRigHand(side);
          site.parent_from_site = link_from_rig * spec.offset;
        } else {
          site.link = problem.actors[a].human->torsoLink();
          // Rest bone frames have the model's axes (human.rig.yaml), so only its origin counts.
          Eigen::Isometry3d model_from_bone_axes = Eigen::Isometry3d::Identity();
          model_from_bone_axes.translation() = model_from_bone->translation();
          site.parent_from_site =
              frames.model_from_torso.inverse() * model_from_bone_axes * spec.offset;
        }
      }
    } else if (!spec.prop.empty()) {
      const auto it = std::find_if(shot.props.begin(), shot.props.end(),
                                   [&](const PropSpec& p) { return p.name == spec.prop; });
      if (it == shot.props.end())
        throw InputError(spec.where, "site '" + spec.name + "': no prop '" + spec.prop + "'");
      site.parent_from_site = it->world_from_prop * spec.offset;
    } else {
      site.parent_from_site = spec.offset;
    }
    problem.sites.push_back(site);
  }

  auto indexOf = [](const auto& list, const std::string& name) {
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return static_cast<int>(i);
    return -1;
  };
  for (const TaskSpec& spec : shot.tasks) {
    planner::TaskGoal goal;
    goal.text = spec.text;
    goal.object = indexOf(shot.objects, spec.object);
    switch (spec.verb) {
      case TaskVerb::kPut:
        goal.verb = planner::TaskGoal::Verb::kPut;
        break;
      case TaskVerb::kMove:
        goal.verb = planner::TaskGoal::Verb::kMove;
        break;
      case TaskVerb::kGive:
        goal.verb = planner::TaskGoal::Verb::kGive;
        break;
      case TaskVerb::kPickUp:
        goal.verb = planner::TaskGoal::Verb::kPickUp;
        break;
      case TaskVerb::kPlace:
        goal.verb = planner::TaskGoal::Verb::kPlace;
        break;
      case TaskVerb::kHold:
        goal.verb = planner::TaskGoal::Verb::kHold;
        break;
    }
    if (!spec.target.empty()) {
      if (spec.verb == TaskVerb::kGive) {
        goal.receiver = indexOf(shot.actors, spec.target);
      } else {
        goal.site = indexOf(shot.sites, spec.target);
        const int prop = indexOf(shot.props, spec.target);
        if (prop >= 0) goal.support = obstacle_of_prop[static_cast<size_t>(prop)];
        if (prop >= 0 && goal.support < 0)
          throw InputError(spec.where, "task '" + spec.text + "': '" + spec.target +
                                           "' is a seat that turns with its actor, not a "
                                           "surface to put things on");
      }
    }
    if (spec.goal) {
      goal.position_m = spec.goal->position_m;
      goal.rotation = spec.goal->rotation;
    }
    goal.at_xy_m = spec.at_xy_m;
    goal.yaw_rad = spec.yaw_rad;
    problem.tasks.push_back(goal);
  }
  return problem;
}

}  // namespace intent::app
