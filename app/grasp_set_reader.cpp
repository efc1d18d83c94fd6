#include "app/grasp_set_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/did_you_mean.hpp"
#include "app/yaml_document.hpp"

namespace intent::app {

namespace {

// Why kGraspQuaternionNormTolerance = 1e-4: a quaternion whose components are rounded to 4
// decimals (hand-written files) has each component within 5e-5 of a unit quaternion, so its
// norm is within 1e-4 of 1; generated files write 9 decimals (norm within 2e-9). The reader
// normalises what it accepts, so the tolerance costs no accuracy: it only tells a rounded unit
// quaternion from one that is not meant to be unit (a typo, an axis-angle or Euler triple).
// Why kGraspFingerLimitSlack = 1e-4: finger values are written with 4 decimals (within 5e-5 of
// the generator's value) against limits that are whole degrees.
constexpr double kMaxGraspDistanceM = 10.0;  // |position component|: catches millimetres

const char* const kClassNames[] = {"one_arm", "two_arm", "three_arm"};

std::string joined(const std::vector<std::string>& words) {
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  return list;
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

class Reader {
 public:
  Reader(const YamlDocument& doc, const GraspEffectorCatalogue& scene) : doc_(doc), scene_(scene) {}

  GraspSetReading read() {
    const YamlMap top(doc_, doc_.root(), "the grasp set", {"object", "counts", "grasps"},
                      {"asset", "frame", "poses", "rule", "scale"});
    GraspSetReading reading;
    reading.set.object = doc_.readString(top.get("object"), "object");
    for (const char* text : {"asset", "frame", "poses", "rule"})
      if (top.has(text)) doc_.readString(top.get(text), text);
    if (top.has("scale")) {
      const double scale = doc_.readNumber(top.get("scale"), "scale");
      if (!(scale > 0))
        doc_.fail(top.get("scale"),
                  "scale must be positive (the uniform object scale the "
                  "poses were made for)");
      reading.set.made_for_scale = scale;
    }
    const YAML::Node grasps = top.get("grasps");
    if (!grasps.IsSequence() || grasps.size() == 0)
      doc_.fail(grasps, "'grasps' must be a non-empty list of grasps");
    int counts[4] = {0, 0, 0, 0};  // total, one, two, three
    for (size_t i = 0; i < grasps.size(); ++i) {
      reading.set.grasps.push_back(readGrasp(grasps[i], static_cast<int>(i)));
      ++counts[0];
      ++counts[static_cast<int>(reading.set.grasps.back().grasp_class)];
    }
    checkCounts(top.get("counts"), counts);
    usability(grasps, reading);
    return reading;
  }

 private:
  planner::Grasp readGrasp(const YAML::Node& node, int index) {
    const YamlMap f(doc_, node, "grasp " + std::to_string(index),
                    {"id", "class", "family", "effectors"});
    planner::Grasp grasp;
    const long id = doc_.readInteger(f.get("id"), "id");
    if (id != index)
      doc_.fail(f.get("id"), "grasp ids count 0, 1, 2, ... in file order: this is grasp " +
                                 std::to_string(index) + ", its id is " + std::to_string(id));
    grasp.id = index;
    const std::string what = "grasp " + std::to_string(index);
    const std::string class_name = doc_.readString(f.get("class"), "class of " + what);
    const std::vector<std::string> classes(std::begin(kClassNames), std::end(kClassNames));
    const auto at = std::find(classes.begin(), classes.end(), class_name);
    if (at == classes.end())
      doc_.fail(f.get("class"), "unknown class '" + class_name + "'" +
                                    didYouMean(class_name, classes) + "; a class is " +
                                    joined(classes));
    const int arms = static_cast<int>(at - classes.begin()) + 1;
    grasp.grasp_class = static_cast<planner::GraspClass>(arms);
    grasp.family = doc_.readString(f.get("family"), "family of " + what);
    if (grasp.family.empty()) doc_.fail(f.get("family"), "family of " + what + " is empty");
    const YAML::Node effectors = f.get("effectors");
    if (!effectors.IsSequence() || effectors.size() == 0)
      doc_.fail(effectors, "effectors of " + what + " must be a non-empty list");
    if (static_cast<int>(effectors.size()) != arms)
      doc_.fail(effectors, what + " is " + class_name + " (" + std::to_string(arms) +
                               (arms == 1 ? " effector" : " effectors") + ") but lists " +
                               std::to_string(effectors.size()));
    for (const YAML::Node& e : effectors) {
      planner::GraspEffector effector = readEffector(e, what);
      for (const auto& other : grasp.effectors)
        if (other.effector == effector.effector)
          doc_.fail(e, what + " uses " + effector.effector +
                           " twice; a grasp uses each "
                           "effector at most once");
      grasp.effectors.push_back(std::move(effector));
    }
    return grasp;
  }

  planner::GraspEffector readEffector(const YAML::Node& node, const std::string& grasp) {
    const YamlMap f(doc_, node, "an effector of " + grasp,
                    {"effector", "position", "orientation_wxyz", "posture", "fingers"});
    planner::GraspEffector effector;
    const YAML::Node name = f.get("effector");
    effector.effector = doc_.readString(name, "effector of " + grasp);
    const auto& known = graspEffectorNames();
    if (std::find(known.begin(), known.end(), effector.effector) == known.end())
      doc_.fail(name, "unknown effector '" + effector.effector + "'" +
                          didYouMean(effector.effector, known) + "; effectors are " +
                          joined(known));
    const std::string what = effector.effector + " of " + grasp;

    const YAML::Node position = f.get("position");
    const Eigen::Vector3d p = doc_.readVector3(position, "position of " + what);
    for (int i = 0; i < 3; ++i)
      if (std::abs(p[i]) > kMaxGraspDistanceM)
        doc_.fail(position[i], "position of " + what + " is " + number(p[i]) +
                                   " m from the object's origin; grasp positions are metres");
    const YAML::Node orientation = f.get("orientation_wxyz");
    const auto q = doc_.readNumbers(orientation, 4, "orientation_wxyz of " + what);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(norm - 1.0) > kGraspQuaternionNormTolerance)
      doc_.fail(orientation, "orientation_wxyz of " + what +
                                 " is not a unit quaternion: its "
                                 "norm is " +
                                 number(norm) + " (at most " +
                                 number(kGraspQuaternionNormTolerance) + " from 1)");
    if (q[0] < -kGraspQuaternionNormTolerance)
      doc_.fail(orientation[0], "orientation_wxyz of " + what +
                                    " has w < 0; the files write w >= 0 (negate all four)");
    effector.object_from_effector = Eigen::Isometry3d::Identity();
    effector.object_from_effector.linear() =
        Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    effector.object_from_effector.translation() = p;

    const auto arms_it = scene_.arms.find(effector.effector);
    const std::vector<EffectorArm> none;
    const std::vector<EffectorArm>& arms = arms_it == scene_.arms.end() ? none : arms_it->second;
    const YAML::Node posture = f.get("posture");
    effector.posture = doc_.readString(posture, "posture of " + what);
    if (effector.posture.empty()) doc_.fail(posture, "posture of " + what + " is empty");
    for (const EffectorArm& arm : arms)
      if (!arm.postures.empty() && std::find(arm.postures.begin(), arm.postures.end(),
                                             effector.posture) == arm.postures.end())
        doc_.fail(posture, "unknown posture '" + effector.posture + "' for " + arm.description +
                               didYouMean(effector.posture, arm.postures) + "; " + arm.source +
                               " has " + joined(arm.postures));
    effector.fingers = readFingers(f.get("fingers"), what, arms);
    return effector;
  }

  std::map<std::string, double> readFingers(const YAML::Node& node, const std::string& what,
                                            const std::vector<EffectorArm>& arms) {
    std::map<std::string, double> fingers;
    if (!node.IsMap()) doc_.fail(node, "fingers of " + what + " must map finger keys to radians");
    // Keys to hold it to: every arm of the scene that ends in this effector. Without one the
    // grasp cannot be used here and there is nothing to check its fingers against.
    std::vector<const EffectorArm*> checks;
    for (const EffectorArm& arm : arms) checks.push_back(&arm);
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = doc_.readString(it->first, "a finger key of " + what);
      if (fingers.count(key)) doc_.fail(it->first, "duplicate finger key '" + key + "'");
      const double value = doc_.readNumber(it->second, key + " of " + what);
      for (const EffectorArm* arm : checks) {
        const auto at = std::find(arm->finger_keys.begin(), arm->finger_keys.end(), key);
        if (at == arm->finger_keys.end())
          doc_.fail(it->first, "finger key '" + key + "' of " + what + " is not a finger DOF of " +
                                   arm->description + didYouMean(key, arm->finger_keys) + " (" +
                                   arm->source + " has " +
                                   (arm->finger_keys.empty() ? std::string("none")
                                                             : joined(arm->finger_keys)) +
                                   ")");
        const size_t k = static_cast<size_t>(at - arm->finger_keys.begin());
        if (value < arm->finger_min[k] - kGraspFingerLimitSlack ||
            value > arm->finger_max[k] + kGraspFingerLimitSlack)
          doc_.fail(it->second, key + " of " + what + " is " + number(value) +
                                    ", outside its limits [" + number(arm->finger_min[k]) + ", " +
                                    number(arm->finger_max[k]) + "] (" + arm->source + ")");
      }
      fingers[key] = value;
    }
    for (const EffectorArm* arm : checks)
      for (const std::string& key : arm->finger_keys)
        if (!fingers.count(key))
          doc_.fail(node, "fingers of " + what + " lack '" + key + "': " + arm->description +
                              " has " + std::to_string(arm->finger_keys.size()) + " finger DOFs (" +
                              arm->source + "), give every one");
    return fingers;
  }

  void checkCounts(const YAML::Node& node, const int actual[4]) {
    const YamlMap f(doc_, node, "counts", {"total", "one_arm", "two_arm", "three_arm"});
    const char* keys[] = {"total", "one_arm", "two_arm", "three_arm"};
    for (int i = 0; i < 4; ++i) {
      const long stated = doc_.readInteger(f.get(keys[i]), std::string("counts.") + keys[i]);
      if (stated != actual[i])
        doc_.fail(f.get(keys[i]), std::string("counts.") + keys[i] + " is " +
                                      std::to_string(stated) + " but the file has " +
                                      std::to_string(actual[i]) +
                                      (i == 0 ? " grasps" : " grasps of that class"));
    }
  }

  // Which grasps this scene's arms can perform; none (while there are arms) is an error.
  void usability(const YAML::Node& grasps, GraspSetReading& reading) {
    std::map<std::string, int> missing;  // effector -> grasps that need it and lack an arm
    YAML::Node first_missing;
    bool found_missing = false;
    for (const planner::Grasp& grasp : reading.set.grasps) {
      bool usable = true;
      for (size_t e = 0; e < grasp.effectors.size(); ++e) {
        const std::string& name = grasp.effectors[e].effector;
        const auto it = scene_.arms.find(name);
        if (it != scene_.arms.end() && !it->second.empty()) continue;
        if (usable) ++missing[name];
        if (usable && !found_missing) {
          const YAML::Node effector = grasps[grasp.id]["effectors"][e];
          first_missing = effector["effector"];
          found_missing = true;
        }
        usable = false;
      }
      if (usable) reading.usable.push_back(grasp.id);
    }
    const size_t total = reading.set.grasps.size();
    if (scene_.arms.empty()) {
      reading.warnings.push_back({doc_.locate(grasps),
                                  "no actor of the scene has an arm: none "
                                  "of the " +
                                      std::to_string(total) + " grasps can be used"});
      return;
    }
    std::vector<std::string> offered;
    for (const auto& [name, arms] : scene_.arms)
      if (!arms.empty()) offered.push_back(name);
    if (reading.usable.empty())
      doc_.fail(first_missing, "none of the " + std::to_string(total) +
                                   " grasps can be used here: each needs an effector the scene "
                                   "has no arm for (this one needs " +
                                   first_missing.Scalar() + "; the scene's arms end in " +
                                   joined(offered) +
                                   "; human arms end in left_hand/right_hand, robots in "
                                   "gripper)");
    for (const auto& [name, count] : missing)
      reading.warnings.push_back(
          {doc_.locate(grasps), std::to_string(count) + " of the " + std::to_string(total) +
                                    " grasps need " + name +
                                    ", which no arm of the scene ends in; they are left out"});
  }

  const YamlDocument& doc_;
  const GraspEffectorCatalogue& scene_;
};

}  // namespace

const std::vector<std::string>& graspEffectorNames() {
  static const std::vector<std::string> names = {"left_hand", "right_hand", "gripper"};
  return names;
}

const std::vector<std::string>& standardHandPostureKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"thumbMetacarpal", "thumbProximal", "thumbDistal"};
    for (const char* finger : {"index", "middle", "ring", "little"})
      for (const char* joint : {"Proximal", "Spread", "Intermediate", "Distal"})
        k.push_back(std::string(finger) + joint);
    return k;
  }();
  return keys;
}

std::vector<const UrdfJoint*> robotFingerJoints(const UrdfRobot& robot) {
  std::vector<const UrdfJoint*> fingers;
  const bool has_tool = std::any_of(robot.links.begin(), robot.links.end(),
                                    [](const UrdfLink& l) { return l.name == "tool"; });
  if (!has_tool) return fingers;
  // The joints on the chain from `tool` up to the root are the arm's.
  std::vector<std::string> arm;
  std::string at = "tool";
  for (size_t guard = 0; guard <= robot.joints.size(); ++guard) {
    const auto parent = std::find_if(robot.joints.begin(), robot.joints.end(),
                                     [&](const UrdfJoint& j) { return j.child == at; });
    if (parent == robot.joints.end()) break;
    arm.push_back(parent->name);
    at = parent->parent;
  }
  for (const UrdfJoint& j : robot.joints)
    if (j.type != planner::JointType::kFixed &&
        std::find(arm.begin(), arm.end(), j.name) == arm.end())
      fingers.push_back(&j);
  return fingers;
}

EffectorArm humanHandArm(const std::string& actor, const std::string& side, const RigFile* rig) {
  EffectorArm arm;
  arm.description = "the " + side + " arm of actor '" + actor + "'";
  if (rig) {
    arm.source = std::filesystem::path(rig->file).filename().string();
    arm.finger_keys = rig->postureKeys(side);
    for (const std::string& key : arm.finger_keys) {
      const RigDof* dof = rig->findPostureDof(side, key);
      arm.finger_min.push_back(dof->min_rad);
      arm.finger_max.push_back(dof->max_rad);
    }
    arm.postures = rig->postureNames();
  } else {
    arm.source = "a humanoid hand without a rig file";
    arm.finger_keys = standardHandPostureKeys();
    arm.finger_min.assign(arm.finger_keys.size(), -std::numeric_limits<double>::infinity());
    arm.finger_max.assign(arm.finger_keys.size(), std::numeric_limits<double>::infinity());
  }
  return arm;
}

EffectorArm robotGripperArm(const std::string& actor, const UrdfRobot& robot) {
  EffectorArm arm;
  arm.description = "the gripper of robot '" + actor + "'";
  arm.source = std::filesystem::path(robot.file).filename().string();
  for (const UrdfJoint* j : robotFingerJoints(robot)) {
    arm.finger_keys.push_back(j->name);
    arm.finger_min.push_back(j->lower);
    arm.finger_max.push_back(j->upper);
  }
  return arm;
}

GraspSetReading parseGraspSet(std::string_view text, const std::string& file,
                              const GraspEffectorCatalogue& scene) {
  const YamlDocument doc(file, text);
  return Reader(doc, scene).read();
}

GraspSetReading readGraspSet(const std::filesystem::path& path,
                             const GraspEffectorCatalogue& scene) {
  return parseGraspSet(readTextFile(path.string()), path.string(), scene);
}

}  // namespace intent::app
