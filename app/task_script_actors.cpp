// The actors of a task script: skinned humans (their skeleton, rig file and arms) and URDF
// robots (their links, joints and named configurations), and the rest posture each starts in.
#include <algorithm>
#include <cmath>
#include <system_error>

#include "app/did_you_mean.hpp"
#include "app/rig_effector.hpp"
#include "app/grasps_command.hpp"
#include "app/task_script_compiler.hpp"
#include "app/yaml_document.hpp"

namespace intent::app::script {

namespace fs = std::filesystem;

namespace {

// The movable joints of a robot, in file order (= the planner's variables).
std::vector<const UrdfJoint*> movableJoints(const UrdfRobot& robot) {
  std::vector<const UrdfJoint*> joints;
  for (const UrdfJoint& j : robot.joints)
    if (j.type != planner::JointType::kFixed) joints.push_back(&j);
  return joints;
}

// The named rest postures of a human (the asset's rest pose "arms_out", upper arms out to the
// sides; "arms_down", hanging). Matches app/human_model.hpp humanRestNames().
const std::vector<std::string>& humanRestNames() {
  static const std::vector<std::string> names = {"arms_out", "arms_down"};
  return names;
}

// Joint values written by a generator with 6 decimals (URDF limits, named configurations) are
// within 5e-7 of the exact value: limits are compared with this slack [rad or m].
constexpr double kJointLimitSlack = 1e-6;

}  // namespace

void Compiler::compileActor(const Entry& entry) {
  const std::string what = "actor '" + entry.name + "'";
  const Fields f(
      *this, entry.body, what,
      {"name", "asset", "urdf", "position", "rpy", "yaw", "seat", "arms", "rest", "bones", "scale",
       "units"});
  checkEntryName(f, entry);
  ActorSpec actor;
  actor.name = entry.name;
  actor.where = locate(entry.body);
  if (f.has("asset") && f.has("urdf"))
    fail(f.keyNode("urdf"), what + " has both 'asset' (a humanoid) and 'urdf' (a robot); give one");
  if (!f.has("asset") && !f.has("urdf"))
    fail(entry.body, what + " needs 'asset' (a skinned humanoid) or 'urdf' (a robot)");
  const bool human = f.has("asset");
  if (!human && (f.has("scale") || f.has("units")))
    fail(f.keyNode(f.has("scale") ? "scale" : "units"),
         what + " is a URDF robot, in URDF's metres: scale its meshes with the URDF's own "
                "<mesh scale=\"...\">");
  if (human) {
    actor.asset = readFile(f.get("asset"), "asset of " + what, AssetKind::kModel);
    // Uniform (a skinned rig must not be sheared); the model and its rig file are scaled
    // alike, once: the model at import, the rig by scaledRigFile (also in buildHumanActor).
    actor.scale = readScale(f, what, "a skinned rig must not be sheared").x();
    std::vector<std::string> nodes;
    if (const auto model = cachedModel(actor.asset, Eigen::Vector3d::Constant(actor.scale));
        model && !model->skins.empty())
      for (const engine::Node& node : model->nodes) nodes.push_back(node.name);
    skeleton_nodes_[entry.name] = std::move(nodes);
    // A rig file beside the asset states its DOFs, limits and hand postures; its errors
    // point into it.
    const fs::path shown = (folder_ / f.get("asset").Scalar()).lexically_normal();
    if (const auto rig = rigFileFor(shown))
      rigs_[entry.name] = scaledRigFile(readRigFile(*rig), actor.scale);
  } else {
    actor.urdf = readFile(f.get("urdf"), "urdf of " + what, AssetKind::kUrdf);
    // The URDF reader the planner's robot comes from (app/urdf.hpp) must accept it too; its
    // errors point into the URDF file itself.
    const UrdfRobot robot =
        parseUrdfFile((folder_ / f.get("urdf").Scalar()).lexically_normal().string());
    for (const UrdfLink& link : robot.links) urdf_links_[entry.name].push_back(link.name);
    robots_[entry.name] = robot;
    actor.robot = std::make_shared<const UrdfRobot>(robot);
  }
  actor.world_from_base = readPlacement(f, "position");
  if (human)
    reportSize(what, actor.asset, Eigen::Vector3d::Constant(actor.scale), actor.where,
               actor.size_m, false, true);

  if (f.has("seat")) {
    if (!human) fail(f.keyNode("seat"), what + " is a robot: only humans sit on a seat");
    const Fields seat(*this, f.get("seat"), "the seat of " + what, {"swivel", "prop"});
    if (seat.has("swivel")) actor.swivel_seat = readBool(seat.get("swivel"), "swivel");
    if (seat.has("prop")) {
      const YAML::Node node = seat.get("prop");
      lookUp(readString(node, "seat prop"), {NameKind::kProp}, "the seat", node, 0);
      actor.seat_prop = node.Scalar();
    }
  }

  if (human) actor.arms = {"left", "right"};
  if (f.has("arms")) {
    if (!human) fail(f.keyNode("arms"), what + " is a robot with one arm: 'arms' is for humans");
    const YAML::Node arms = f.get("arms");
    if (!arms.IsSequence() || arms.size() == 0)
      fail(arms, "arms of " + what + " must be a list: [left], [right] or [left, right]");
    actor.arms.clear();
    for (const auto& arm : arms) {
      const std::string side = readString(arm, "arm");
      if (side != "left" && side != "right")
        fail(arm, "unknown arm '" + side + "'" + didYouMean(side, {"left", "right"}) +
                      "; arms are left and right");
      if (std::find(actor.arms.begin(), actor.arms.end(), side) != actor.arms.end())
        fail(arm, "arm '" + side + "' is listed twice");
      actor.arms.push_back(side);
    }
  }

  compileRest(f, entry, actor);

  if (f.has("bones")) {
    if (!human) fail(f.keyNode("bones"), what + " is a robot: its links are named by its URDF");
    const YAML::Node bones = f.get("bones");
    if (!bones.IsMap())
      fail(bones, "bones of " + what + " must map humanoid bone names to the asset's names");
    for (auto it = bones.begin(); it != bones.end(); ++it) {
      const std::string humanoid = readString(it->first, "humanoid bone name");
      const auto& known = humanoidBoneNames();
      if (std::find(known.begin(), known.end(), humanoid) == known.end())
        fail(it->first, "unknown humanoid bone '" + humanoid + "'" + didYouMean(humanoid, known));
      const std::string mapped = readString(it->second, "bone name");
      const auto& skeleton = skeleton_nodes_.at(entry.name);
      if (!skeleton.empty() &&
          std::find(skeleton.begin(), skeleton.end(), mapped) == skeleton.end())
        fail(it->second, "the skeleton of " + what + " has no bone '" + mapped + "'" +
                             didYouMean(mapped, skeleton));
      actor.bone_names[humanoid] = mapped;
    }
  }
  shot_.actors.push_back(std::move(actor));
}

std::string Compiler::autoGraspProblem() const {
  std::vector<std::string> why;
  for (const ActorSpec& actor : shot_.actors) {
    if (!actor.urdf.empty()) {
      if (!robotFingerJoints(robots_.at(actor.name)).empty()) return "";
      why.push_back("robot '" + actor.name + "' has no gripper fingers (movable joints off the "
                    "chain to link 'tool')");
      continue;
    }
    const auto rig = rigs_.find(actor.name);
    if (rig == rigs_.end()) {
      why.push_back("actor '" + actor.name + "' has no rig file beside its model");
      continue;
    }
    for (const std::string& side : actor.arms) {
      try {
        rigHandEffector(rig->second, side);
        return "";
      } catch (const InputError& e) {
        why.push_back(e.what());
      }
    }
  }
  if (shot_.actors.empty()) return "the scene has no actors";
  std::string text;
  for (const auto& w : why) text += (text.empty() ? "" : "; ") + w;
  return text;
}

GraspEffectorCatalogue Compiler::effectorCatalogue() const {
  GraspEffectorCatalogue catalogue;
  for (const ActorSpec& actor : shot_.actors) {
    if (actor.urdf.empty()) {
      const auto rig = rigs_.find(actor.name);
      for (const std::string& side : actor.arms)
        catalogue.arms[side + "_hand"].push_back(
            humanHandArm(actor.name, side, rig == rigs_.end() ? nullptr : &rig->second));
    } else {
      catalogue.arms["gripper"].push_back(robotGripperArm(actor.name, robots_.at(actor.name)));
    }
  }
  return catalogue;
}

void Compiler::compileRest(const Fields& f, const Entry& entry, ActorSpec& actor) {
  const std::string what = "actor '" + entry.name + "'";
  const bool human = actor.urdf.empty();
  // Robots: `home` (every joint 0) and the named configurations of <urdf>.limits.yaml.
  std::vector<std::string> names = human ? humanRestNames() : std::vector<std::string>{"home"};
  std::map<std::string, std::map<std::string, double>> configurations;
  const UrdfRobot* robot = human ? nullptr : &robots_.at(entry.name);
  if (robot) {
    fs::path limits = (folder_ / f.get("urdf").Scalar()).lexically_normal();
    limits.replace_extension(".limits.yaml");
    std::error_code ec;
    if (fs::is_regular_file(limits, ec)) {
      const YamlDocument doc = YamlDocument::load(limits.string());
      const YAML::Node named =
          doc.root().IsMap() ? doc.root()["named_configurations"] : YAML::Node();
      if (named.IsDefined() && !named.IsMap())
        doc.fail(named, "named_configurations must map names to {joint: value}");
      const auto movable = movableJoints(*robot);
      std::vector<std::string> joint_names;
      for (const UrdfJoint* j : movable) joint_names.push_back(j->name);
      if (named.IsDefined())
        for (auto it = named.begin(); it != named.end(); ++it) {
          const std::string name = doc.readString(it->first, "configuration name");
          if (!it->second.IsMap())
            doc.fail(it->second, "configuration '" + name + "' must map joint names to values");
          auto& values = configurations[name];
          for (auto v = it->second.begin(); v != it->second.end(); ++v) {
            const std::string joint = doc.readString(v->first, "joint name");
            const auto at = std::find(joint_names.begin(), joint_names.end(), joint);
            if (at == joint_names.end())
              doc.fail(v->first, "configuration '" + name + "' names joint '" + joint +
                                     "', which is not a movable joint of " +
                                     actor.urdf.filename().string() +
                                     didYouMean(joint, joint_names));
            const UrdfJoint& j = *movable[at - joint_names.begin()];
            const double value = doc.readNumber(v->second, joint + " of '" + name + "'");
            if (value < j.lower - kJointLimitSlack || value > j.upper + kJointLimitSlack)
              doc.fail(v->second, joint + " of '" + name + "' is " + formatNumber(value) +
                                      ", outside its limits [" + formatNumber(j.lower) + ", " +
                                      formatNumber(j.upper) + "]");
            values[joint] = value;
          }
          if (name != "home") names.push_back(name);
        }
    }
  }
  actor.rest = human ? "arms_out" : "home";
  if (f.has("rest")) {
    const YAML::Node rest = f.get("rest");
    if (rest.IsSequence()) {
      if (rest.size() == 0) fail(rest, "rest of " + what + " is an empty list of joint values");
      actor.rest.clear();
      if (robot) {
        const auto movable = movableJoints(*robot);
        std::string list;
        for (const UrdfJoint* j : movable) list += (list.empty() ? "" : ", ") + j->name;
        if (rest.size() != movable.size())
          fail(rest, "rest of " + what + " gives " + std::to_string(rest.size()) +
                         " joint values, but its robot (" + actor.urdf.filename().string() +
                         ") has " + std::to_string(movable.size()) + " movable joint" +
                         (movable.size() == 1 ? "" : "s") + (list.empty() ? "" : ": " + list));
        for (size_t i = 0; i < movable.size(); ++i) {
          const UrdfJoint& j = *movable[i];
          const bool prismatic = j.type == planner::JointType::kPrismatic;
          const double value =
              prismatic ? readLength(rest[i], "rest value of prismatic joint '" + j.name + "'")
                        : readAngle(rest[i], "rest angle of joint '" + j.name + "'");
          if (value < j.lower - kJointLimitSlack || value > j.upper + kJointLimitSlack)
            fail(rest[i],
                 "rest value of joint '" + j.name + "' is " +
                     (prismatic ? formatNumber(value) + " m"
                                : formatNumber(value / kDegree) + " deg") +
                     ", outside its limits [" +
                     (prismatic ? formatNumber(j.lower) + ", " + formatNumber(j.upper) + "] m"
                                : formatNumber(j.lower / kDegree) + ", " +
                                      formatNumber(j.upper / kDegree) + "] deg"));
          actor.rest_joints_rad.push_back(value);
        }
      } else {
        // Humans: the 7 arm DOFs of the rig (shoulder 3, elbow 2, wrist 2) per listed arm.
        const auto rig = rigs_.find(entry.name);
        std::vector<const RigDof*> dofs;
        size_t per_arm = 7;
        if (rig != rigs_.end()) {
          for (const std::string& side : actor.arms) {
            const auto arm = rig->second.armDofs(side);
            per_arm = arm.size();
            dofs.insert(dofs.end(), arm.begin(), arm.end());
          }
        }
        const size_t expected = rig != rigs_.end() ? dofs.size() : per_arm * actor.arms.size();
        if (rest.size() != expected)
          fail(rest, "rest of " + what + " gives " + std::to_string(rest.size()) +
                         " joint angles, but its " + std::to_string(actor.arms.size()) +
                         (actor.arms.size() == 1 ? " arm has " : " arms have ") +
                         std::to_string(expected) +
                         " (per arm: shoulder flexion, abduction, rotation, elbow flexion, "
                         "supination, wrist flexion, radial deviation)");
        for (size_t i = 0; i < expected; ++i) {
          const double value = readAngle(rest[i], "rest joint angle of " + what);
          if (!dofs.empty() && (value < dofs[i]->min_rad - kJointLimitSlack ||
                                value > dofs[i]->max_rad + kJointLimitSlack))
            fail(rest[i], "rest angle " + std::to_string(i + 1) + " of " + what + " (" +
                              dofs[i]->name + ") is " + formatNumber(value / kDegree) +
                              " deg, outside the rig's limits [" +
                              formatNumber(dofs[i]->min_rad / kDegree) + ", " +
                              formatNumber(dofs[i]->max_rad / kDegree) + "] deg");
          actor.rest_joints_rad.push_back(value);
        }
      }
    } else {
      const std::string name = readString(rest, "rest of " + what);
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
        fail(rest, "unknown rest configuration '" + name + "' for " + what +
                       didYouMean(name, names) + "; " + (human ? "a human" : "this robot") +
                       " has " + list + ", or give the joint values as a list");
      }
      actor.rest = name;
    }
  }
  if (robot && configurations.count(actor.rest))
    actor.rest_named_joints = configurations.at(actor.rest);
}

}  // namespace intent::app::script
