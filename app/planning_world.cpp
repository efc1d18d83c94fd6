#include "app/planning_world.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "app/diagnostic.hpp"
#include "app/human_model.hpp"
#include "planner/kinematics/human_body.hpp"

namespace intent::app {

namespace {

using planner::ActorModel;
using planner::ArmSide;
using planner::LinkGeometrySpec;
using planner::TriangleMesh;

// How the seated human is placed; kept for the sites.
struct HumanFrames {
  Eigen::Isometry3d torso_from_model = Eigen::Isometry3d::Identity();  // the rig's constant
};

// Model-from-node transforms of a model at rest, by node name.
std::optional<Eigen::Isometry3d> restNodePose(const engine::Model& model, const std::string& name) {
  const auto node = model.findNode(name);
  if (!node) return std::nullopt;
  const auto world = engine::Pose(model).worldTransforms();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = world[static_cast<size_t>(*node)].matrix().cast<double>();
  return pose;
}

// The seated human, built from its skinned asset by buildHumanActor (app/human_model.hpp):
// the same skeleton, capsules and hand-bone effector frames that app::bind poses for the
// renderer and the exporter. The seat prop rides on the torso link (the chair turns with it).
ActorModel humanActor(const ActorSpec& spec, const LoadedActor& loaded, const PropSpec* seat_spec,
                      const LoadedProp* seat, HumanFrames& frames) {
  HumanActor human =
      buildHumanActor(spec, *loaded.model, seat_spec, seat ? seat->model.get() : nullptr);
  frames.torso_from_model = human.rig.torso_from_model;
  ActorModel actor = std::move(human.model);
  actor.self_contacts = std::move(human.allowed_self_contacts);
  if (seat) {
    // The chair, in its prop frame, on the torso link at swivel 0.
    LinkGeometrySpec chair;
    chair.link = actor.human->torsoLink();
    chair.mesh = seat->mesh;
    chair.mesh.name = spec.name + "/" + seat_spec->name;
    chair.link_from_mesh = actor.world_from_base.inverse() * seat_spec->world_from_prop;
    // (Bodies on one link are never checked against each other: the torso sits on the chair.)
    actor.links.push_back(std::move(chair));
  }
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
  // Rest, set by joint name: the script's values (one per movable URDF joint, in file order),
  // else the named configuration's (`home` and joints it does not name: 0).
  std::map<std::string, double> rest_by_joint = spec.rest_named_joints;
  if (!spec.rest_joints_rad.empty()) {
    rest_by_joint.clear();
    size_t i = 0;
    for (const UrdfJoint& joint : loaded.robot->joints)
      if (joint.type != planner::JointType::kFixed && i < spec.rest_joints_rad.size())
        rest_by_joint[joint.name] = spec.rest_joints_rad[i++];
  }
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(tree->dof());
  for (int v = 0; v < tree->dof(); ++v) {
    const auto it = rest_by_joint.find(tree->joint(tree->jointOfVariable(v)).name);
    if (it != rest_by_joint.end()) rest[v] = it->second;
  }
  actor.rest_q = tree->clampToLimits(rest);
  return actor;
}

const planner::KinematicTree& treeOf(const ActorModel& actor) {
  return actor.human ? actor.human->tree() : *actor.robot_tree;
}

}  // namespace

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
    // Hand grasps are written for the rig's hand-bone frames, which are the human's effector
    // links (HumanBody::effectorLink): they are used as given.
    object.grasps = loaded.objects[o].grasps;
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
          // The hand bone's frame is the effector link's frame.
          site.link = problem.actors[a].human->effectorLink(spec.bone == "leftHand"
                                                                ? ArmSide::kLeft
                                                                : ArmSide::kRight);
          site.parent_from_site = spec.offset;
        } else {
          site.link = problem.actors[a].human->torsoLink();
          // Rest bone frames have the model's axes (human.rig.yaml), so only its origin counts.
          Eigen::Isometry3d model_from_bone_axes = Eigen::Isometry3d::Identity();
          model_from_bone_axes.translation() = model_from_bone->translation();
          site.parent_from_site = frames.torso_from_model * model_from_bone_axes * spec.offset;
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
