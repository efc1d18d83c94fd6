#pragma once
// The names of a task script's scene: what a name may be (letters, digits, '_', '-'; not a
// word of the task sentences), the kinds of thing a name denotes, the VRM humanoid bone names
// sites refer to, and the table that resolves a name used in a task or a site, with the
// did-you-mean wording of its errors.

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "app/diagnostic.hpp"
#include "app/task_script_reader.hpp"

namespace intent::app::script {

constexpr size_t kMaxNameLength = 64;

// What kind of thing a scene name denotes.
enum class NameKind { kProp, kActor, kObject, kSite };
const char* describe(NameKind kind);  // "prop", "actor", ...
// "a prop", "an object", ...
std::string withArticle(const std::string& noun);

// Names a script may not use: they are the sentences' keywords.
bool isReservedWord(const std::string& word);

// The VRM 1.0 humanoid bone names (REFERENCE §2): the names sites on humans refer to.
const std::vector<std::string>& humanoidBoneNames();

// A name for a scene entry, checked (valid characters, length, not reserved).
std::string readName(const ScriptReader& reader, const YAML::Node& node, const std::string& what);

struct NameInfo {
  NameKind kind;
  size_t index;  // into the Shot's vector of that kind
  SourceLocation where;
};

// Every name of the scene, whatever its kind: names are unique across kinds.
class SceneNames {
 public:
  // Registers `name` (written at `name_node`) as entry `index` of `kind`; a name given twice
  // is an error there, naming the first.
  void add(const ScriptReader& reader, const std::string& name, const YAML::Node& name_node,
           NameKind kind, size_t index);
  // The entry `name` must be one of `kinds`, in the role `role` ("the surface"); errors are at
  // `offset` characters into `node` (the word of a sentence, or the value itself with 0).
  const NameInfo& lookUp(const ScriptReader& reader, const std::string& name,
                         const std::vector<NameKind>& kinds, const std::string& role,
                         const YAML::Node& node, size_t offset) const;

 private:
  std::map<std::string, NameInfo> names_;
};

}  // namespace intent::app::script
