#include "app/asset_check.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/assets/model.hpp"

namespace intent::app {

namespace fs = std::filesystem;

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;                     // "glTF", little-endian
constexpr std::uint32_t kChunkJson = 0x4E4F534A;                    // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;                     // "BIN\0"
constexpr std::uintmax_t kMaxAssetBytes = std::uintmax_t{2} << 30;  // 2 GiB: refuse beyond

std::uint32_t readU32(const std::string& bytes, size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3])) << 24;
}

std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Reads the whole file; false if it cannot be read.
bool readAll(const fs::path& file, std::string& bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  bytes = std::move(buffer).str();
  return !in.bad();
}

// The non-negative integer `node[key]`, if present and well-formed.
std::optional<std::uint64_t> unsignedField(const YAML::Node& node, const char* key) {
  if (!node.IsMap() || !node[key] || !node[key].IsScalar()) return std::nullopt;
  try {
    const long long value = node[key].as<long long>();
    if (value < 0) return std::nullopt;
    return static_cast<std::uint64_t>(value);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

// Parses glTF JSON (YAML is a superset of JSON) and checks the parts every importer needs.
// `embedded_bin` is the GLB BIN chunk length (absent for .gltf); `folder` resolves URIs.
std::optional<std::string> checkGltfJson(const std::string& json,
                                         std::optional<std::uint64_t> embedded_bin,
                                         const fs::path& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(json);
  } catch (const YAML::Exception& e) {
    return "its glTF JSON is malformed (line " + std::to_string(e.mark.line + 1) + ": " + e.msg +
           ")";
  }
  if (!root.IsMap()) return "its glTF JSON is not an object";
  const YAML::Node asset = root["asset"];
  if (!asset.IsMap() || !asset["version"] || !asset["version"].IsScalar())
    return "its glTF JSON has no asset.version";
  const std::string version = asset["version"].Scalar();
  if (version.rfind("2.", 0) != 0)
    return "it is glTF version " + version + "; only glTF 2.x is supported";
  const YAML::Node buffers = root["buffers"];
  if (!buffers) return std::nullopt;
  if (!buffers.IsSequence()) return "its glTF 'buffers' is not an array";
  for (size_t i = 0; i < buffers.size(); ++i) {
    const auto length = unsignedField(buffers[i], "byteLength");
    if (!length) return "glTF buffer " + std::to_string(i) + " has no valid byteLength";
    const YAML::Node uri = buffers[i]["uri"];
    if (!uri) {
      // The GLB-stored buffer: only buffer 0 may omit its URI.
      if (i != 0 || !embedded_bin) return "glTF buffer " + std::to_string(i) + " has no uri";
      if (*embedded_bin < *length)
        return "it is truncated: buffer 0 needs " + std::to_string(*length) +
               " bytes, the BIN chunk holds " + std::to_string(*embedded_bin);
      continue;
    }
    if (!uri.IsScalar()) return "glTF buffer " + std::to_string(i) + " has a malformed uri";
    const std::string& name = uri.Scalar();
    if (name.rfind("data:", 0) == 0) continue;  // embedded base64; decoded by the importer
    const fs::path external = folder / name;
    std::error_code ec;
    if (!fs::is_regular_file(external, ec)) return "its buffer file '" + name + "' does not exist";
    const auto size = fs::file_size(external, ec);
    if (ec) return "its buffer file '" + name + "' cannot be read";
    if (size < *length)
      return "its buffer file '" + name + "' is truncated: " + std::to_string(size) + " of " +
             std::to_string(*length) + " bytes";
  }
  return std::nullopt;
}

std::optional<std::string> checkGlb(const std::string& bytes, const fs::path& folder) {
  if (bytes.size() < 12)
    return "it is truncated: " + std::to_string(bytes.size()) + " bytes, shorter than a GLB header";
  if (readU32(bytes, 0) != kGlbMagic) return "it is not a binary glTF file (bad magic)";
  const std::uint32_t version = readU32(bytes, 4);
  if (version != 2) return "it is GLB version " + std::to_string(version) + "; only 2 is supported";
  const std::uint64_t declared = readU32(bytes, 8);
  if (declared > bytes.size())
    return "it is truncated: the header says " + std::to_string(declared) +
           " bytes, the file has " + std::to_string(bytes.size());
  if (declared < bytes.size())
    return "it is corrupt: the header says " + std::to_string(declared) + " bytes, the file has " +
           std::to_string(bytes.size());
  // Walk the chunk table: JSON first, then at most one BIN chunk; each chunk inside the file.
  std::optional<std::string> json;
  std::optional<std::uint64_t> bin_length;
  size_t at = 12;
  int index = 0;
  while (at < declared) {
    if (declared - at < 8) return "it is truncated inside chunk header " + std::to_string(index);
    const std::uint64_t length = readU32(bytes, at);
    const std::uint32_t type = readU32(bytes, at + 4);
    at += 8;
    if (length > declared - at)
      return "it is truncated: chunk " + std::to_string(index) + " needs " +
             std::to_string(length) + " bytes, " + std::to_string(declared - at) + " remain";
    if (index == 0) {
      if (type != kChunkJson) return "it is corrupt: its first chunk is not JSON";
      json = bytes.substr(at, length);
    } else if (type == kChunkBin) {
      if (bin_length) return "it is corrupt: it has two BIN chunks";
      bin_length = length;
    } else if (type == kChunkJson) {
      return "it is corrupt: it has two JSON chunks";
    }
    at += length;
    ++index;
  }
  if (!json) return "it is corrupt: it has no JSON chunk";
  return checkGltfJson(*json, bin_length.value_or(0), folder);
}

// Wavefront OBJ: at least one vertex, and every face names at least three of them (assimp
// quietly drops an empty 'f' line; a file with one is damaged, as assimp-testmodels'
// invalid/malformed2.obj is).
std::optional<std::string> checkObj(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  bool has_vertex = false;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword)) continue;
    if (keyword == "v") has_vertex = true;
    if (keyword != "f") continue;
    int corners = 0;
    for (std::string corner; words >> corner && corner[0] != '#';) ++corners;
    if (corners < 3)
      return "it is a damaged Wavefront OBJ mesh: the face on line " + std::to_string(number) +
             " names " + std::to_string(corners) + " vertices; a face needs at least 3";
  }
  if (!has_vertex) return "it is not a Wavefront OBJ mesh: it has no vertex ('v') lines";
  return std::nullopt;
}

// Object File Format: the header's vertex and face counts must fit in the file (each vertex
// takes at least 6 bytes, "0 0 0\n"; each face at least 8, "3 0 1 2\n"; the last may lack its
// newline). assimp trusts the counts and reserves memory for them: assimp-testmodels'
// invalid/OutOfMemory.off asks for 3.5e11 vertices.
std::optional<std::string> checkOff(const std::string& text) {
  std::istringstream words(text);
  std::string keyword;
  if (!(words >> keyword) || keyword.size() < 3 ||
      keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    return std::nullopt;  // no header keyword: the importer decides
  std::string word;
  std::uint64_t counts[2] = {0, 0};
  for (auto& count : counts) {
    while (words >> word && word[0] == '#') std::getline(words, word);  // comment lines
    if (!words || word.find_first_not_of("0123456789") != std::string::npos || word.size() > 19)
      return "it is a damaged OFF mesh: its header has no vertex and face counts";
    count = std::stoull(word);
  }
  const std::uint64_t bytes = text.size();
  if (counts[0] > bytes / 6 || counts[1] > bytes / 8 || counts[0] * 6 + counts[1] * 8 > bytes + 1)
    return "it is a damaged OFF mesh: its header declares " + std::to_string(counts[0]) +
           " vertices and " + std::to_string(counts[1]) + " faces, more than its " +
           std::to_string(text.size()) + " bytes can hold";
  return std::nullopt;
}

// The importer's message without the "FILE: " it starts with (the caller names the file).
std::string withoutFilePrefix(const std::string& message, const fs::path& file) {
  const std::string prefix = file.string() + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

// Silences urdfdom's console logging (the app decides what is printed).
void silenceUrdfdom() {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
}

std::optional<std::string> checkUrdf(const std::string& xml, const fs::path& folder) {
  silenceUrdfdom();
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    return std::string("it is not a valid URDF: ") + e.what();
  }
  if (!model) return "it is not a valid URDF robot description";
  for (const auto& [link_name, link] : model->links_) {
    std::vector<urdf::GeometrySharedPtr> geometries;
    for (const auto& visual : link->visual_array)
      if (visual) geometries.push_back(visual->geometry);
    for (const auto& collision : link->collision_array)
      if (collision) geometries.push_back(collision->geometry);
    for (const auto& geometry : geometries) {
      if (!geometry || geometry->type != urdf::Geometry::MESH) continue;
      const auto* mesh = static_cast<const urdf::Mesh*>(geometry.get());
      std::string name = mesh->filename;
      if (name.rfind("package://", 0) == 0) continue;  // resolved by a package path, not here
      if (name.rfind("file://", 0) == 0) name = name.substr(7);
      std::error_code ec;
      if (!fs::is_regular_file(folder / name, ec))
        return "link '" + link_name + "' names mesh '" + mesh->filename + "', which does not exist";
    }
  }
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& supportedModelExtensions() {
  return engine::importableExtensions();
}

std::optional<std::string> validateAssetFile(const fs::path& file, AssetKind kind) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (!fs::exists(status)) return std::string("it does not exist");
  if (fs::is_directory(status)) return std::string("it is a folder, not a file");
  if (!fs::is_regular_file(status)) return std::string("it is not a regular file");
  const auto size = fs::file_size(file, ec);
  if (ec) return "it cannot be read (" + ec.message() + ")";
  if (size == 0) return std::string("it is empty");
  if (size > kMaxAssetBytes) return std::string("it is larger than 2 GiB");
  std::string bytes;
  if (!readAll(file, bytes)) return std::string("it cannot be read (permission denied?)");
  const fs::path folder = file.parent_path();

  if (kind == AssetKind::kUrdf) return checkUrdf(bytes, folder);

  const std::string ext = lowerExtension(file);
  if (!engine::isImportableExtension(ext)) {
    std::string list;
    for (const auto& e : supportedModelExtensions()) list += (list.empty() ? "" : " ") + e;
    return "its format '" + (ext.empty() ? std::string("(no extension)") : ext) +
           "' is not one the model importer (assimp) reads: " + list;
  }
  // Cheap structural checks first: they name the exact defect (truncation, bad magic).
  std::optional<std::string> problem;
  if (ext == ".glb") {
    problem = checkGlb(bytes, folder);
  } else if (ext == ".gltf") {
    const size_t start = bytes.find_first_not_of(" \t\r\n");
    problem = start == std::string::npos || bytes[start] != '{'
                  ? std::optional<std::string>("it is not glTF JSON (it does not start with '{')")
                  : checkGltfJson(bytes, std::nullopt, folder);
  } else if (ext == ".obj") {
    problem = checkObj(bytes);
  } else if (ext == ".off") {
    problem = checkOff(bytes);
  }
  if (problem) return problem;
  // Then the engine's importer, exactly as the renderer will load it.
  try {
    engine::loadModel(file);
  } catch (const engine::AssetError& e) {
    return withoutFilePrefix(e.what(), file);
  }
  return std::nullopt;
}

std::vector<std::string> modelSkeletonNodeNames(const fs::path& file) {
  try {
    const engine::Model model = engine::loadModel(file);
    std::vector<std::string> names;
    if (model.skins.empty()) return names;
    for (const engine::Node& node : model.nodes) names.push_back(node.name);
    return names;
  } catch (const engine::AssetError&) {
    return {};
  }
}

std::optional<ModelFacts> modelFacts(const engine::Model& model) {
  const std::vector<Eigen::Affine3f> nodes = engine::Pose(model).worldTransforms();
  Eigen::AlignedBox3d box;
  for (const engine::Mesh& mesh : model.meshes) {
    if (mesh.node < 0 || static_cast<size_t>(mesh.node) >= nodes.size()) continue;
    for (const Eigen::Vector3f& p : mesh.positions)
      box.extend((nodes[static_cast<size_t>(mesh.node)] * p).cast<double>());
  }
  if (box.isEmpty()) return std::nullopt;
  ModelFacts facts;
  facts.size_m = box.sizes();
  facts.top_m = box.max().z();
  facts.bottom_m = box.min().z();
  facts.file_unit_m = model.file_unit_m;
  facts.unit_source = model.file_unit_source;
  return facts;
}

std::optional<ModelFacts> modelFacts(const fs::path& file, const Eigen::Vector3d& scale) {
  try {
    engine::ImportOptions options;
    options.scale = scale.cast<float>();
    return modelFacts(engine::loadModel(file, options));
  } catch (const engine::AssetError&) {
    return std::nullopt;
  }
}

std::optional<double> modelTopHeight(const fs::path& file, const Eigen::Vector3d& scale) {
  const auto facts = modelFacts(file, scale);
  if (!facts) return std::nullopt;
  return facts->top_m;
}

}  // namespace intent::app
