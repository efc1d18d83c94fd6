#include "app/task_script.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <system_error>

#include "app/asset_check.hpp"
#include "app/did_you_mean.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/rig_file.hpp"
#include "app/urdf.hpp"
#include "app/yaml_document.hpp"

namespace intent::app {

namespace fs = std::filesystem;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kMaxSceneExtentM = 100.0;  // |coordinate| bound: catches millimetres
constexpr double kMaxAngleRad = 360.0 * kDegree;
constexpr size_t kMaxNameLength = 64;

// The physical quantity a number stands for; decides its default and accepted units.
enum class Quantity { kLength, kAngle, kFrameRate, kPlain };

const char* describe(Quantity q) {
  switch (q) {
    case Quantity::kLength:
      return "a length (m, cm or mm; default m)";
    case Quantity::kAngle:
      return "an angle (deg or rad; default deg)";
    case Quantity::kFrameRate:
      return "a frame rate (fps)";
    case Quantity::kPlain:
      return "a plain number";
  }
  return "a number";
}

// Unit suffix -> (quantity, factor to SI). An empty suffix takes the quantity's default unit.
struct Unit {
  std::string_view name;
  Quantity quantity;
  double factor;
};
constexpr Unit kUnits[] = {{"m", Quantity::kLength, 1.0},     {"cm", Quantity::kLength, 0.01},
                           {"mm", Quantity::kLength, 0.001},  {"deg", Quantity::kAngle, kDegree},
                           {"°", Quantity::kAngle, kDegree},  {"rad", Quantity::kAngle, 1.0},
                           {"fps", Quantity::kFrameRate, 1.0}};

std::string trim(std::string_view s) {
  const size_t begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return {};
  const size_t end = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(begin, end - begin + 1));
}

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Parses "0.45", "45 cm", "90deg", "-1.2e-3 m" as `q`, in SI units (m, rad). On failure
// returns nothing and sets `error` to the message body.
std::optional<double> parseQuantity(std::string_view text_in, Quantity q, std::string& error) {
  const std::string text = trim(text_in);
  const std::string lowered = lowerCase(text);
  for (const char* word :
       {".inf", "+.inf", "-.inf", ".nan", "inf", "-inf", "+inf", "nan", "infinity", "-infinity"}) {
    if (lowered == word) {
      error = "'" + text + "' is not a finite number; expected " + describe(q);
      return std::nullopt;
    }
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [stop, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    error = "'" + text + "' is out of range; expected " + describe(q);
    return std::nullopt;
  }
  if (ec != std::errc() || text.empty()) {
    error = "expected " + std::string(describe(q)) + ", got '" + text + "'";
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error = "'" + text + "' is not a finite number; expected " + describe(q);
    return std::nullopt;
  }
  const std::string suffix = trim(std::string_view(stop, static_cast<size_t>(end - stop)));
  if (suffix.empty()) return value * (q == Quantity::kAngle ? kDegree : 1.0);
  for (const Unit& unit : kUnits) {
    if (suffix != unit.name) continue;
    if (unit.quantity != q) {
      error = "'" + text + "' is " + describe(unit.quantity) + ", but " + describe(q) +
              " is expected here";
      return std::nullopt;
    }
    return value * unit.factor;
  }
  error = "unknown unit '" + suffix + "' in '" + text + "'; expected " + describe(q);
  return std::nullopt;
}

// Names a script may not use: they are the sentences' keywords.
bool isReservedWord(const std::string& word) {
  static const char* const reserved[] = {"put",   "move", "give", "pick", "up",
                                         "place", "hold", "on",   "to",   "at",
                                         "yaw",   "rpy",  "the",  "a",    "an"};
  const std::string lowered = lowerCase(word);
  return std::any_of(std::begin(reserved), std::end(reserved),
                     [&](const char* r) { return lowered == r; });
}

// The VRM 1.0 humanoid bone names (REFERENCE §2): the names sites on humans refer to.
const std::vector<std::string>& humanoidBoneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"hips", "spine",   "chest",    "upperChest", "neck",
                                  "head", "leftEye", "rightEye", "jaw"};
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      for (const char* part :
           {"UpperLeg", "LowerLeg", "Foot", "Toes", "Shoulder", "UpperArm", "LowerArm", "Hand",
            "ThumbMetacarpal", "ThumbProximal", "ThumbDistal"})
        n.push_back(s + part);
      for (const char* finger : {"Index", "Middle", "Ring", "Little"})
        for (const char* joint : {"Proximal", "Intermediate", "Distal"})
          n.push_back(s + finger + joint);
    }
    return n;
  }();
  return names;
}

// What kind of thing a scene name denotes.
enum class NameKind { kProp, kActor, kObject, kSite };

// "a prop", "an object", ...
std::string withArticle(const std::string& noun) {
  return (std::string("aeiou").find(noun[0]) == std::string::npos ? "a " : "an ") + noun;
}

const char* describe(NameKind kind) {
  switch (kind) {
    case NameKind::kProp:
      return "prop";
    case NameKind::kActor:
      return "actor";
    case NameKind::kObject:
      return "object";
    case NameKind::kSite:
      return "site";
  }
  return "name";
}

struct NameInfo {
  NameKind kind;
  size_t index;  // into the Shot's vector of that kind
  SourceLocation where;
};

// One entry of a collection: a list item with `name:` or a map entry keyed by its name.
struct Entry {
  std::string name;
  YAML::Node name_node;  // where the name is written
  YAML::Node body;       // the entry's map
};

// A token of a task sentence, with its offset in the sentence.
struct Token {
  std::string text;
  size_t offset = 0;
};

class Compiler;

// The keys of one YAML map, checked against the keys allowed there (unknown keys and
// duplicates are errors). Values are looked up by key without touching yaml-cpp's lookup.
class Fields {
 public:
  Fields(const Compiler& compiler, const YAML::Node& map, const std::string& what,
         const std::vector<std::string>& allowed);
  // The value of `key`, or an undefined node when the key is absent.
  YAML::Node get(const std::string& key) const;
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  // The value of `key`; an error at the map when absent.
  YAML::Node require(const std::string& key) const;
  // The node where `key` is written (for errors about the key itself).
  YAML::Node keyNode(const std::string& key) const { return keys_.at(key); }
  const YAML::Node& map() const { return map_; }
  const std::string& what() const { return what_; }

 private:
  const Compiler& compiler_;
  YAML::Node map_;
  std::string what_;
  std::map<std::string, YAML::Node> values_;
  std::map<std::string, YAML::Node> keys_;
};

// Compiles one script. Holds the Shot under construction and the scene's name table.
class Compiler {
 public:
  Compiler(fs::path display, fs::path folder)
      : display_(std::move(display)), folder_(std::move(folder)) {}

  Shot compile(std::string_view text);

  SourceLocation locate(const YAML::Node& node) const { return locate(node.Mark()); }
  SourceLocation locate(const YAML::Mark& mark) const {
    SourceLocation where{display_.string(), 0, 0};
    if (!mark.is_null()) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
    return where;
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(locate(node), message);
  }
  [[noreturn]] void failAt(const YAML::Node& node, size_t column_offset,
                           const std::string& message) const {
    SourceLocation where = locate(node);
    if (where.column > 0) where.column += static_cast<int>(column_offset);
    throw InputError(where, message);
  }

 private:
  // --- scalars and small values -----------------------------------------------------------
  std::string readString(const YAML::Node& node, const std::string& what) const;
  std::string readName(const YAML::Node& node, const std::string& what) const;
  bool readBool(const YAML::Node& node, const std::string& what) const;
  double readQuantity(const YAML::Node& node, Quantity q, const std::string& what) const;
  double readLength(const YAML::Node& node, const std::string& what) const;
  double readAngle(const YAML::Node& node, const std::string& what) const;
  std::vector<double> readNumbers(const YAML::Node& node, size_t count, Quantity q,
                                  const std::string& what, const std::string& shape) const;
  Eigen::Vector3d readPosition(const YAML::Node& node, const std::string& what) const;
  Eigen::Matrix3d readRotation(const Fields& fields) const;
  Eigen::Isometry3d readPlacement(const Fields& fields, const std::string& position_key) const;
  fs::path readFile(const YAML::Node& node, const std::string& what, AssetKind kind) const;
  fs::path readGraspFile(const YAML::Node& node, const std::string& what, ObjectSpec& object);
  GraspEffectorCatalogue effectorCatalogue() const;
  void compileRest(const Fields& f, const Entry& entry, ActorSpec& actor);

  // --- scene --------------------------------------------------------------------------------
  std::vector<Entry> readCollection(const YAML::Node& node, const std::string& key) const;
  void registerNames(const std::vector<Entry>& entries, NameKind kind);
  void checkEntryName(const Fields& fields, const Entry& entry) const;
  void compileProp(const Entry& entry);
  void compileActor(const Entry& entry);
  void compileObject(const Entry& entry);
  void compileSite(const Entry& entry);
  void compileCamera(const YAML::Node& node);

  // --- tasks --------------------------------------------------------------------------------
  void compileTask(const YAML::Node& node);
  TaskSpec compileSentence(const YAML::Node& node);
  TaskSpec compileTaskMap(const YAML::Node& node);
  const NameInfo& lookUp(const std::string& name, const std::vector<NameKind>& kinds,
                         const std::string& role, const YAML::Node& node, size_t offset) const;
  void checkActedOn(const TaskSpec& task, const YAML::Node& node, size_t offset) const;
  std::string canonicalText(const TaskSpec& task) const;

  fs::path display_;  // the script as the user named it
  fs::path folder_;   // its folder, for relative paths (as the user would spell them)
  Shot shot_;
  std::map<std::string, NameInfo> names_;
  std::map<std::string, std::vector<std::string>> urdf_links_;      // robot -> its link names
  std::map<std::string, std::vector<std::string>> skeleton_nodes_;  // human -> skeleton nodes
  std::map<std::string, UrdfRobot> robots_;                         // robot -> its URDF
  std::map<std::string, RigFile> rigs_;  // human -> the rig file its asset ships, if any
};

Fields::Fields(const Compiler& compiler, const YAML::Node& map, const std::string& what,
               const std::vector<std::string>& allowed)
    : compiler_(compiler), map_(map), what_(what) {
  if (!map.IsMap()) {
    compiler.fail(
        map, what + " must be a map of keys (" + [&] {
          std::string list;
          for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
          return list;
        }() + ")");
  }
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) compiler.fail(key, "a key in " + what + " must be a plain word");
    const std::string& name = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      compiler.fail(key, "unknown key '" + name + "' in " + what + didYouMean(name, allowed));
    if (keys_.count(name)) {
      const SourceLocation first = compiler.locate(keys_.at(name));
      compiler.fail(key, "duplicate key '" + name + "' in " + what + " (first given at line " +
                             std::to_string(first.line) + ")");
    }
    keys_[name] = key;
    values_[name] = it->second;
  }
}

YAML::Node Fields::get(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return YAML::Node(YAML::NodeType::Undefined);
  if (it->second.IsNull())
    compiler_.fail(keys_.at(key), "'" + key + "' in " + what_ + " has no value");
  return it->second;
}

YAML::Node Fields::require(const std::string& key) const {
  if (!has(key)) compiler_.fail(map_, what_ + " needs '" + key + "'");
  return get(key);
}

// --- scalars ----------------------------------------------------------------------------------

std::string Compiler::readString(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or map");
  return node.Scalar();
}

std::string Compiler::readName(const YAML::Node& node, const std::string& what) const {
  const std::string name = readString(node, what);
  if (name.empty()) fail(node, what + " is empty");
  if (name.size() > kMaxNameLength)
    fail(node, what + " is longer than " + std::to_string(kMaxNameLength) + " characters");
  const bool valid_start = std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_';
  const bool valid_rest = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
  if (!valid_start || !valid_rest)
    fail(node,
         what + " '" + name +
             "' is not a valid name (letters, digits, '_' and '-', starting with a letter or '_')");
  if (isReservedWord(name))
    fail(node, what + " '" + name + "' is a word of the task sentences; choose another name");
  return name;
}

bool Compiler::readBool(const YAML::Node& node, const std::string& what) const {
  const std::string value = lowerCase(readString(node, what));
  if (value == "true" || value == "yes" || value == "on") return true;
  if (value == "false" || value == "no" || value == "off") return false;
  fail(node, what + " must be true or false, got '" + node.Scalar() + "'");
}

double Compiler::readQuantity(const YAML::Node& node, Quantity q, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be " + describe(q) + ", not a list or map");
  std::string error;
  const auto value = parseQuantity(node.Scalar(), q, error);
  if (!value) fail(node, what + ": " + error);
  return *value;
}

double Compiler::readLength(const YAML::Node& node, const std::string& what) const {
  const double value = readQuantity(node, Quantity::kLength, what);
  if (std::abs(value) > kMaxSceneExtentM)
    fail(node, what + " is " + trim(node.Scalar()) +
                   (std::abs(value) > 1000 * kMaxSceneExtentM ? "" : " metres") +
                   ", outside the 100 m scene limit (lengths are in metres: write '" +
                   trim(node.Scalar()) + " mm' for millimetres)");
  return value;
}

double Compiler::readAngle(const YAML::Node& node, const std::string& what) const {
  const double value = readQuantity(node, Quantity::kAngle, what);
  if (std::abs(value) > kMaxAngleRad + 1e-9)
    fail(node, what + " is " + trim(node.Scalar()) +
                   ", outside [-360, 360] degrees (angles are in degrees unless marked 'rad')");
  return value;
}

std::vector<double> Compiler::readNumbers(const YAML::Node& node, size_t count, Quantity q,
                                          const std::string& what, const std::string& shape) const {
  if (!node.IsSequence() || node.size() != count) {
    const std::string got = node.IsSequence()
                                ? std::to_string(node.size()) + " numbers"
                                : "'" + trim(node.IsScalar() ? node.Scalar() : "a map") + "'";
    fail(node, what + " must be " + std::to_string(count) + " numbers " + shape + ", got " + got);
  }
  std::vector<double> values;
  for (size_t i = 0; i < count; ++i) {
    const YAML::Node element = node[i];
    values.push_back(q == Quantity::kLength  ? readLength(element, what)
                     : q == Quantity::kAngle ? readAngle(element, what)
                                             : readQuantity(element, q, what));
  }
  return values;
}

Eigen::Vector3d Compiler::readPosition(const YAML::Node& node, const std::string& what) const {
  const auto v = readNumbers(node, 3, Quantity::kLength, what, "[x, y, z] in metres");
  return {v[0], v[1], v[2]};
}

// Roll-pitch-yaw (about fixed X, then Y, then Z, as URDF does): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d Compiler::readRotation(const Fields& fields) const {
  if (fields.has("rpy") && fields.has("yaw"))
    fail(fields.keyNode("yaw"), "give either 'rpy' or 'yaw' in " + fields.what() + ", not both");
  if (fields.has("rpy")) {
    const auto v = readNumbers(fields.get("rpy"), 3, Quantity::kAngle, "rpy of " + fields.what(),
                               "[roll, pitch, yaw] in degrees");
    return rotationFromRpy(v[0], v[1], v[2]);
  }
  if (fields.has("yaw"))
    return rotationFromRpy(0, 0, readAngle(fields.get("yaw"), "yaw of " + fields.what()));
  return Eigen::Matrix3d::Identity();
}

Eigen::Isometry3d Compiler::readPlacement(const Fields& fields,
                                          const std::string& position_key) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (fields.has(position_key))
    pose.translation() =
        readPosition(fields.get(position_key), position_key + " of " + fields.what());
  pose.linear() = readRotation(fields);
  return pose;
}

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

// --- scene --------------------------------------------------------------------------------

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
      entries.push_back({readName(name_node, singular + " name"), name_node, item});
    }
  } else if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = readName(it->first, singular + " name");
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
  for (const Entry& entry : entries) {
    const auto existing = names_.find(entry.name);
    if (existing != names_.end()) {
      const auto& first = existing->second;
      fail(entry.name_node, "duplicate name '" + entry.name + "': already the " +
                                describe(first.kind) + " at line " +
                                std::to_string(first.where.line) + ", column " +
                                std::to_string(first.where.column));
    }
    names_[entry.name] = {kind, index++, locate(entry.name_node)};
  }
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
  const Fields f(*this, entry.body, what, {"name", "asset", "position", "rpy", "yaw", "top"});
  checkEntryName(f, entry);
  PropSpec prop;
  prop.name = entry.name;
  prop.where = locate(entry.body);
  prop.asset = readFile(f.require("asset"), "asset of " + what, AssetKind::kModel);
  prop.world_from_prop = readPlacement(f, "position");
  if (f.has("top")) {
    const double top = readLength(f.get("top"), "top of " + what);
    if (top < 0) fail(f.get("top"), "top of " + what + " must not be negative");
    prop.top_height_m = top;
  }
  shot_.props.push_back(std::move(prop));
}

void Compiler::compileActor(const Entry& entry) {
  const std::string what = "actor '" + entry.name + "'";
  const Fields f(
      *this, entry.body, what,
      {"name", "asset", "urdf", "position", "rpy", "yaw", "seat", "arms", "rest", "bones"});
  checkEntryName(f, entry);
  ActorSpec actor;
  actor.name = entry.name;
  actor.where = locate(entry.body);
  if (f.has("asset") && f.has("urdf"))
    fail(f.keyNode("urdf"), what + " has both 'asset' (a humanoid) and 'urdf' (a robot); give one");
  if (!f.has("asset") && !f.has("urdf"))
    fail(entry.body, what + " needs 'asset' (a skinned humanoid) or 'urdf' (a robot)");
  const bool human = f.has("asset");
  if (human) {
    actor.asset = readFile(f.get("asset"), "asset of " + what, AssetKind::kModel);
    skeleton_nodes_[entry.name] = modelSkeletonNodeNames(actor.asset);
    // A rig file beside the asset states its DOFs, limits and hand postures; its errors
    // point into it.
    const fs::path shown = (folder_ / f.get("asset").Scalar()).lexically_normal();
    if (const auto rig = rigFileFor(shown)) rigs_[entry.name] = readRigFile(*rig);
  } else {
    actor.urdf = readFile(f.get("urdf"), "urdf of " + what, AssetKind::kUrdf);
    // The URDF reader the planner's robot comes from (app/urdf.hpp) must accept it too; its
    // errors point into the URDF file itself.
    const UrdfRobot robot =
        parseUrdfFile((folder_ / f.get("urdf").Scalar()).lexically_normal().string());
    for (const UrdfLink& link : robot.links) urdf_links_[entry.name].push_back(link.name);
    robots_[entry.name] = robot;
  }
  actor.world_from_base = readPlacement(f, "position");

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

std::string formatNumber(double value);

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

void Compiler::compileObject(const Entry& entry) {
  const std::string what = "object '" + entry.name + "'";
  const Fields f(*this, entry.body, what,
                 {"name", "asset", "grasps", "on", "position", "rpy", "yaw"});
  checkEntryName(f, entry);
  ObjectSpec object;
  object.name = entry.name;
  object.where = locate(entry.body);
  object.asset = readFile(f.require("asset"), "asset of " + what, AssetKind::kModel);
  if (f.has("grasps")) object.grasps = readGraspFile(f.get("grasps"), "grasps of " + what, object);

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
    if (!support.top_height_m) support.top_height_m = modelTopHeight(support.asset);
    const double top = support.top_height_m.value_or(0.0);
    object.support_height_known = support.top_height_m.has_value();
    Eigen::Isometry3d on_top = Eigen::Isometry3d::Identity();
    on_top.translation() = Eigen::Vector3d(object.support_xy_m.x(), object.support_xy_m.y(), top);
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

// --- tasks --------------------------------------------------------------------------------

const NameInfo& Compiler::lookUp(const std::string& name, const std::vector<NameKind>& kinds,
                                 const std::string& role, const YAML::Node& node,
                                 size_t offset) const {
  std::string wanted;
  for (size_t i = 0; i < kinds.size(); ++i)
    wanted += std::string(i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + describe(kinds[i]);
  const auto it = names_.find(name);
  if (it == names_.end()) {
    std::vector<std::string> candidates;
    for (const auto& [n, info] : names_)
      if (std::find(kinds.begin(), kinds.end(), info.kind) != kinds.end()) candidates.push_back(n);
    std::string hint = didYouMean(name, candidates);
    if (hint.empty()) {
      std::vector<std::string> all;
      for (const auto& entry : names_) all.push_back(entry.first);
      hint = didYouMean(name, all);
    }
    failAt(node, offset, "unknown " + wanted + " '" + name + "' as " + role + hint);
  }
  if (std::find(kinds.begin(), kinds.end(), it->second.kind) == kinds.end())
    failAt(node, offset,
           "'" + name + "' is " + withArticle(describe(it->second.kind)) + ", but " + role +
               " must be " + withArticle(wanted));
  return it->second;
}

void Compiler::checkActedOn(const TaskSpec& task, const YAML::Node& node, size_t offset) const {
  const NameInfo& object =
      lookUp(task.object, {NameKind::kObject}, "the object to act on", node, offset);
  const ObjectSpec& spec = shot_.objects.at(object.index);
  if (spec.grasps.empty())
    failAt(node, offset,
           "object '" + task.object + "' has no grasp set: give it 'grasps: FILE' (line " +
               std::to_string(spec.where.line) + ")");
}

const char* const kSentenceHelp =
    "tasks are: put X on SITE, move X to SITE|[x, y, z], give X to ACTOR, pick up X, "
    "place X on SURFACE [at [x, y]] [yaw DEG], hold X";

// Splits a sentence into words; a bracketed list "[0.4, 0.1]" is one token.
std::vector<Token> tokenize(const std::string& text, const Compiler& compiler,
                            const YAML::Node& node, size_t base) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const size_t start = i;
    if (text[i] == '[') {
      const size_t close = text.find(']', i);
      if (close == std::string::npos) compiler.failAt(node, base + i, "unclosed '[' in the task");
      i = close + 1;
    } else {
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
             text[i] != '[')
        ++i;
    }
    tokens.push_back({text.substr(start, i - start), start});
  }
  return tokens;
}

// Parses "[a, b, ...]" (a sentence token) into `count` lengths [m].
std::vector<double> parseLengthList(const Token& token, size_t count, Quantity q,
                                    const Compiler& compiler, const YAML::Node& node, size_t base,
                                    const std::string& what) {
  const std::string& t = token.text;
  if (t.size() < 2 || t.front() != '[' || t.back() != ']')
    compiler.failAt(node, base + token.offset,
                    what + " must be a list like [" + std::string(count == 2 ? "x, y" : "x, y, z") +
                        "], got '" + t + "'");
  std::vector<double> values;
  size_t start = 1;
  while (start <= t.size() - 1) {
    size_t comma = t.find(',', start);
    if (comma == std::string::npos) comma = t.size() - 1;
    const std::string item = t.substr(start, comma - start);
    std::string error;
    const auto value = parseQuantity(item, q, error);
    const size_t item_offset =
        base + token.offset + start +
        (item.find_first_not_of(' ') == std::string::npos ? 0 : item.find_first_not_of(' '));
    if (!value) compiler.failAt(node, item_offset, what + ": " + error);
    const double bound = q == Quantity::kLength ? kMaxSceneExtentM : kMaxAngleRad + 1e-9;
    if (std::abs(*value) > bound)
      compiler.failAt(node, item_offset,
                      what + ": " + trim(item) + " is out of range (" +
                          (q == Quantity::kLength ? "lengths are in metres, at most 100 m"
                                                  : "angles are in degrees, at most 360") +
                          ")");
    values.push_back(*value);
    start = comma + 1;
    if (comma == t.size() - 1) break;
  }
  if (values.size() != count)
    compiler.failAt(node, base + token.offset,
                    what + " must be " + std::to_string(count) + " numbers, got " +
                        std::to_string(values.size()));
  return values;
}

TaskSpec Compiler::compileSentence(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  // Column offsets are exact for plain and single-line quoted scalars.
  const size_t base = node.Tag() == "!" && text.find('\n') == std::string::npos ? 1 : 0;
  std::vector<Token> all = tokenize(text, *this, node, base);
  if (all.empty()) fail(node, "empty task; " + std::string(kSentenceHelp));
  // Articles are allowed and ignored: "put the glasses on the head".
  std::vector<Token> words;
  for (const Token& t : all) {
    const std::string lowered = lowerCase(t.text);
    if (lowered != "the" && lowered != "a" && lowered != "an") words.push_back(t);
  }
  if (words.empty()) fail(node, "empty task; " + std::string(kSentenceHelp));
  auto word = [&](size_t i) { return i < words.size() ? lowerCase(words[i].text) : std::string(); };
  auto offsetOf = [&](size_t i) {
    return base + (i < words.size() ? words[i].offset : text.size());
  };
  auto expect = [&](size_t i, const std::string& keyword, const std::string& after) {
    if (word(i) != keyword)
      failAt(
          node, offsetOf(i),
          "expected '" + keyword + "' after '" + after + "'" +
              (i < words.size() ? ", got '" + words[i].text + "'" : std::string(", got the end")) +
              "; " + kSentenceHelp);
  };
  auto nameAt = [&](size_t i, const std::string& role) -> std::string {
    if (i >= words.size()) failAt(node, offsetOf(i), "the task ends before " + role);
    return words[i].text;
  };
  auto noMore = [&](size_t i) {
    if (i < words.size())
      failAt(node, offsetOf(i), "unexpected '" + words[i].text + "' at the end of the task");
  };

  TaskSpec task;
  task.where = locate(node);
  const std::string verb = word(0);
  size_t next = 0;
  if (verb == "put") {
    task.verb = TaskVerb::kPut;
    task.object = nameAt(1, "the object");
    checkActedOn(task, node, offsetOf(1));
    expect(2, "on", "put " + task.object);
    task.target = nameAt(3, "the site");
    lookUp(task.target, {NameKind::kSite, NameKind::kProp}, "where to put it", node, offsetOf(3));
    next = 4;
  } else if (verb == "move") {
    task.verb = TaskVerb::kMove;
    task.object = nameAt(1, "the object");
    checkActedOn(task, node, offsetOf(1));
    expect(2, "to", "move " + task.object);
    if (3 < words.size() && words[3].text.front() == '[') {
      const auto p =
          parseLengthList(words[3], 3, Quantity::kLength, *this, node, base, "the goal position");
      GoalPose goal;
      goal.position_m = {p[0], p[1], p[2]};
      next = 4;
      if (word(4) == "rpy") {
        if (5 >= words.size())
          failAt(node, offsetOf(5), "'rpy' needs [roll, pitch, yaw] in degrees");
        const auto r =
            parseLengthList(words[5], 3, Quantity::kAngle, *this, node, base, "the goal rpy");
        goal.rotation = rotationFromRpy(r[0], r[1], r[2]);
        next = 6;
      }
      task.goal = goal;
    } else {
      task.target = nameAt(3, "the goal (a site or [x, y, z])");
      lookUp(task.target, {NameKind::kSite}, "the goal", node, offsetOf(3));
      next = 4;
    }
  } else if (verb == "give") {
    task.verb = TaskVerb::kGive;
    task.object = nameAt(1, "the object");
    checkActedOn(task, node, offsetOf(1));
    expect(2, "to", "give " + task.object);
    task.target = nameAt(3, "the actor");
    lookUp(task.target, {NameKind::kActor}, "who to give it to", node, offsetOf(3));
    next = 4;
  } else if (verb == "pick") {
    task.verb = TaskVerb::kPickUp;
    expect(1, "up", "pick");
    task.object = nameAt(2, "the object");
    checkActedOn(task, node, offsetOf(2));
    next = 3;
  } else if (verb == "place") {
    task.verb = TaskVerb::kPlace;
    task.object = nameAt(1, "the object");
    checkActedOn(task, node, offsetOf(1));
    expect(2, "on", "place " + task.object);
    task.target = nameAt(3, "the surface");
    lookUp(task.target, {NameKind::kProp}, "the surface", node, offsetOf(3));
    next = 4;
    if (word(next) == "at") {
      if (next + 1 >= words.size()) failAt(node, offsetOf(next + 1), "'at' needs [x, y] in metres");
      const auto xy =
          parseLengthList(words[next + 1], 2, Quantity::kLength, *this, node, base, "'at'");
      task.at_xy_m = Eigen::Vector2d(xy[0], xy[1]);
      next += 2;
    }
    if (word(next) == "yaw") {
      if (next + 1 >= words.size())
        failAt(node, offsetOf(next + 1), "'yaw' needs an angle in degrees");
      std::string error;
      const auto yaw = parseQuantity(words[next + 1].text, Quantity::kAngle, error);
      if (!yaw) failAt(node, offsetOf(next + 1), "yaw: " + error);
      if (std::abs(*yaw) > kMaxAngleRad + 1e-9)
        failAt(node, offsetOf(next + 1),
               "yaw " + words[next + 1].text + " is outside [-360, 360] degrees");
      task.yaw_rad = *yaw;
      next += 2;
    }
  } else if (verb == "hold") {
    task.verb = TaskVerb::kHold;
    task.object = nameAt(1, "the object");
    checkActedOn(task, node, offsetOf(1));
    next = 2;
  } else {
    failAt(node, offsetOf(0),
           "unknown verb '" + words[0].text + "'" +
               didYouMean(words[0].text, {"put", "move", "give", "pick", "place", "hold"}) + "; " +
               kSentenceHelp);
  }
  noMore(next);
  return task;
}

TaskSpec Compiler::compileTaskMap(const YAML::Node& node) {
  static const std::vector<std::string> verbs = {"put",     "move",  "give", "pick up",
                                                 "pick_up", "place", "hold"};
  // Find the one verb key first; it decides which other keys are allowed.
  std::string verb;
  YAML::Node verb_key;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, "a key in a task must be a plain word");
    const std::string& key = it->first.Scalar();
    if (std::find(verbs.begin(), verbs.end(), key) == verbs.end()) continue;
    if (!verb.empty())
      fail(it->first, "a task has one verb; this one has '" + verb + "' and '" + key + "'");
    verb = key;
    verb_key = it->first;
  }
  if (verb.empty()) {
    // Name the first key as the likely misspelt verb.
    std::string first = node.begin() != node.end() && node.begin()->first.IsScalar()
                            ? node.begin()->first.Scalar()
                            : std::string();
    fail(node.begin() != node.end() ? node.begin()->first : node,
         "this task has no verb" +
             (first.empty() ? std::string()
                            : " ('" + first + "' is not one" + didYouMean(first, verbs) + ")") +
             "; a task map starts with put, move, give, pick up, place or hold");
  }
  std::vector<std::string> allowed = {verb};
  if (verb == "put") allowed.push_back("on");
  if (verb == "move" || verb == "give") allowed.push_back("to");
  if (verb == "place") allowed.insert(allowed.end(), {"on", "at", "yaw"});
  const std::string what = "the '" + verb + "' task";
  const Fields f(*this, node, what, allowed);

  TaskSpec task;
  task.where = locate(node);
  const YAML::Node object = f.require(verb);
  task.object = readString(object, "the object of " + what);
  checkActedOn(task, object, 0);
  if (verb == "put") {
    task.verb = TaskVerb::kPut;
    const YAML::Node on = f.require("on");
    task.target = readString(on, "'on' of " + what);
    lookUp(task.target, {NameKind::kSite, NameKind::kProp}, "where to put it", on, 0);
  } else if (verb == "move") {
    task.verb = TaskVerb::kMove;
    const YAML::Node to = f.require("to");
    if (to.IsScalar()) {
      task.target = to.Scalar();
      lookUp(task.target, {NameKind::kSite}, "the goal", to, 0);
    } else if (to.IsSequence()) {
      task.goal = GoalPose{readPosition(to, "the goal position"), std::nullopt};
    } else {
      const Fields pose(*this, to, "the goal pose", {"position", "rpy", "yaw"});
      GoalPose goal;
      goal.position_m = readPosition(pose.require("position"), "the goal position");
      if (pose.has("rpy") || pose.has("yaw")) goal.rotation = readRotation(pose);
      task.goal = goal;
    }
  } else if (verb == "give") {
    task.verb = TaskVerb::kGive;
    const YAML::Node to = f.require("to");
    task.target = readString(to, "'to' of " + what);
    lookUp(task.target, {NameKind::kActor}, "who to give it to", to, 0);
  } else if (verb == "pick up" || verb == "pick_up") {
    task.verb = TaskVerb::kPickUp;
  } else if (verb == "place") {
    task.verb = TaskVerb::kPlace;
    const YAML::Node on = f.require("on");
    task.target = readString(on, "'on' of " + what);
    lookUp(task.target, {NameKind::kProp}, "the surface", on, 0);
    if (f.has("at")) {
      const auto xy = readNumbers(f.get("at"), 2, Quantity::kLength, "'at' of " + what,
                                  "[x, y] in metres on the surface");
      task.at_xy_m = Eigen::Vector2d(xy[0], xy[1]);
    }
    if (f.has("yaw")) task.yaw_rad = readAngle(f.get("yaw"), "yaw of " + what);
  } else {
    task.verb = TaskVerb::kHold;
  }
  return task;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(6);
  out << (std::abs(value) < 1e-9 ? 0.0 : value);  // no "-0"
  return out.str();
}

std::string Compiler::canonicalText(const TaskSpec& task) const {
  std::string text;
  switch (task.verb) {
    case TaskVerb::kPut:
      return "put " + task.object + " on " + task.target;
    case TaskVerb::kGive:
      return "give " + task.object + " to " + task.target;
    case TaskVerb::kPickUp:
      return "pick up " + task.object;
    case TaskVerb::kHold:
      return "hold " + task.object;
    case TaskVerb::kMove:
      if (!task.goal) return "move " + task.object + " to " + task.target;
      text = "move " + task.object + " to [" + formatNumber(task.goal->position_m.x()) + ", " +
             formatNumber(task.goal->position_m.y()) + ", " +
             formatNumber(task.goal->position_m.z()) + "]";
      if (task.goal->rotation) {
        const Eigen::Vector3d ypr = task.goal->rotation->eulerAngles(2, 1, 0) / kDegree;
        text += " rpy [" + formatNumber(ypr.z()) + ", " + formatNumber(ypr.y()) + ", " +
                formatNumber(ypr.x()) + "]";
      }
      return text;
    case TaskVerb::kPlace:
      text = "place " + task.object + " on " + task.target;
      if (task.at_xy_m)
        text += " at [" + formatNumber(task.at_xy_m->x()) + ", " + formatNumber(task.at_xy_m->y()) +
                "]";
      if (task.yaw_rad) text += " yaw " + formatNumber(*task.yaw_rad / kDegree);
      return text;
  }
  return text;
}

void Compiler::compileTask(const YAML::Node& node) {
  TaskSpec task;
  if (node.IsScalar()) {
    task = compileSentence(node);
  } else if (node.IsMap()) {
    task = compileTaskMap(node);
  } else {
    fail(node, "a task is a sentence ('put glasses on head') or a map ({put: glasses, on: head})");
  }
  task.text = canonicalText(task);
  shot_.tasks.push_back(std::move(task));
}

// Records where a document's first event is, without building nodes.
class FirstEventMark : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> document_start;  // the document's own mark
  std::optional<YAML::Mark> first_node;      // its first node's mark
  void OnDocumentStart(const YAML::Mark& mark) override { document_start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { note(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(mark);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& mark) {
    if (!first_node) first_node = mark;
  }
};

Shot Compiler::compile(std::string_view text_view) {
  const std::string text(text_view);
  YAML::Node root;
  try {
    // A script is one document. Walk the first two with the event parser (never
    // YAML::LoadAll: yaml-cpp 0.7 loops forever there on a stray top-level ',', yielding
    // empty documents that do not advance - caught here by comparing their marks).
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    FirstEventMark first, second;
    if (parser.HandleNextDocument(first) && parser.HandleNextDocument(second)) {
      const YAML::Mark at = second.document_start.value_or(YAML::Mark::null_mark());
      if (first.document_start && second.document_start &&
          first.document_start->pos == second.document_start->pos) {
        const int pos = first.first_node ? first.first_node->pos : 0;
        const char c = pos >= 0 && static_cast<size_t>(pos) < text.size() ? text[pos] : ' ';
        throw InputError(locate(first.first_node.value_or(at)),
                         std::string("YAML syntax: unexpected '") + c +
                             "' (a ',' separates items only inside [...] or {...})");
      }
      throw InputError(locate(at),
                       "a task script is one YAML document; this is a second one ('---')");
    }
    root = YAML::Load(text);
    checkQuotesClosed(text, display_.string());
  } catch (const YAML::Exception& e) {
    SourceLocation where = yamlSyntaxLocation(e, display_.string());
    const std::string message = explainYamlSyntaxError(e, text, where);
    throw InputError(where, message);
  }
  if (root.IsNull())
    throw InputError(
        {display_.string(), 1, 1},
        "the task script is empty; it needs at least a scene (see docs/task-scripts.md)");

  const Fields top(
      *this, root, "the task script",
      {"name", "description", "fps", "camera", "props", "actors", "objects", "sites", "tasks"});

  shot_.script = fs::absolute(display_).lexically_normal();
  shot_.name = display_.stem().string();
  if (top.has("name")) {
    const YAML::Node name = top.get("name");
    shot_.name = readString(name, "name");
    const bool file_safe = !shot_.name.empty() && shot_.name.size() <= kMaxNameLength &&
                           shot_.name[0] != '.' && shot_.name[0] != '-' &&
                           std::all_of(shot_.name.begin(), shot_.name.end(), [](unsigned char c) {
                             return std::isalnum(c) || c == '_' || c == '-' || c == '.';
                           });
    if (!file_safe)
      fail(name,
           "name '" + shot_.name +
               "' must be usable as a file name: letters, digits, '_', '-' and '.', at most 64");
  }
  if (top.has("description")) readString(top.get("description"), "description");
  if (top.has("fps")) {
    const YAML::Node fps = top.get("fps");
    shot_.fps = readQuantity(fps, Quantity::kFrameRate, "fps");
    if (shot_.fps < 1 || shot_.fps > 240)
      fail(fps, "fps is " + trim(fps.Scalar()) + "; frame rates are between 1 and 240");
  }

  // Names first, so that entries may refer to each other in any order.
  const auto props = readCollection(top.get("props"), "props");
  const auto actors = readCollection(top.get("actors"), "actors");
  const auto objects = readCollection(top.get("objects"), "objects");
  const auto sites = readCollection(top.get("sites"), "sites");
  registerNames(props, NameKind::kProp);
  registerNames(actors, NameKind::kActor);
  registerNames(objects, NameKind::kObject);
  registerNames(sites, NameKind::kSite);

  for (const Entry& e : props) compileProp(e);
  for (const Entry& e : actors) compileActor(e);
  for (const Entry& e : objects) compileObject(e);
  for (const Entry& e : sites) compileSite(e);
  if (top.has("camera")) compileCamera(top.get("camera"));

  if (top.has("tasks")) {
    const YAML::Node tasks = top.get("tasks");
    if (tasks.IsScalar()) {
      compileTask(tasks);  // a single sentence
    } else if (tasks.IsSequence()) {
      for (const auto& task : tasks) compileTask(task);
    } else {
      fail(tasks, "'tasks' must be a list of task sentences");
    }
  }
  return std::move(shot_);
}

}  // namespace

const char* toString(TaskVerb verb) {
  switch (verb) {
    case TaskVerb::kPut:
      return "put";
    case TaskVerb::kMove:
      return "move";
    case TaskVerb::kGive:
      return "give";
    case TaskVerb::kPickUp:
      return "pick up";
    case TaskVerb::kPlace:
      return "place";
    case TaskVerb::kHold:
      return "hold";
  }
  return "?";
}

Shot compileTaskScriptText(std::string_view yaml_text, const fs::path& script) {
  Compiler compiler(script, script.parent_path());
  return compiler.compile(yaml_text);
}

Shot compileTaskScript(const fs::path& script) {
  std::error_code ec;
  if (!fs::exists(script, ec)) throw InputError({script.string(), 0, 0}, "no such task script");
  if (fs::is_directory(script, ec))
    throw InputError({script.string(), 0, 0}, "is a folder, not a task script");
  std::ifstream in(script, std::ios::binary);
  if (!in) throw InputError({script.string(), 0, 0}, "cannot be read (permission denied?)");
  std::ostringstream text;
  text << in.rdbuf();
  return compileTaskScriptText(text.str(), script);
}

}  // namespace intent::app
