#include "assets/src/scene_writer.hpp"

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>

namespace intent::assets {
namespace {

using Eigen::Vector3d;

// Z-up world to glTF Y-up: (x, y, z) -> (x, z, -y).
Eigen::Matrix3d yUpFromZUp() {
  Eigen::Matrix3d c;
  c << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return c;
}

aiVector3D toAi(const Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

aiMatrix4x4 toAi(const Eigen::Isometry3d& t) {
  const Eigen::Matrix4d m = t.matrix();
  return aiMatrix4x4(static_cast<float>(m(0, 0)), static_cast<float>(m(0, 1)),
                     static_cast<float>(m(0, 2)), static_cast<float>(m(0, 3)),
                     static_cast<float>(m(1, 0)), static_cast<float>(m(1, 1)),
                     static_cast<float>(m(1, 2)), static_cast<float>(m(1, 3)),
                     static_cast<float>(m(2, 0)), static_cast<float>(m(2, 1)),
                     static_cast<float>(m(2, 2)), static_cast<float>(m(2, 3)), 0.f, 0.f, 0.f, 1.f);
}

// Converts a mesh's geometry into a new aiMesh with coordinates mapped by `c`.
aiMesh* toAiMesh(const Mesh& mesh, const Eigen::Matrix3d& c, unsigned material_index) {
  auto* out = new aiMesh();
  out->mName = aiString(mesh.material);
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mMaterialIndex = material_index;
  out->mNumVertices = static_cast<unsigned>(mesh.positions.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  out->mNormals = new aiVector3D[out->mNumVertices];
  for (unsigned i = 0; i < out->mNumVertices; ++i) {
    out->mVertices[i] = toAi(c * mesh.positions[i]);
    out->mNormals[i] = toAi(c * mesh.normals[i]);
  }
  out->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    out->mFaces[f].mNumIndices = 3;
    out->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) out->mFaces[f].mIndices[k] = mesh.triangles[f][k];
  }
  return out;
}

// assimp's glTF 2 exporter leaves gaps of uninitialised memory in the binary chunk (bytes no
// buffer view references). Zeroing them makes the output reproducible byte for byte.
std::string zeroUnreferencedBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (bytes.size() < 28) return "glb too short";
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  const std::string json(bytes.data() + 20, json_length);
  const std::size_t bin_start = 28 + json_length;
  if (bin_start > bytes.size()) return {};  // no binary chunk
  const std::size_t views = json.find("\"bufferViews\"");
  if (views == std::string::npos) return {};
  const std::string list = json.substr(views, json.find(']', views) - views);
  std::vector<bool> used(bytes.size() - bin_start, false);
  const std::regex view_re("\\{[^}]*\\}");
  const std::regex offset_re("\"byteOffset\"\\s*:\\s*([0-9]+)"),
      length_re("\"byteLength\"\\s*:\\s*([0-9]+)");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), view_re);
       it != std::sregex_iterator(); ++it) {
    const std::string v = it->str();
    std::smatch m;
    std::size_t offset = 0, length = 0;
    if (std::regex_search(v, m, offset_re)) offset = std::stoul(m[1]);
    if (std::regex_search(v, m, length_re)) length = std::stoul(m[1]);
    for (std::size_t b = offset; b < offset + length && b < used.size(); ++b) used[b] = true;
  }
  for (std::size_t b = 0; b < used.size(); ++b)
    if (!used[b]) bytes[bin_start + b] = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return out ? std::string() : "cannot rewrite " + path.string();
}

}  // namespace

std::vector<Eigen::Isometry3d> worldFromNode(const SceneSpec& scene) {
  std::vector<Eigen::Isometry3d> world(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const NodeSpec& n = scene.nodes[i];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = n.rotation.toRotationMatrix();
    local.translation() = n.translation;
    // Parents precede children (checked by the writer).
    world[i] = n.parent < 0 ? local : world[static_cast<std::size_t>(n.parent)] * local;
  }
  return world;
}

std::string writeGlb(const SceneSpec& spec, const std::filesystem::path& path) {
  if (spec.nodes.empty() || spec.nodes[0].parent != -1) return "node 0 must be the root";
  for (std::size_t i = 1; i < spec.nodes.size(); ++i) {
    if (spec.nodes[i].parent < 0 || static_cast<std::size_t>(spec.nodes[i].parent) >= i)
      return "node " + spec.nodes[i].name + " must follow its parent";
  }
  const Eigen::Matrix3d c = yUpFromZUp();
  auto scene = std::make_unique<aiScene>();

  // Materials.
  std::map<std::string, unsigned> material_index;
  scene->mNumMaterials = static_cast<unsigned>(spec.materials.size());
  scene->mMaterials = new aiMaterial*[scene->mNumMaterials];
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const Material& m = spec.materials[i];
    auto* mat = new aiMaterial();
    const aiString name(m.name);
    mat->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor4D color(static_cast<float>(m.base_color[0]), static_cast<float>(m.base_color[1]),
                          static_cast<float>(m.base_color[2]), static_cast<float>(m.base_color[3]));
    mat->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
    mat->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
    const float metallic = static_cast<float>(m.metallic),
                roughness = static_cast<float>(m.roughness);
    mat->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
    mat->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
    if (m.base_color[3] < 1.0) {
      const float opacity = color.a;
      mat->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
    }
    scene->mMaterials[i] = mat;
    material_index[m.name] = i;
  }

  // Meshes (and their bones, whose offset matrices are the inverse bind matrices).
  const std::vector<Eigen::Isometry3d> world = worldFromNode(spec);
  Eigen::Isometry3d to_y_up = Eigen::Isometry3d::Identity();
  to_y_up.linear() = c;
  scene->mNumMeshes = static_cast<unsigned>(spec.meshes.size());
  scene->mMeshes = new aiMesh*[scene->mNumMeshes];
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const Mesh& mesh = spec.meshes[i];
    const auto found = material_index.find(mesh.material);
    if (found == material_index.end()) return "mesh material '" + mesh.material + "' is undefined";
    aiMesh* out = toAiMesh(mesh, c, found->second);
    scene->mMeshes[i] = out;
    if (i >= spec.skins.size() || spec.skins[i].empty()) continue;
    const auto& skin = spec.skins[i];
    if (skin.size() != mesh.positions.size()) return "skin size mismatch";
    std::map<int, std::vector<aiVertexWeight>> per_joint;
    for (unsigned v = 0; v < skin.size(); ++v) {
      for (int k = 0; k < 4; ++k) {
        if (skin[v].weight[k] > 0) {
          per_joint[skin[v].joint[k]].emplace_back(v, static_cast<float>(skin[v].weight[k]));
        }
      }
    }
    out->mNumBones = static_cast<unsigned>(per_joint.size());
    out->mBones = new aiBone*[out->mNumBones];
    unsigned b = 0;
    for (const auto& [joint, weights] : per_joint) {
      auto* bone = new aiBone();
      bone->mName = aiString(spec.nodes[static_cast<std::size_t>(joint)].name);
      const Eigen::Isometry3d bind =
          to_y_up * world[static_cast<std::size_t>(joint)] * to_y_up.inverse();
      bone->mOffsetMatrix = toAi(bind.inverse());
      bone->mNumWeights = static_cast<unsigned>(weights.size());
      bone->mWeights = new aiVertexWeight[bone->mNumWeights];
      std::copy(weights.begin(), weights.end(), bone->mWeights);
      out->mBones[b++] = bone;
    }
  }

  // Nodes: local transforms conjugated into Y-up; the root carries no extra rotation.
  std::vector<aiNode*> nodes(spec.nodes.size());
  for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
    const NodeSpec& n = spec.nodes[i];
    nodes[i] = new aiNode(n.name);
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = c * n.rotation.toRotationMatrix() * c.transpose();
    local.translation() = c * n.translation;
    nodes[i]->mTransformation = toAi(local);
    nodes[i]->mNumMeshes = static_cast<unsigned>(n.meshes.size());
    if (!n.meshes.empty()) {
      nodes[i]->mMeshes = new unsigned[n.meshes.size()];
      for (std::size_t k = 0; k < n.meshes.size(); ++k)
        nodes[i]->mMeshes[k] = static_cast<unsigned>(n.meshes[k]);
    }
  }
  std::vector<std::vector<aiNode*>> children(spec.nodes.size());
  for (std::size_t i = 1; i < spec.nodes.size(); ++i) {
    children[static_cast<std::size_t>(spec.nodes[i].parent)].push_back(nodes[i]);
    nodes[i]->mParent = nodes[static_cast<std::size_t>(spec.nodes[i].parent)];
  }
  for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
    if (children[i].empty()) continue;
    nodes[i]->addChildren(static_cast<unsigned>(children[i].size()), children[i].data());
  }
  scene->mRootNode = nodes[0];

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "glb2", path.string()) != AI_SUCCESS) {
    return exporter.GetErrorString();
  }
  return zeroUnreferencedBytes(path);
}

std::string writeStl(const Mesh& mesh, const std::filesystem::path& path) {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1];
  scene->mMeshes[0] = toAiMesh(mesh, Eigen::Matrix3d::Identity(), 0);
  scene->mRootNode = new aiNode("root");
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "stlb", path.string()) != AI_SUCCESS) {
    return exporter.GetErrorString();
  }
  return {};
}

}  // namespace intent::assets
