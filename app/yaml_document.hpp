#pragma once
// Strict reading of one YAML data file (rig files, grasp sets) with every error located as
// FILE:LINE:COL in that file. The task-script compiler keeps its own richer readers (units,
// names); this is for generated data files whose numbers are plain and whose keys are fixed.
//
// YamlDocument owns the parsed tree; it is immutable after construction and safe to read from
// several threads. YamlMap is a view of one map node of a document and must not outlive it.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "app/diagnostic.hpp"

namespace intent::app {

// One parsed YAML document. Syntax errors are thrown as InputError at the offending character.
class YamlDocument {
 public:
  // Parses `text`, which is named `file` in messages. Throws InputError (syntax, empty text).
  YamlDocument(std::string file, std::string_view text);
  // Reads and parses `path` (named as the caller spelt it). Throws InputError.
  static YamlDocument load(const std::string& path);

  const YAML::Node& root() const { return root_; }   // the document's top node
  const std::string& file() const { return file_; }  // the file as named in messages

  // Where `node` is written (line/column 0 when yaml-cpp has no mark for it).
  SourceLocation locate(const YAML::Node& node) const;
  // Throws InputError("FILE:LINE:COL: error: message") at `node`.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  // A scalar as text; null, lists and maps are errors.
  std::string readString(const YAML::Node& node, const std::string& what) const;
  // A finite plain number (no units); anything else is an error.
  double readNumber(const YAML::Node& node, const std::string& what) const;
  // A whole number.
  long readInteger(const YAML::Node& node, const std::string& what) const;
  // Exactly `count` finite numbers in a list.
  std::vector<double> readNumbers(const YAML::Node& node, size_t count,
                                  const std::string& what) const;
  // [x, y, z].
  Eigen::Vector3d readVector3(const YAML::Node& node, const std::string& what) const;

 private:
  std::string file_;
  YAML::Node root_;
};

// The whole text of a file. Throws InputError when it is missing or cannot be read.
std::string readTextFile(const std::string& path);

// The keys of one map node, checked once: unknown keys (with a did-you-mean), duplicate keys
// and keys that are required but missing are errors at the offending node. A key without a
// value gives a null node; the read* functions refuse it ("has no value").
class YamlMap {
 public:
  YamlMap(const YamlDocument& document, const YAML::Node& map, std::string what,
          const std::vector<std::string>& required, const std::vector<std::string>& optional = {});
  bool has(const std::string& key) const;  // the key is present
  // The value of `key` (required keys always exist); an undefined node when an optional key
  // is absent.
  YAML::Node get(const std::string& key) const;
  YAML::Node keyNode(const std::string& key) const;  // where `key` itself is written
  const YAML::Node& node() const { return map_; }    // the map
  const std::string& what() const { return what_; }  // "grasp 12", for messages
  // The keys in file order.
  const std::vector<std::string>& keys() const { return order_; }

 private:
  YAML::Node map_;
  std::string what_;
  std::vector<std::string> order_;
  std::vector<YAML::Node> key_nodes_, values_;
};

// Rewords yaml-cpp's terse syntax messages where the common cause is known ("YAML syntax:
// ..."). A tab in the indentation moves `where` onto the tab.
std::string explainYamlSyntaxError(const YAML::Exception& error, std::string_view text,
                                   SourceLocation& where);
// yaml-cpp accepts a quoted scalar left open at the end of the text (`- "put glasses` and
// nothing after) and silently ends it there; this throws InputError at the opening quote.
// Call it on text that YAML::Load accepted.
void checkQuotesClosed(std::string_view text, const std::string& file);
// The location of a yaml-cpp exception in `file`, 1-based (1:1 when yaml-cpp gives none).
SourceLocation yamlSyntaxLocation(const YAML::Exception& error, const std::string& file);

}  // namespace intent::app
