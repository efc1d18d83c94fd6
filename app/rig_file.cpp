#include "app/rig_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "app/did_you_mean.hpp"
#include "app/yaml_document.hpp"

namespace intent::app {

namespace fs = std::filesystem;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// Unit vectors are written with 6 decimals: each component is within 5e-7 of the true value,
// so the norm is within 1e-6 of 1. 1e-4 accepts any honestly rounded axis and still refuses
// a vector that is not meant to be unit (a typo changes the norm by far more).
constexpr double kUnitTolerance = 1e-4;
// Posture values are written with 4 decimals (within 5e-5 rad of the generator's value) and
// the limits are whole degrees: a value may exceed its limit by that rounding, no more.
constexpr double kLimitSlackRad = 1e-4;

Eigen::Vector3d readUnit(const YamlDocument& doc, const YAML::Node& node, const std::string& what) {
  const Eigen::Vector3d v = doc.readVector3(node, what);
  if (std::abs(v.norm() - 1.0) > kUnitTolerance)
    doc.fail(node, what + " must be a unit vector; its length is " + std::to_string(v.norm()));
  return v.normalized();
}

RigCapsule readOneCapsule(const YamlDocument& doc, const YAML::Node& node,
                          const std::string& what) {
  const YamlMap capsule(doc, node, "the capsule of " + what, {"a", "b", "radius"});
  RigCapsule c;
  c.a = doc.readVector3(capsule.get("a"), "capsule end a of " + what);
  c.b = doc.readVector3(capsule.get("b"), "capsule end b of " + what);
  c.radius_m = doc.readNumber(capsule.get("radius"), "capsule radius of " + what);
  if (c.radius_m <= 0)
    doc.fail(capsule.get("radius"), "capsule radius of " + what + " must be positive (metres)");
  return c;
}

// collision: {capsule: {...}} and, for hand bones, also capsules: [{...}, ...], the hand's own
// shape (several for the palm); `skin: true` where the planner collides the bone as its own
// skin triangles (the head, which the capsule fits too loosely for worn glasses).
RigCapsule readCapsule(const YamlDocument& doc, const YAML::Node& node, const std::string& what,
                       std::vector<RigCapsule>& parts, bool& skin) {
  const YamlMap collision(doc, node, "the collision of " + what, {"capsule"}, {"capsules", "skin"});
  if (collision.has("skin")) {
    const YAML::Node flag = collision.get("skin");
    if (!flag.IsScalar() || (flag.Scalar() != "true" && flag.Scalar() != "false"))
      doc.fail(flag, "skin of the collision of " + what + " must be true or false");
    skin = flag.Scalar() == "true";
  }
  if (collision.has("capsules")) {
    const YAML::Node list = collision.get("capsules");
    if (!list.IsSequence() || list.size() == 0)
      doc.fail(list, "capsules of " + what + " must be a non-empty list of capsules");
    for (const auto& c : list) parts.push_back(readOneCapsule(doc, c, what));
  }
  return readOneCapsule(doc, collision.get("capsule"), what);
}

RigDof readDof(const YamlDocument& doc, const YAML::Node& node, const std::string& bone) {
  const YamlMap f(doc, node, "a DOF of bone '" + bone + "'", {"name", "axis", "min_deg", "max_deg"},
                  {"posture_key"});
  RigDof dof;
  dof.where = doc.locate(node);
  dof.name = doc.readString(f.get("name"), "DOF name");
  const std::string what = "DOF '" + dof.name + "' of bone '" + bone + "'";
  dof.axis = readUnit(doc, f.get("axis"), "the axis of " + what);
  const double min_deg = doc.readNumber(f.get("min_deg"), "min_deg of " + what);
  const double max_deg = doc.readNumber(f.get("max_deg"), "max_deg of " + what);
  if (min_deg > max_deg)
    doc.fail(f.get("max_deg"), "max_deg of " + what + " (" + std::to_string(max_deg) +
                                   ") is below its min_deg (" + std::to_string(min_deg) + ")");
  if (min_deg < -360 || max_deg > 360)
    doc.fail(f.get(min_deg < -360 ? "min_deg" : "max_deg"),
             "the limits of " + what + " must lie within [-360, 360] degrees");
  dof.min_rad = min_deg * kDegree;
  dof.max_rad = max_deg * kDegree;
  if (f.has("posture_key")) {
    dof.posture_key = doc.readString(f.get("posture_key"), "posture_key of " + what);
    if (dof.posture_key.empty())
      doc.fail(f.get("posture_key"), "posture_key of " + what + " is empty");
  }
  return dof;
}

std::vector<std::string> boneNames(const RigFile& rig) {
  std::vector<std::string> names;
  for (const RigBone& b : rig.bones) names.push_back(b.name);
  return names;
}

void readBones(const YamlDocument& doc, const YAML::Node& list, RigFile& rig) {
  if (!list.IsSequence() || list.size() == 0)
    doc.fail(list, "'bones' must be a non-empty list of bones");
  for (const YAML::Node& node : list) {
    const YamlMap f(doc, node, "a bone", {"name", "parent", "head", "tail", "dofs"}, {"collision"});
    RigBone bone;
    bone.where = doc.locate(node);
    bone.name = doc.readString(f.get("name"), "bone name");
    if (bone.name.empty()) doc.fail(f.get("name"), "bone name is empty");
    if (rig.boneIndex(bone.name) >= 0)
      doc.fail(f.get("name"), "duplicate bone '" + bone.name + "' (first at line " +
                                  std::to_string(rig.findBone(bone.name)->where.line) + ")");
    const std::string what = "bone '" + bone.name + "'";
    // `parent: null` marks the root.
    const YAML::Node parent = f.get("parent");
    if (!parent.IsNull()) {
      const std::string parent_name = doc.readString(parent, "parent of " + what);
      bone.parent = parent_name;
      bone.parent_index = rig.boneIndex(parent_name);
      if (bone.parent_index < 0)
        doc.fail(parent, "the parent '" + parent_name + "' of " + what +
                             " is not a bone listed before it" +
                             didYouMean(parent_name, boneNames(rig)));
    } else if (!rig.bones.empty()) {
      doc.fail(parent, what + " has no parent, but '" + rig.bones.front().name +
                           "' is already the root; a rig has one root");
    }
    bone.head = doc.readVector3(f.get("head"), "head of " + what);
    bone.tail = doc.readVector3(f.get("tail"), "tail of " + what);
    const YAML::Node dofs = f.get("dofs");
    if (!dofs.IsSequence()) doc.fail(dofs, "dofs of " + what + " must be a list ([] for none)");
    for (const YAML::Node& d : dofs) {
      RigDof dof = readDof(doc, d, bone.name);
      for (const RigDof& other : bone.dofs)
        if (other.name == dof.name)
          doc.fail(d, "bone '" + bone.name + "' has two DOFs named '" + dof.name + "'");
      bone.dofs.push_back(std::move(dof));
    }
    if (f.has("collision"))
      bone.collision =
          readCapsule(doc, f.get("collision"), what, bone.collision_parts, bone.collision_skin);
    rig.bones.push_back(std::move(bone));
  }
}

// Every posture gives exactly the hand's posture keys, each within the DOF's limits.
void readPostures(const YamlDocument& doc, const YAML::Node& map, RigFile& rig) {
  if (!map.IsMap()) doc.fail(map, "'postures' must map posture names to finger values");
  const std::string side = rig.findHand("left") ? "left" : "right";
  const std::vector<std::string> keys = rig.postureKeys(side);
  for (auto it = map.begin(); it != map.end(); ++it) {
    RigPosture posture;
    posture.name = doc.readString(it->first, "posture name");
    posture.where = doc.locate(it->first);
    if (rig.findPosture(posture.name))
      doc.fail(it->first, "duplicate posture '" + posture.name + "'");
    const std::string what = "posture '" + posture.name + "'";
    const YamlMap values(doc, it->second, what, keys);
    for (const std::string& key : keys) {
      const YAML::Node value = values.get(key);
      const double q = doc.readNumber(value, key + " of " + what);
      const RigDof* dof = rig.findPostureDof(side, key);
      if (q < dof->min_rad - kLimitSlackRad || q > dof->max_rad + kLimitSlackRad)
        doc.fail(value, key + " of " + what + " is " + std::to_string(q) +
                            " rad, outside the DOF's limits [" +
                            std::to_string(dof->min_rad / kDegree) + ", " +
                            std::to_string(dof->max_rad / kDegree) + "] degrees");
      posture.values[key] = q;
    }
    rig.postures.push_back(std::move(posture));
  }
}

void readHands(const YamlDocument& doc, const YAML::Node& node, RigFile& rig) {
  const YamlMap sides(doc, node, "'hands'", {}, {"left", "right"});
  if (sides.keys().empty()) doc.fail(node, "'hands' must give the left and/or the right hand");
  for (const std::string& side : sides.keys()) {
    const std::string what = "the " + side + " hand";
    const YamlMap f(
        doc, sides.get(side), what,
        {"bone", "palm_point", "palm_normal", "finger_dir", "pinch_point", "pinch_gap_m"});
    RigHand hand;
    hand.side = side;
    hand.where = doc.locate(sides.get(side));
    hand.bone = doc.readString(f.get("bone"), "bone of " + what);
    if (!rig.findBone(hand.bone))
      doc.fail(f.get("bone"),
               "no bone '" + hand.bone + "' for " + what + didYouMean(hand.bone, boneNames(rig)));
    hand.palm_point = doc.readVector3(f.get("palm_point"), "palm_point of " + what);
    hand.palm_normal = readUnit(doc, f.get("palm_normal"), "palm_normal of " + what);
    hand.finger_dir = readUnit(doc, f.get("finger_dir"), "finger_dir of " + what);
    hand.pinch_point = doc.readVector3(f.get("pinch_point"), "pinch_point of " + what);
    hand.pinch_gap_m = doc.readNumber(f.get("pinch_gap_m"), "pinch_gap_m of " + what);
    rig.hands.push_back(std::move(hand));
  }
  // Both hands must offer the same side-less keys, or a posture cannot apply to either.
  if (rig.hands.size() == 2 && rig.postureKeys("left") != rig.postureKeys("right"))
    doc.fail(node, "the left and right hands' DOFs have different posture_keys");
}

void readSites(const YamlDocument& doc, const YAML::Node& map, RigFile& rig) {
  if (!map.IsMap()) doc.fail(map, "'sites' must map site names to {bone, offset}");
  for (auto it = map.begin(); it != map.end(); ++it) {
    RigSite site;
    site.name = doc.readString(it->first, "site name");
    site.where = doc.locate(it->first);
    if (rig.findSite(site.name)) doc.fail(it->first, "duplicate site '" + site.name + "'");
    const std::string what = "site '" + site.name + "'";
    const YamlMap f(doc, it->second, what, {"bone", "offset"});
    site.bone = doc.readString(f.get("bone"), "bone of " + what);
    if (!rig.findBone(site.bone))
      doc.fail(f.get("bone"),
               "no bone '" + site.bone + "' for " + what + didYouMean(site.bone, boneNames(rig)));
    site.offset_m = doc.readVector3(f.get("offset"), "offset of " + what);
    rig.sites.push_back(std::move(site));
  }
}

}  // namespace

const RigBone* RigFile::findBone(std::string_view name) const {
  const int i = boneIndex(name);
  return i < 0 ? nullptr : &bones[i];
}

int RigFile::boneIndex(std::string_view name) const {
  for (size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

const RigPosture* RigFile::findPosture(std::string_view name) const {
  for (const RigPosture& p : postures)
    if (p.name == name) return &p;
  return nullptr;
}

const RigHand* RigFile::findHand(std::string_view side) const {
  for (const RigHand& h : hands)
    if (h.side == side) return &h;
  return nullptr;
}

const RigSite* RigFile::findSite(std::string_view name) const {
  for (const RigSite& s : sites)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> RigFile::postureNames() const {
  std::vector<std::string> names;
  for (const RigPosture& p : postures) names.push_back(p.name);
  return names;
}

bool RigFile::isUnder(std::string_view name, std::string_view ancestor) const {
  for (int i = boneIndex(name); i >= 0; i = bones[i].parent_index)
    if (bones[i].name == ancestor) return true;
  return false;
}

std::vector<std::string> RigFile::postureKeys(std::string_view side) const {
  std::vector<std::string> keys;
  const RigHand* hand = findHand(side);
  if (!hand) return keys;
  for (const RigBone& bone : bones) {
    if (bone.name == hand->bone || !isUnder(bone.name, hand->bone)) continue;
    for (const RigDof& dof : bone.dofs)
      if (!dof.posture_key.empty() &&
          std::find(keys.begin(), keys.end(), dof.posture_key) == keys.end())
        keys.push_back(dof.posture_key);
  }
  return keys;
}

const RigDof* RigFile::findPostureDof(std::string_view side, std::string_view posture_key) const {
  const RigHand* hand = findHand(side);
  if (!hand) return nullptr;
  for (const RigBone& bone : bones) {
    if (bone.name == hand->bone || !isUnder(bone.name, hand->bone)) continue;
    for (const RigDof& dof : bone.dofs)
      if (dof.posture_key == posture_key) return &dof;
  }
  return nullptr;
}

std::vector<const RigDof*> RigFile::armDofs(std::string_view side) const {
  std::vector<const RigDof*> dofs;
  for (const char* part : {"UpperArm", "LowerArm", "Hand"}) {
    const RigBone* bone = findBone(std::string(side) + part);
    if (!bone) continue;
    for (const RigDof& dof : bone->dofs) dofs.push_back(&dof);
  }
  return dofs;
}

RigFile parseRigFile(std::string_view text, const std::string& file, const fs::path& folder) {
  const YamlDocument doc(file, text);
  const YamlMap top(doc, doc.root(), "the rig file", {"model", "stature_m", "bones"},
                    {"frame", "rest_pose", "dof_order", "chair", "postures", "hands", "sites"});
  RigFile rig;
  rig.file = file;
  const std::string model = doc.readString(top.get("model"), "model");
  if (model.empty()) doc.fail(top.get("model"), "model is empty");
  rig.model = fs::absolute(folder / model).lexically_normal();
  for (const auto& [key, field] :
       {std::pair{"frame", &rig.frame}, std::pair{"rest_pose", &rig.rest_pose},
        std::pair{"dof_order", &rig.dof_order}})
    if (top.has(key)) *field = doc.readString(top.get(key), key);
  rig.stature_m = doc.readNumber(top.get("stature_m"), "stature_m");
  if (rig.stature_m <= 0 || rig.stature_m > 3)
    doc.fail(top.get("stature_m"), "stature_m is a standing height in metres, in (0, 3]");
  if (top.has("chair")) {
    const YamlMap f(doc, top.get("chair"), "the chair", {"asset", "swivel_axis", "seat_height_m"});
    RigChair chair;
    chair.asset =
        fs::absolute(folder / doc.readString(f.get("asset"), "chair asset")).lexically_normal();
    chair.swivel_axis = readUnit(doc, f.get("swivel_axis"), "swivel_axis of the chair");
    chair.seat_height_m = doc.readNumber(f.get("seat_height_m"), "seat_height_m of the chair");
    if (chair.seat_height_m < 0)
      doc.fail(f.get("seat_height_m"), "seat_height_m of the chair must not be negative");
    rig.chair = chair;
  }
  readBones(doc, top.get("bones"), rig);
  // Hands before postures: a posture's keys are the hand DOFs' posture_keys.
  if (top.has("hands")) readHands(doc, top.get("hands"), rig);
  if (top.has("postures")) {
    if (rig.hands.empty())
      doc.fail(top.keyNode("postures"), "postures need 'hands' to say which bones they move");
    readPostures(doc, top.get("postures"), rig);
  }
  if (top.has("sites")) readSites(doc, top.get("sites"), rig);
  return rig;
}

RigFile readRigFile(const fs::path& path) {
  return parseRigFile(readTextFile(path.string()), path.string(), path.parent_path());
}

RigFile scaledRigFile(RigFile rig, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("scaledRigFile: the factor must be positive and finite");
  if (factor == 1.0) return rig;
  auto scaleCapsule = [factor](RigCapsule& c) {
    c.a *= factor;
    c.b *= factor;
    c.radius_m *= factor;
  };
  for (RigBone& bone : rig.bones) {
    bone.head *= factor;
    bone.tail *= factor;
    if (bone.collision) scaleCapsule(*bone.collision);
    for (RigCapsule& c : bone.collision_parts) scaleCapsule(c);
  }
  for (RigHand& hand : rig.hands) {
    hand.palm_point *= factor;
    hand.pinch_point *= factor;
    hand.pinch_gap_m *= factor;
  }
  for (RigSite& site : rig.sites) site.offset_m *= factor;
  if (rig.chair) rig.chair->seat_height_m *= factor;
  rig.stature_m *= factor;
  return rig;
}

std::optional<fs::path> rigFileFor(const fs::path& model) {
  fs::path rig = model;
  rig.replace_extension(".rig.yaml");
  std::error_code ec;
  if (fs::is_regular_file(rig, ec)) return rig;
  return std::nullopt;
}

}  // namespace intent::app
