#include "engine/assets/model.hpp"

#include <assimp/GltfMaterial.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <system_error>
#include <unordered_map>

#include "stb_image.h"

namespace intent::engine {
namespace {

Eigen::Matrix4f toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4f out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// Rotation taking a Y-up file into the Z-up world: +90 degrees about X (Y -> Z, Z -> -Y).
Eigen::Affine3f yUpToZUp() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Eigen::Vector3f::UnitX()));
}

bool isZUpByType(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".stl";
}

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Records the file's unit. Collada: assimp 5.2 applies <unit meter> itself (as the root
// node's scale; AI_CONFIG_IMPORT_COLLADA_IGNORE_UNIT_SIZE is off), which is read back here
// for reporting. FBX: assimp records UnitScaleFactor (centimetres per file unit) in the scene
// metadata without applying it; loadModel applies it. glTF is in metres by definition.
void fileUnit(const aiScene* scene, const std::filesystem::path& file, Model& model) {
  const std::string ext = lowerExtension(file);
  if (ext == ".gltf" || ext == ".glb") {
    model.file_unit_source = "glTF: metres by definition";
  } else if (ext == ".dae" || ext == ".zae") {
    const aiMatrix4x4& m = scene->mRootNode->mTransformation;
    const double unit = aiVector3D(m.a1, m.b1, m.c1).Length();
    model.file_unit_m = unit;
    model.file_unit_source = "Collada <unit meter>";
  } else if (ext == ".fbx" && scene->mMetaData != nullptr) {
    double cm_per_unit = 0;
    float as_float = 0;
    if (scene->mMetaData->Get("UnitScaleFactor", as_float)) cm_per_unit = as_float;
    else scene->mMetaData->Get("UnitScaleFactor", cm_per_unit);
    if (std::isfinite(cm_per_unit) && cm_per_unit > 0) {
      model.file_unit_m = cm_per_unit / 100.0;
      model.file_unit_source = "FBX UnitScaleFactor";
    }
  }
}

// Walks the node graph parents-first, recording each node's index by pointer.
void collectNodes(const aiNode* node, int parent, Model& model,
                  std::unordered_map<const aiNode*, int>& index) {
  const int self = static_cast<int>(model.nodes.size());
  if (self > 100000) throw AssetError("the node hierarchy has more than 100000 nodes");
  Node out;
  out.name = node->mName.C_Str();
  out.parent = parent;
  out.rest = Eigen::Affine3f(toEigen(node->mTransformation));
  model.nodes.push_back(out);
  index[node] = self;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    collectNodes(node->mChildren[i], self, model, index);
}

int loadTexture(const aiScene* scene, const aiMaterial* material,
                const std::filesystem::path& folder, Model& model,
                std::unordered_map<std::string, int>& cache) {
  aiString path;
  if (material->GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
      material->GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) {
    return -1;
  }
  const std::string key = path.C_Str();
  if (auto it = cache.find(key); it != cache.end()) return it->second;

  TextureImage image;
  int channels = 0;
  stbi_uc* pixels = nullptr;
  if (const aiTexture* embedded = scene->GetEmbeddedTexture(path.C_Str())) {
    image.source = "embedded:" + key;
    if (embedded->mHeight == 0) {  // compressed (PNG/JPEG) bytes
      pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(embedded->pcData),
                                     static_cast<int>(embedded->mWidth), &image.width,
                                     &image.height, &channels, 4);
    } else {  // raw ARGB8888 texels
      image.width = static_cast<int>(embedded->mWidth);
      image.height = static_cast<int>(embedded->mHeight);
      image.rgba.resize(static_cast<size_t>(image.width) * image.height * 4);
      for (size_t i = 0; i < static_cast<size_t>(image.width) * image.height; ++i) {
        const aiTexel& t = embedded->pcData[i];
        image.rgba[4 * i + 0] = t.r;
        image.rgba[4 * i + 1] = t.g;
        image.rgba[4 * i + 2] = t.b;
        image.rgba[4 * i + 3] = t.a;
      }
    }
  } else {
    // External file: as written, then just its name beside the model.
    std::filesystem::path file = folder / key;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) file = folder / std::filesystem::path(key).filename();
    image.source = file.string();
    pixels = stbi_load(file.string().c_str(), &image.width, &image.height, &channels, 4);
  }
  if (pixels != nullptr) {
    image.rgba.assign(pixels, pixels + static_cast<size_t>(image.width) * image.height * 4);
    stbi_image_free(pixels);
  }
  int result = -1;
  if (!image.rgba.empty()) {
    result = static_cast<int>(model.textures.size());
    model.textures.push_back(std::move(image));
  } else {
    model.warnings.push_back("texture '" + key + "' could not be read (" + image.source +
                             "); using the base colour alone");
  }
  cache[key] = result;
  return result;
}

Material convertMaterial(const aiScene* scene, const aiMaterial* in,
                         const std::filesystem::path& folder, Model& model,
                         std::unordered_map<std::string, int>& cache) {
  Material out;
  out.name = in->GetName().C_Str();
  aiColor4D color;
  if (in->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
      in->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    out.base_color = {color.r, color.g, color.b, color.a};
  }
  float roughness = 0;
  if (in->Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS) out.roughness = roughness;
  out.texture = loadTexture(scene, in, folder, model, cache);
  // A texture replaces an unset diffuse colour, which many formats leave at zero.
  if (out.texture >= 0 && out.base_color.head<3>().isZero())
    out.base_color = Eigen::Vector4f::Ones();
  return out;
}

Mesh convertMesh(const aiMesh* in, int node, float scale, Model& model,
                 const std::unordered_map<const aiNode*, int>& node_index, const aiScene* scene) {
  Mesh out;
  out.name = in->mName.C_Str();
  out.node = node;
  out.material = static_cast<int>(in->mMaterialIndex);
  const unsigned n = in->mNumVertices;
  out.positions.resize(n);
  out.normals.resize(n);
  for (unsigned v = 0; v < n; ++v) {
    out.positions[v] =
        Eigen::Vector3f(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z) * scale;
    out.normals[v] =
        in->HasNormals()
            ? Eigen::Vector3f(in->mNormals[v].x, in->mNormals[v].y, in->mNormals[v].z).normalized()
            : Eigen::Vector3f::UnitZ();
    if (!out.normals[v].allFinite()) out.normals[v] = Eigen::Vector3f::UnitZ();
  }
  if (in->HasTextureCoords(0)) {
    out.uvs.resize(n);
    for (unsigned v = 0; v < n; ++v)
      out.uvs[v] = {in->mTextureCoords[0][v].x, in->mTextureCoords[0][v].y};
  }
  out.indices.reserve(static_cast<size_t>(in->mNumFaces) * 3);
  for (unsigned f = 0; f < in->mNumFaces; ++f) {
    const aiFace& face = in->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines are not drawn
    for (unsigned k = 0; k < 3; ++k)
      if (face.mIndices[k] >= n)
        throw AssetError("mesh '" + out.name + "' has a face index out of range");
    out.indices.insert(out.indices.end(), face.mIndices, face.mIndices + 3);
  }

  if (in->HasBones()) {
    if (in->mNumBones > 65535)
      throw AssetError("mesh '" + out.name + "' has more than 65535 bones");
    Skin skin;
    out.joints.assign(n, {0, 0, 0, 0});
    out.weights.assign(n, Eigen::Vector4f::Zero());
    std::vector<int> used(n, 0);
    for (unsigned b = 0; b < in->mNumBones; ++b) {
      const aiBone* bone = in->mBones[b];
      const aiNode* bone_node = scene->mRootNode->FindNode(bone->mName);
      auto it = bone_node ? node_index.find(bone_node) : node_index.end();
      if (it == node_index.end()) {
        throw AssetError("bone '" + std::string(bone->mName.C_Str()) +
                         "' has no node in the hierarchy");
      }
      skin.joints.push_back(it->second);
      Eigen::Matrix4f inverse_bind = toEigen(bone->mOffsetMatrix);
      inverse_bind.block<3, 1>(0, 3) *= scale;
      skin.inverse_bind.push_back(inverse_bind);
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId >= n || used[vw.mVertexId] >= 4 || !(vw.mWeight > 0)) continue;
        const int slot = used[vw.mVertexId]++;
        out.joints[vw.mVertexId][slot] = static_cast<std::uint16_t>(b);
        out.weights[vw.mVertexId][slot] = vw.mWeight;
      }
    }
    // Renormalise; a vertex no bone weights follows the mesh's own node... which for a
    // skinned mesh means the first joint, the usual DCC behaviour.
    for (unsigned v = 0; v < n; ++v) {
      const float sum = out.weights[v].sum();
      out.weights[v] =
          sum > 0 ? Eigen::Vector4f(out.weights[v] / sum) : Eigen::Vector4f(1, 0, 0, 0);
    }
    out.skin = static_cast<int>(model.skins.size());
    model.skins.push_back(std::move(skin));
  }
  return out;
}

void collectMeshes(const aiScene* scene, const aiNode* node, float scale, Model& model,
                   const std::unordered_map<const aiNode*, int>& node_index) {
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    if (node->mMeshes[i] >= scene->mNumMeshes)
      throw AssetError("a node refers to a mesh that does not exist");
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    model.meshes.push_back(convertMesh(mesh, node_index.at(node), scale, model, node_index, scene));
  }
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    collectMeshes(scene, node->mChildren[i], scale, model, node_index);
}

}  // namespace

std::optional<int> Model::findNode(const std::string& name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::size_t Model::triangleCount() const {
  std::size_t total = 0;
  for (const Mesh& m : meshes) total += m.triangleCount();
  return total;
}

Model loadModel(const std::filesystem::path& file, const ImportOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw AssetError(file.string() + ": no such file");
  }
  if (std::filesystem::file_size(file, ec) == 0)
    throw AssetError(file.string() + ": the file is empty");

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_LBW_MAX_WEIGHTS, 4);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_LimitBoneWeights |
                         aiProcess_SortByPType | aiProcess_FlipUVs;
  // aiProcess_ValidateDataStructure is left out on purpose: it rejects whole files for
  // flaws in parts we never read (the minetest character's animation keys run one tick past
  // its duration). What we do read is range-checked below instead.
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const char* why = importer.GetErrorString();
    throw AssetError(file.string() + ": cannot import: " +
                     (why && *why ? why : "the file is incomplete or has no scene"));
  }

  Model model;
  model.source = file;
  std::unordered_map<const aiNode*, int> node_index;
  collectNodes(scene->mRootNode, -1, model, node_index);
  // Convert once, here: the file's up axis to Z, its unit to metres, then the user's scale.
  const bool z_up = options.up == UpAxis::kZ || (options.up == UpAxis::kAuto && isZUpByType(file));
  if (!z_up) model.nodes[0].rest = yUpToZUp() * model.nodes[0].rest;
  fileUnit(scene, file, model);
  if (!options.scale.allFinite() || (options.scale.array() <= 0).any())
    throw AssetError(file.string() + ": the scale must be positive and finite");
  model.user_scale = options.scale;
  const Eigen::Vector3f root_scale = options.scale * static_cast<float>(
      model.file_unit_source.rfind("FBX", 0) == 0 ? model.file_unit_m : 1.0);
  if (!root_scale.isOnes())
    model.nodes[0].rest = Eigen::Affine3f(Eigen::Scaling(root_scale)) * model.nodes[0].rest;

  std::unordered_map<std::string, int> texture_cache;
  const auto folder = file.parent_path();
  for (unsigned i = 0; i < scene->mNumMaterials; ++i)
    model.materials.push_back(
        convertMaterial(scene, scene->mMaterials[i], folder, model, texture_cache));
  collectMeshes(scene, scene->mRootNode, 1.0f, model, node_index);
  if (model.meshes.empty()) throw AssetError(file.string() + ": the file has no triangle meshes");
  for (const Mesh& mesh : model.meshes) {
    for (const auto& p : mesh.positions)
      if (!p.allFinite())
        throw AssetError(file.string() + ": mesh '" + mesh.name + "' has non-finite vertices");
  }
  return model;
}

const std::vector<std::string>& importableExtensions() {
  static const std::vector<std::string> extensions = [] {
    Assimp::Importer importer;
    std::string list;  // "*.3d;*.3ds;..."
    importer.GetExtensionList(list);
    std::vector<std::string> out;
    size_t at = 0;
    while (at < list.size()) {
      size_t end = list.find(';', at);
      if (end == std::string::npos) end = list.size();
      std::string pattern = list.substr(at, end - at);
      if (pattern.rfind("*", 0) == 0) pattern.erase(0, 1);
      std::transform(pattern.begin(), pattern.end(), pattern.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (pattern.size() > 1 && pattern[0] == '.') out.push_back(pattern);
      at = end + 1;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }();
  return extensions;
}

bool isImportableExtension(std::string extension) {
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension.empty()) return false;
  if (extension[0] != '.') extension.insert(0, ".");
  const auto& all = importableExtensions();
  return std::binary_search(all.begin(), all.end(), extension);
}

TextureImage loadTextureImage(const std::filesystem::path& file) {
  TextureImage image;
  image.source = file.string();
  int channels = 0;
  stbi_uc* pixels = stbi_load(file.string().c_str(), &image.width, &image.height, &channels, 4);
  if (pixels == nullptr)
    throw AssetError(file.string() + ": cannot read image: " + stbi_failure_reason());
  image.rgba.assign(pixels, pixels + static_cast<size_t>(image.width) * image.height * 4);
  stbi_image_free(pixels);
  return image;
}

Pose::Pose(const Model& model) : model_(&model) {
  local_.reserve(model.nodes.size());
  for (const Node& node : model.nodes) local_.push_back(node.rest);
}

void Pose::setLocalRotation(int node, const Eigen::Quaternionf& rotation) {
  const Eigen::Affine3f& rest = model_->nodes[static_cast<size_t>(node)].rest;
  const Eigen::Vector3f scale = rest.linear().colwise().norm();
  Eigen::Affine3f local = Eigen::Affine3f::Identity();
  local.translation() = rest.translation();
  local.linear() = rotation.normalized().toRotationMatrix() * scale.asDiagonal();
  local_[static_cast<size_t>(node)] = local;
}

std::vector<Eigen::Affine3f> Pose::worldTransforms() const {
  std::vector<Eigen::Affine3f> world(local_.size());
  for (size_t i = 0; i < local_.size(); ++i) {
    const int parent = model_->nodes[i].parent;
    world[i] = parent < 0 ? local_[i] : world[static_cast<size_t>(parent)] * local_[i];
  }
  return world;
}

std::vector<Eigen::Matrix4f> skinMatrices(const Skin& skin,
                                          const std::vector<Eigen::Affine3f>& world) {
  std::vector<Eigen::Matrix4f> out(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j)
    out[j] = world[static_cast<size_t>(skin.joints[j])].matrix() * skin.inverse_bind[j];
  return out;
}

Eigen::AlignedBox3f modelBounds(const Model& model, const std::vector<Eigen::Affine3f>& world) {
  Eigen::AlignedBox3f box;
  for (const Mesh& mesh : model.meshes) {
    if (mesh.skin < 0) {
      const Eigen::Affine3f& to_model = world[static_cast<size_t>(mesh.node)];
      for (const auto& p : mesh.positions) box.extend(to_model * p);
      continue;
    }
    const auto skinning = skinMatrices(model.skins[static_cast<size_t>(mesh.skin)], world);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      Eigen::Vector4f p = Eigen::Vector4f::Zero();
      for (int k = 0; k < 4; ++k)
        p += mesh.weights[v][k] * (skinning[mesh.joints[v][k]] * mesh.positions[v].homogeneous());
      box.extend(p.head<3>());
    }
  }
  return box;
}

}  // namespace intent::engine
