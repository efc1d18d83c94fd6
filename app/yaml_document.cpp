#include "app/yaml_document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include "app/did_you_mean.hpp"
#include <yaml-cpp/eventhandler.h>

namespace intent::app {

namespace {

std::string trimmed(std::string_view s) {
  const size_t begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return {};
  const size_t end = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(begin, end - begin + 1));
}

std::string joined(const std::vector<std::string>& words) {
  std::string list;
  for (const auto& w : words) list += (list.empty() ? "" : ", ") + w;
  return list;
}

// Collects the marks of quoted scalars (yaml-cpp tags them "!"), keys and values alike.
class QuotedScalars : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string&) override {
    if (tag == "!") marks.push_back(mark);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Whether the quoted scalar opening at text[open] is closed before the end of the text.
// Double quotes escape with '\\', single quotes by doubling ('').
bool quoteIsClosed(std::string_view text, size_t open) {
  const char quote = text[open];
  for (size_t i = open + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;
        continue;
      }
      return true;
    }
  }
  return false;
}

}  // namespace

namespace {

// The first quoted scalar of the first document that is left open, with its quote character.
std::optional<std::pair<YAML::Mark, char>> unclosedQuote(std::string_view text) {
  const std::string owned(text);
  std::istringstream stream(owned);
  YAML::Parser parser(stream);
  QuotedScalars quoted;
  try {
    parser.HandleNextDocument(quoted);  // the first document only (see task_script.cpp)
  } catch (const YAML::Exception&) {
    return std::nullopt;  // a syntax error of its own, reported by the loader
  }
  for (const YAML::Mark& mark : quoted.marks) {
    if (mark.pos < 0 || static_cast<size_t>(mark.pos) >= text.size()) continue;
    const size_t open = static_cast<size_t>(mark.pos);
    if (text[open] != '"' && text[open] != '\'') continue;  // a block scalar (| or >)
    if (!quoteIsClosed(text, open)) return std::make_pair(mark, text[open]);
  }
  return std::nullopt;
}

std::string unclosedQuoteMessage(char quote) {
  return std::string("YAML syntax: this quote (") + quote +
         ") is never closed; the quoted text runs to the end of the file";
}

}  // namespace

void checkQuotesClosed(std::string_view text, const std::string& file) {
  if (const auto open = unclosedQuote(text))
    throw InputError({file, open->first.line + 1, open->first.column + 1},
                     unclosedQuoteMessage(open->second));
}

YamlDocument::YamlDocument(std::string file, std::string_view text) : file_(std::move(file)) {
  const std::string owned(text);
  try {
    root_ = YAML::Load(owned);
  } catch (const YAML::Exception& e) {
    SourceLocation where = yamlSyntaxLocation(e, file_);
    const std::string message = explainYamlSyntaxError(e, owned, where);
    throw InputError(where, message);
  }
  checkQuotesClosed(owned, file_);
  if (!root_.IsDefined() || root_.IsNull()) throw InputError({file_, 1, 1}, "the file is empty");
}

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({path, 0, 0}, "no such file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError({path, 0, 0}, "cannot be read (permission denied?)");
  return text.str();
}

YamlDocument YamlDocument::load(const std::string& path) {
  return YamlDocument(path, readTextFile(path));
}

SourceLocation YamlDocument::locate(const YAML::Node& node) const {
  SourceLocation where{file_, 0, 0};
  const YAML::Mark mark = node.Mark();
  if (!mark.is_null()) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  return where;
}

void YamlDocument::fail(const YAML::Node& node, const std::string& message) const {
  throw InputError(locate(node), message);
}

std::string YamlDocument::readString(const YAML::Node& node, const std::string& what) const {
  if (node.IsNull()) fail(node, what + " has no value");
  if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or map");
  return node.Scalar();
}

double YamlDocument::readNumber(const YAML::Node& node, const std::string& what) const {
  if (node.IsNull()) fail(node, what + " has no value");
  if (!node.IsScalar()) fail(node, what + " must be a number, not a list or map");
  const std::string text = trimmed(node.Scalar());
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [stop, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ec != std::errc() || stop != end || text.empty())
    fail(node, what + " must be a plain number, got '" + text + "'");
  if (!std::isfinite(value)) fail(node, what + " is not finite ('" + text + "')");
  return value;
}

long YamlDocument::readInteger(const YAML::Node& node, const std::string& what) const {
  if (node.IsNull()) fail(node, what + " has no value");
  if (!node.IsScalar()) fail(node, what + " must be a whole number, not a list or map");
  const std::string text = trimmed(node.Scalar());
  long value = 0;
  const auto [stop, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || stop != text.data() + text.size() || text.empty())
    fail(node, what + " must be a whole number, got '" + text + "'");
  return value;
}

std::vector<double> YamlDocument::readNumbers(const YAML::Node& node, size_t count,
                                              const std::string& what) const {
  if (!node.IsSequence() || node.size() != count)
    fail(node, what + " must be a list of " + std::to_string(count) + " numbers, got " +
                   (node.IsSequence() ? std::to_string(node.size()) + " numbers"
                    : node.IsScalar() ? "'" + node.Scalar() + "'"
                                      : std::string("a map")));
  std::vector<double> values;
  for (size_t i = 0; i < count; ++i) values.push_back(readNumber(node[i], what));
  return values;
}

Eigen::Vector3d YamlDocument::readVector3(const YAML::Node& node, const std::string& what) const {
  const auto v = readNumbers(node, 3, what);
  return {v[0], v[1], v[2]};
}

YamlMap::YamlMap(const YamlDocument& document, const YAML::Node& map, std::string what,
                 const std::vector<std::string>& required, const std::vector<std::string>& optional)
    : map_(map), what_(std::move(what)) {
  std::vector<std::string> allowed = required;
  allowed.insert(allowed.end(), optional.begin(), optional.end());
  if (!map.IsMap()) document.fail(map, what_ + " must be a map with the keys " + joined(allowed));
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) document.fail(key, "a key in " + what_ + " must be a plain word");
    const std::string& name = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      document.fail(key, "unknown key '" + name + "' in " + what_ + didYouMean(name, allowed) +
                             "; the keys are " + joined(allowed));
    const auto seen = std::find(order_.begin(), order_.end(), name);
    if (seen != order_.end())
      document.fail(
          key, "duplicate key '" + name + "' in " + what_ + " (first given at line " +
                   std::to_string(document.locate(key_nodes_[seen - order_.begin()]).line) + ")");
    order_.push_back(name);
    key_nodes_.push_back(key);
    values_.push_back(it->second);
  }
  for (const std::string& key : required)
    if (!has(key)) document.fail(map, what_ + " needs '" + key + "'");
}

bool YamlMap::has(const std::string& key) const {
  return std::find(order_.begin(), order_.end(), key) != order_.end();
}

YAML::Node YamlMap::get(const std::string& key) const {
  const auto it = std::find(order_.begin(), order_.end(), key);
  if (it == order_.end()) return YAML::Node(YAML::NodeType::Undefined);
  return values_[it - order_.begin()];
}

YAML::Node YamlMap::keyNode(const std::string& key) const {
  const auto it = std::find(order_.begin(), order_.end(), key);
  if (it == order_.end()) return map_;
  return key_nodes_[it - order_.begin()];
}

std::string explainYamlSyntaxError(const YAML::Exception& e, std::string_view text,
                                   SourceLocation& where) {
  if (!e.mark.is_null()) {
    size_t line_start = 0;
    for (int line = 0; line < e.mark.line && line_start != std::string_view::npos; ++line) {
      line_start = text.find('\n', line_start);
      if (line_start != std::string_view::npos) ++line_start;
    }
    if (line_start != std::string_view::npos) {
      const size_t end = text.find('\n', line_start);
      const std::string_view line = text.substr(
          line_start, end == std::string_view::npos ? text.size() - line_start : end - line_start);
      const size_t tab = line.substr(0, line.find_first_not_of(" \t")).find('\t');
      if (tab != std::string_view::npos) {
        where.column = static_cast<int>(tab) + 1;
        return "YAML syntax: a tab indents this line; YAML indents with spaces only";
      }
    }
  }
  static const std::pair<const char*, const char*> kPlainer[] = {
      {"end of map flow not found", "a '{' is not closed by a '}' before this point"},
      {"end of sequence flow not found", "a '[' is not closed by a ']' before this point"},
      {"end of map not found", "this line's indentation does not match the keys above it"},
      {"end of sequence not found", "this line's indentation does not match the list above it"},
      {"illegal map value",
       "a ':' here starts a value where none can be (quote text that contains ': ')"},
  };
  for (const auto& [terse, plain] : kPlainer)
    if (e.msg == terse) return std::string("YAML syntax: ") + plain;
  // A quote left open on the file's last line, with no newline after it: yaml-cpp reports the
  // end of the file; with the newline it accepts the text (checkQuotesClosed). Point at the quote.
  if (e.msg == "illegal EOF in scalar") {
    if (const auto open = unclosedQuote(std::string(text) + "\n")) {
      where.line = open->first.line + 1;
      where.column = open->first.column + 1;
      return unclosedQuoteMessage(open->second);
    }
  }
  return "YAML syntax: " + e.msg;
}

SourceLocation yamlSyntaxLocation(const YAML::Exception& e, const std::string& file) {
  if (e.mark.is_null()) return {file, 1, 1};
  return {file, e.mark.line + 1, e.mark.column + 1};
}

}  // namespace intent::app
