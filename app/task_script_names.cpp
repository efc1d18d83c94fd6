#include "app/task_script_names.hpp"

#include <algorithm>
#include <cctype>

#include "app/did_you_mean.hpp"
#include "app/task_script_units.hpp"

namespace intent::app::script {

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

std::string readName(const ScriptReader& reader, const YAML::Node& node, const std::string& what) {
  const std::string name = reader.readString(node, what);
  if (name.empty()) reader.fail(node, what + " is empty");
  if (name.size() > kMaxNameLength)
    reader.fail(node, what + " is longer than " + std::to_string(kMaxNameLength) + " characters");
  const bool valid_start = std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_';
  const bool valid_rest = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
  if (!valid_start || !valid_rest)
    reader.fail(node,
         what + " '" + name +
             "' is not a valid name (letters, digits, '_' and '-', starting with a letter or '_')");
  if (isReservedWord(name))
    reader.fail(node, what + " '" + name + "' is a word of the task sentences; choose another name");
  return name;
}

void SceneNames::add(const ScriptReader& reader, const std::string& name,
                     const YAML::Node& name_node, NameKind kind, size_t index) {
  const auto existing = names_.find(name);
  if (existing != names_.end()) {
    const auto& first = existing->second;
    reader.fail(name_node, "duplicate name '" + name + "': already the " + describe(first.kind) +
                               " at line " + std::to_string(first.where.line) + ", column " +
                               std::to_string(first.where.column));
  }
  names_[name] = {kind, index, reader.locate(name_node)};
}

const NameInfo& SceneNames::lookUp(const ScriptReader& reader, const std::string& name,
                                   const std::vector<NameKind>& kinds, const std::string& role,
                                   const YAML::Node& node, size_t offset) const {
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
    reader.failAt(node, offset, "unknown " + wanted + " '" + name + "' as " + role + hint);
  }
  if (std::find(kinds.begin(), kinds.end(), it->second.kind) == kinds.end())
    reader.failAt(node, offset,
           "'" + name + "' is " + withArticle(describe(it->second.kind)) + ", but " + role +
               " must be " + withArticle(wanted));
  return it->second;
}

}  // namespace intent::app::script
