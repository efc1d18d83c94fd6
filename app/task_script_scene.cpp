// The scene of a task script: props, objects (their grasp sets and placements), sites, the
// camera, and the model files they name (each checked before anything runs).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "app/did_you_mean.hpp"
#include "app/task_script_compiler.hpp"

namespace intent::app::script {

namespace fs = std::filesystem;

fs::path Compiler::readFile(const YAML::Node& node, const std::string& what, AssetKind kind) const {
  const std::string spelt = readString(node, what);
  if (trim(spelt).empty()) fail(node, what + " is empty");
  const fs::path shown = (folder_ / spelt).lexically_normal();
  const auto problem = validateAssetFile(shown, kind);
  if (problem) fail(node, what + " '" + shown.string() + "': " + *problem);
  return fs::absolute(shown).lexically_normal();
}

fs::path Compiler::readGraspFile(const YAML::Node& node, const std::string& what,
                                 ObjectSpec& object) {
  const std::string spelt = readString(node, what);
  if (trim(spelt).empty()) fail(node, what + " is empty");
  const fs::path shown = (folder_ / spelt).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(shown, ec))
    fail(node, what + " '" + shown.string() + "' does not exist");
  std::ifstream in(shown, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail(node, what + " '" + shown.string() + "' cannot be read");
  if (trim(text.str()).empty()) fail(node, what + " '" + shown.string() + "' is empty");
  // The grasp set's own errors (syntax, schema, fit to this scene's arms) point into it.
  GraspSetReading reading = parseGraspSet(text.str(), shown.string(), effectorCatalogue());
  object.grasp_set = std::move(reading.set);
  object.usable_grasps = std::move(reading.usable);
  for (GraspSetWarning& w : reading.warnings)
    shot_.warnings.push_back({std::move(w.where), "object '" + object.name + "': " + w.message});
  return fs::absolute(shown).lexically_normal();
}

// --- collections ------------------------------------------------------------------------------

std::vector<Entry> Compiler::readCollection(const YAML::Node& node, const std::string& key) const {
  std::vector<Entry> entries;
  if (!node.IsDefined() || node.IsNull()) return entries;
  const std::string singular = key.substr(0, key.size() - 1);
  if (node.IsSequence()) {
    for (const auto& item : node) {
      if (!item.IsMap()) fail(item, "each of '" + key + "' must be a map with a 'name'");
      YAML::Node name_node(YAML::NodeType::Undefined);
      for (auto it = item.begin(); it != item.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == "name") name_node = it->second;
      if (!name_node.IsDefined()) fail(item, "this " + singular + " has no 'name'");
      entries.push_back({readName(*this, name_node, singular + " name"), name_node, item});
    }
  } else if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = readName(*this, it->first, singular + " name");
      entries.push_back({name, it->first, it->second});
    }
  } else {
    fail(node,
         "'" + key + "' must be a list of " + key + " (or a map from name to " + singular + ")");
  }
  return entries;
}

void Compiler::registerNames(const std::vector<Entry>& entries, NameKind kind) {
  size_t index = 0;
  for (const Entry& entry : entries) names_.add(*this, entry.name, entry.name_node, kind, index++);
}

// In the map form (`props: {table: {...}}`) a `name` key inside the entry must agree.
void Compiler::checkEntryName(const Fields& fields, const Entry& entry) const {
  if (!fields.has("name")) return;
  const YAML::Node name = fields.get("name");
  if (!name.IsScalar() || name.Scalar() != entry.name)
    fail(name, "this entry is named '" + entry.name + "' by its key; a 'name' inside must match");
}

void Compiler::compileProp(const Entry& entry) {
  const std::string what = "prop '" + entry.name + "'";
  const Fields f(*this, entry.body, what,
                 {"name", "asset", "position", "rpy", "yaw", "top", "scale", "units"});
  checkEntryName(f, entry);
  PropSpec prop;
  prop.name = entry.name;
  prop.where = locate(entry.body);
  prop.asset = readFile(f.require("asset"), "asset of " + what, AssetKind::kModel);
  prop.scale = readScale(f, what, nullptr);
  reportSize(what, prop.asset, prop.scale, prop.where, prop.size_m, false, false);
  prop.world_from_prop = readPlacement(f, "position");
  if (f.has("top")) {
    const double top = readLength(f.get("top"), "top of " + what);
    if (top < 0) fail(f.get("top"), "top of " + what + " must not be negative");
    prop.top_height_m = top;
  }
  shot_.props.push_back(std::move(prop));
}

void Compiler::compileObject(const Entry& entry) {
  const std::string what = "object '" + entry.name + "'";
  const Fields f(*this, entry.body, what,
                 {"name", "asset", "grasps", "on", "position", "rpy", "yaw", "scale", "units"});
  checkEntryName(f, entry);
  ObjectSpec object;
  object.name = entry.name;
  object.where = locate(entry.body);
  object.asset = readFile(f.require("asset"), "asset of " + what, AssetKind::kModel);
  object.scale = readScale(f, what, "a grasp set must not be sheared").x();
  const auto facts = reportSize(what, object.asset, Eigen::Vector3d::Constant(object.scale),
                                object.where, object.size_m, true, false);
  const YAML::Node grasps_node = f.has("grasps") ? f.get("grasps") : YAML::Node();
  const std::string grasps_text =
      grasps_node.IsDefined() && grasps_node.IsScalar() ? trim(grasps_node.Scalar()) : "";
  std::string lower = grasps_text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "auto" && grasps_text != "auto")
    fail(grasps_node, "grasps of " + what + " is '" + grasps_text +
                          "'; a generated set is 'grasps: auto' (lower case), a file is named "
                          "with its extension (NAME.grasps.yaml)");
  if (!f.has("grasps") || grasps_text == "auto") {
    // Generated when the shot is loaded, for the scene's hands and grippers (app/auto_grasps).
    object.grasps_auto = true;
    object.grasps_unstated = !f.has("grasps");
    object.grasps_where = f.has("grasps") ? locate(grasps_node) : object.where;
    if (f.has("grasps"))
      if (const std::string problem = autoGraspProblem(); !problem.empty())
        fail(grasps_node, what + " has 'grasps: auto', but no grasp set can be generated here: " +
                              problem + "; give it a grasp file ('grasps: NAME.grasps.yaml')");
  } else {
    object.grasps = readGraspFile(f.get("grasps"), "grasps of " + what, object);
    // A set's poses are in the object frame of the scale it was made for (docs/grasp-sets.md).
    const double made_for = object.grasp_set.made_for_scale;
    if (std::abs(made_for - object.scale) > 1e-9 * object.scale)
      fail(f.keyNode(f.has("scale") ? "scale" : f.has("units") ? "units" : "grasps"),
           what + " is scaled by " + formatNumber(object.scale) + ", but its grasp set '" +
               f.get("grasps").Scalar() + "' was made for scale " + formatNumber(made_for) +
               ": its poses would miss the object; make the set for the scaled object, or "
               "declare 'scale: " + formatNumber(object.scale) +
               "' in it if its poses are already for that size");
  }

  if (f.has("on")) {
    for (const char* key : {"position", "rpy", "yaw"})
      if (f.has(key))
        fail(f.keyNode(key), what + " is placed 'on' a surface; '" + key +
                                 "' belongs inside 'on' (at, yaw) or replaces it");
    const Fields on(*this, f.get("on"), "'on' of " + what, {"surface", "at", "yaw"});
    const YAML::Node surface = on.require("surface");
    const NameInfo& prop =
        lookUp(readString(surface, "surface"), {NameKind::kProp}, "the surface", surface, 0);
    object.support = surface.Scalar();
    if (on.has("at")) {
      const auto xy = readNumbers(on.get("at"), 2, Quantity::kLength, "'at' of " + what,
                                  "[x, y] in metres on the surface");
      object.support_xy_m = {xy[0], xy[1]};
    }
    if (on.has("yaw")) object.support_yaw_rad = readAngle(on.get("yaw"), "yaw of " + what);
    PropSpec& support = shot_.props.at(prop.index);
    // Without a stated `top`, the surface is the top of the prop's model.
    if (!support.top_height_m) {
      const auto model = cachedModel(support.asset, support.scale);
      const auto facts = model ? modelFacts(*model) : std::nullopt;
      if (facts) support.top_height_m = facts->top_m;
    }
    const double top = support.top_height_m.value_or(0.0);
    object.support_height_known = support.top_height_m.has_value();
    Eigen::Isometry3d on_top = Eigen::Isometry3d::Identity();
    // The object's lowest point (after its scale) rests on the top: a model whose origin is
    // not at its bottom (most third-party models) neither sinks in nor floats.
    const double bottom = facts ? facts->bottom_m : 0.0;
    on_top.translation() =
        Eigen::Vector3d(object.support_xy_m.x(), object.support_xy_m.y(), top - bottom);
    on_top.linear() = rotationFromRpy(0, 0, object.support_yaw_rad);
    object.world_from_object = support.world_from_prop * on_top;
  } else if (f.has("position")) {
    object.world_from_object = readPlacement(f, "position");
  } else {
    fail(entry.body, what +
                         " needs a placement: 'on: {surface: PROP, at: [x, y]}' or "
                         "'position: [x, y, z]'");
  }
  shot_.objects.push_back(std::move(object));
}

void Compiler::compileSite(const Entry& entry) {
  const std::string what = "site '" + entry.name + "'";
  const Fields f(*this, entry.body, what,
                 {"name", "actor", "bone", "prop", "offset", "position", "rpy", "yaw"});
  checkEntryName(f, entry);
  SiteSpec site;
  site.name = entry.name;
  site.where = locate(entry.body);
  if (f.has("actor") && f.has("prop"))
    fail(f.keyNode("prop"), what + " is on an actor or on a prop, not both");
  if (f.has("bone") && !f.has("actor"))
    fail(f.keyNode("bone"), what + " names a bone but no 'actor' to find it on");
  const bool attached = f.has("actor") || f.has("prop");
  if (attached && f.has("position"))
    fail(f.keyNode("position"), what +
                                    " is attached: give its 'offset' from the parent, not a "
                                    "world 'position'");
  if (!attached && f.has("offset"))
    fail(f.keyNode("offset"), what +
                                  " is fixed in the world: give its 'position', or an 'actor' "
                                  "or 'prop' for the offset to be from");
  if (!attached && !f.has("position"))
    fail(entry.body, what + " needs 'actor' (and 'bone'), 'prop', or a world 'position'");

  if (f.has("actor")) {
    const YAML::Node node = f.get("actor");
    const NameInfo& actor =
        lookUp(readString(node, "actor"), {NameKind::kActor}, "the site's actor", node, 0);
    site.actor = node.Scalar();
    if (f.has("bone")) {
      const YAML::Node bone = f.get("bone");
      site.bone = readString(bone, "bone of " + what);
      const ActorSpec& spec = shot_.actors.at(actor.index);
      const bool robot = !spec.urdf.empty();
      // Robots: a URDF link. Humans: a node of the skinned model's skeleton (after the
      // `bones` map); for an unskinned stand-in model, a VRM humanoid name.
      const std::vector<std::string>& known =
          robot ? urdf_links_.at(site.actor) : skeleton_nodes_.at(site.actor);
      const auto mapped = spec.bone_names.find(site.bone);
      const std::string node_name = mapped != spec.bone_names.end() ? mapped->second : site.bone;
      const bool vrm_stand_in = !robot && known.empty();
      const std::vector<std::string>& names = vrm_stand_in ? humanoidBoneNames() : known;
      const bool found = std::find(names.begin(), names.end(),
                                   vrm_stand_in ? site.bone : node_name) != names.end();
      if (!found && !names.empty())
        fail(bone, "actor '" + site.actor + "' has no " +
                       (robot          ? "link"
                        : vrm_stand_in ? "humanoid bone"
                                       : "bone") +
                       " '" + node_name + "'" + didYouMean(node_name, names));
    }
  } else if (f.has("prop")) {
    const YAML::Node node = f.get("prop");
    lookUp(readString(node, "prop"), {NameKind::kProp}, "the site's prop", node, 0);
    site.prop = node.Scalar();
  }
  site.offset = readPlacement(f, attached ? "offset" : "position");
  shot_.sites.push_back(std::move(site));
}

void Compiler::compileCamera(const YAML::Node& node) {
  const Fields f(*this, node, "the camera", {"position", "look_at", "fov"});
  CameraSpec camera;
  camera.position = readPosition(f.require("position"), "camera position");
  camera.look_at = readPosition(f.require("look_at"), "camera look_at");
  if ((camera.position - camera.look_at).norm() < 1e-6)
    fail(f.get("look_at"), "the camera looks at its own position");
  if (f.has("fov")) {
    const YAML::Node fov = f.get("fov");
    camera.vertical_fov_rad = readQuantity(fov, Quantity::kAngle, "camera fov");
    if (camera.vertical_fov_rad < 1 * kDegree || camera.vertical_fov_rad > 179 * kDegree)
      fail(fov, "camera fov is " + trim(fov.Scalar()) +
                    "; a vertical field of view is between 1 and 179 degrees");
  }
  shot_.camera = camera;
}

}  // namespace intent::app::script
