#pragma once
// The YAML plumbing of the task-script compiler: reading the one document of a script (syntax
// errors reworded and located), the keys of one map (Fields: unknown and duplicate keys are
// errors) and the scalar readers that turn nodes into checked values in SI units. Every error
// is an InputError at the node that caused it, as FILE:LINE:COL in the script.

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "app/diagnostic.hpp"
#include "app/task_script_units.hpp"

namespace intent::app::script {

class Fields;

// Locates nodes in one script and reads checked values from them.
class ScriptReader {
 public:
  // `display` is the script as the user named it (messages); `folder` resolves relative paths.
  ScriptReader(std::filesystem::path display, std::filesystem::path folder)
      : display_(std::move(display)), folder_(std::move(folder)) {}

  const std::filesystem::path& display() const { return display_; }
  const std::filesystem::path& folder() const { return folder_; }

  SourceLocation locate(const YAML::Node& node) const { return locate(node.Mark()); }
  SourceLocation locate(const YAML::Mark& mark) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(locate(node), message);
  }
  // An error `column_offset` characters into the scalar `node` (a word of a task sentence).
  [[noreturn]] void failAt(const YAML::Node& node, size_t column_offset,
                           const std::string& message) const;

  // Parses the script's text: exactly one YAML document, syntax errors reworded and located.
  // Returns its root (null for an empty script).
  YAML::Node loadDocument(std::string_view text) const;

  // --- scalars and small values -----------------------------------------------------------
  std::string readString(const YAML::Node& node, const std::string& what) const;
  bool readBool(const YAML::Node& node, const std::string& what) const;
  double readQuantity(const YAML::Node& node, Quantity q, const std::string& what) const;
  // A length within the 100 m scene limit [m].
  double readLength(const YAML::Node& node, const std::string& what) const;
  // An angle within [-360, 360] degrees [rad].
  double readAngle(const YAML::Node& node, const std::string& what) const;
  // Exactly `count` numbers in a list; `shape` describes them ("[x, y, z] in metres").
  std::vector<double> readNumbers(const YAML::Node& node, size_t count, Quantity q,
                                  const std::string& what, const std::string& shape) const;
  Eigen::Vector3d readPosition(const YAML::Node& node, const std::string& what) const;
  // `rpy` or `yaw` of a map (identity when neither is given).
  Eigen::Matrix3d readRotation(const Fields& fields) const;
  // `position_key` and the rotation of a map.
  Eigen::Isometry3d readPlacement(const Fields& fields, const std::string& position_key) const;

 protected:
  std::filesystem::path display_;  // the script as the user named it
  std::filesystem::path folder_;   // its folder, for relative paths (as the user would spell them)
};

// The keys of one YAML map, checked against the keys allowed there (unknown keys and
// duplicates are errors). Values are looked up by key without touching yaml-cpp's lookup.
class Fields {
 public:
  Fields(const ScriptReader& reader, const YAML::Node& map, const std::string& what,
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
  const ScriptReader& reader_;
  YAML::Node map_;
  std::string what_;
  std::map<std::string, YAML::Node> values_;
  std::map<std::string, YAML::Node> keys_;
};

}  // namespace intent::app::script
