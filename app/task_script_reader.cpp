#include "app/task_script_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "app/did_you_mean.hpp"
#include "app/yaml_document.hpp"

namespace intent::app::script {

namespace {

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

}  // namespace

SourceLocation ScriptReader::locate(const YAML::Mark& mark) const {
  SourceLocation where{display_.string(), 0, 0};
  if (!mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

void ScriptReader::failAt(const YAML::Node& node, size_t column_offset,
                          const std::string& message) const {
  SourceLocation where = locate(node);
  if (where.column > 0) where.column += static_cast<int>(column_offset);
  throw InputError(where, message);
}

YAML::Node ScriptReader::loadDocument(std::string_view text_view) const {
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
  return root;
}

Fields::Fields(const ScriptReader& reader, const YAML::Node& map, const std::string& what,
               const std::vector<std::string>& allowed)
    : reader_(reader), map_(map), what_(what) {
  if (!map.IsMap()) {
    reader.fail(
        map, what + " must be a map of keys (" + [&] {
          std::string list;
          for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
          return list;
        }() + ")");
  }
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) reader.fail(key, "a key in " + what + " must be a plain word");
    const std::string& name = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      reader.fail(key, "unknown key '" + name + "' in " + what + didYouMean(name, allowed));
    if (keys_.count(name)) {
      const SourceLocation first = reader.locate(keys_.at(name));
      reader.fail(key, "duplicate key '" + name + "' in " + what + " (first given at line " +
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
    reader_.fail(keys_.at(key), "'" + key + "' in " + what_ + " has no value");
  return it->second;
}

YAML::Node Fields::require(const std::string& key) const {
  if (!has(key)) reader_.fail(map_, what_ + " needs '" + key + "'");
  return get(key);
}

// --- scalars ----------------------------------------------------------------------------------

std::string ScriptReader::readString(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or map");
  return node.Scalar();
}

bool ScriptReader::readBool(const YAML::Node& node, const std::string& what) const {
  const std::string value = lowerCase(readString(node, what));
  if (value == "true" || value == "yes" || value == "on") return true;
  if (value == "false" || value == "no" || value == "off") return false;
  fail(node, what + " must be true or false, got '" + node.Scalar() + "'");
}

double ScriptReader::readQuantity(const YAML::Node& node, Quantity q, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be " + describe(q) + ", not a list or map");
  std::string error;
  const auto value = parseQuantity(node.Scalar(), q, error);
  if (!value) fail(node, what + ": " + error);
  return *value;
}

double ScriptReader::readLength(const YAML::Node& node, const std::string& what) const {
  const double value = readQuantity(node, Quantity::kLength, what);
  if (std::abs(value) > kMaxSceneExtentM)
    fail(node, what + " is " + trim(node.Scalar()) +
                   (std::abs(value) > 1000 * kMaxSceneExtentM ? "" : " metres") +
                   ", outside the 100 m scene limit (lengths are in metres: write '" +
                   trim(node.Scalar()) + " mm' for millimetres)");
  return value;
}

double ScriptReader::readAngle(const YAML::Node& node, const std::string& what) const {
  const double value = readQuantity(node, Quantity::kAngle, what);
  if (std::abs(value) > kMaxAngleRad + 1e-9)
    fail(node, what + " is " + trim(node.Scalar()) +
                   ", outside [-360, 360] degrees (angles are in degrees unless marked 'rad')");
  return value;
}

std::vector<double> ScriptReader::readNumbers(const YAML::Node& node, size_t count, Quantity q,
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

Eigen::Vector3d ScriptReader::readPosition(const YAML::Node& node, const std::string& what) const {
  const auto v = readNumbers(node, 3, Quantity::kLength, what, "[x, y, z] in metres");
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d ScriptReader::readRotation(const Fields& fields) const {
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

Eigen::Isometry3d ScriptReader::readPlacement(const Fields& fields,
                                          const std::string& position_key) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (fields.has(position_key))
    pose.translation() =
        readPosition(fields.get(position_key), position_key + " of " + fields.what());
  pose.linear() = readRotation(fields);
  return pose;
}

}  // namespace intent::app::script
