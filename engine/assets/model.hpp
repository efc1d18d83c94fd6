#pragma once
// engine::Model: what a model file holds, in Intent's world convention (Z up, metres).
// Meshes, materials, textures, the node graph (which is the skeleton: every node can be
// posed, whether or not it weights vertices) and skins with inverse bind matrices.
// Plain data: copyable, no GL objects; the Renderer uploads it.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace intent::engine {

// One node of the model's hierarchy. Nodes are stored parents-first, so a single forward
// pass computes world transforms.
struct Node {
  std::string name;
  int parent = -1;                                     // index into Model::nodes; -1 for the root
  Eigen::Affine3f rest = Eigen::Affine3f::Identity();  // parent-from-node in the rest pose
};

// A skin: the joints (nodes) that deform one mesh and their inverse bind matrices.
struct Skin {
  std::vector<int> joints;                    // node indices
  std::vector<Eigen::Matrix4f> inverse_bind;  // mesh space -> joint space at bind time
};

// A surface description: base colour (linear RGBA) times an optional texture.
struct Material {
  std::string name;
  Eigen::Vector4f base_color{0.8f, 0.8f, 0.8f, 1.0f};
  int texture = -1;        // index into Model::textures; -1 = none
  float roughness = 0.6f;  // 0 = mirror, 1 = fully diffuse
};

// An 8-bit sRGB RGBA image used as a base-colour texture.
struct TextureImage {
  std::string source;  // file path or "embedded:N", for messages
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top-first
};

// Triangle geometry hanging from one node. Skinned meshes also carry up to four
// (joint, weight) pairs per vertex; joint numbers index Skin::joints.
struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;  // mesh space
  std::vector<Eigen::Vector3f> normals;    // unit, mesh space
  std::vector<Eigen::Vector2f> uvs;        // empty when the mesh has none; origin top-left
  std::vector<std::array<std::uint16_t, 4>> joints;  // empty for static meshes
  std::vector<Eigen::Vector4f> weights;              // sum to 1 per vertex (skinned meshes)
  std::vector<std::uint32_t> indices;                // triangles
  int material = -1;                                 // index into Model::materials
  int node = -1;                                     // the node this mesh is attached to
  int skin = -1;                                     // index into Model::skins; -1 = static

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// A whole imported file.
struct Model {
  std::filesystem::path source;
  std::vector<Node> nodes;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<TextureImage> textures;
  std::vector<Skin> skins;
  std::vector<std::string> warnings;  // non-fatal problems (e.g. a texture file not found)
  // The file's unit as applied at import [m per file unit], and where it came from: Collada's
  // <unit meter> (applied by assimp, as the root's scale), FBX's UnitScaleFactor [cm per
  // unit] (applied here), glTF (metres by definition), or no unit in the file (metres assumed).
  double file_unit_m = 1.0;
  std::string file_unit_source = "none in the file: metres assumed";
  Eigen::Vector3f user_scale = Eigen::Vector3f::Ones();  // ImportOptions::scale, as applied

  // Index of the node called `name`, if any.
  std::optional<int> findNode(const std::string& name) const;
  std::size_t triangleCount() const;
};

// How a file's axes map to Intent's Z-up world.
enum class UpAxis {
  kAuto,  // by file type: STL is taken as Z-up (as URDF meshes are authored), everything else Y-up
  kY,     // glTF, OBJ, B3D, FBX and COLLADA (assimp already rotates Z-up COLLADA to Y-up)
  kZ,     // already in Intent's convention
};

// Import options.
struct ImportOptions {
  UpAxis up = UpAxis::kAuto;
  // The user's scale (a task script's `scale`/`units`), per axis of the Z-up model frame,
  // applied on top of the file's own unit (Model::file_unit_m): a root scaling, so every node,
  // mesh, bound and skin of the model is scaled alike.
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();
};

// Thrown when a model file cannot be imported: missing, empty, unsupported, corrupt.
// what() names the file and, where assimp gave one, its reason.
class AssetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a model file with assimp: triangulated, smooth normals where missing, at most four
// bone weights per vertex (renormalised), the root rotated into Z-up and scaled into metres
// (the file's unit, once) times options.scale. Throws AssetError.
Model loadModel(const std::filesystem::path& file, const ImportOptions& options = {});

// The file extensions assimp (as linked here) has an importer for: lower case, with the dot,
// sorted (".3ds", ".dae", ".zae", ...). loadModel reads exactly these.
const std::vector<std::string>& importableExtensions();
// Whether `extension` (".ZAE" or "zae", any case) is one of importableExtensions().
bool isImportableExtension(std::string extension);

// Reads an image file as a base-colour texture (for formats, such as minetest's .b3d, whose
// textures are assigned by the application rather than named in the file). Throws AssetError.
TextureImage loadTextureImage(const std::filesystem::path& file);

// A pose of a model's node graph: one local (parent-from-node) transform per node.
class Pose {
 public:
  // The rest pose of `model`.
  explicit Pose(const Model& model);
  // Replaces the rotation of node `node`, keeping its rest translation and scale.
  void setLocalRotation(int node, const Eigen::Quaternionf& rotation);
  // Replaces the whole local transform of `node`.
  void setLocal(int node, const Eigen::Affine3f& local) {
    local_[static_cast<size_t>(node)] = local;
  }
  const Eigen::Affine3f& local(int node) const { return local_[static_cast<size_t>(node)]; }
  // Model-from-node transforms of every node (parents first).
  std::vector<Eigen::Affine3f> worldTransforms() const;

 private:
  const Model* model_;
  std::vector<Eigen::Affine3f> local_;
};

// Axis-aligned bounds of the model's meshes in model space, for the node transforms of a
// pose (Pose::worldTransforms()); skinning applied.
Eigen::AlignedBox3f modelBounds(const Model& model, const std::vector<Eigen::Affine3f>& node_world);

// Per-joint skinning matrices of `skin` for node transforms `node_world`.
std::vector<Eigen::Matrix4f> skinMatrices(const Skin& skin,
                                          const std::vector<Eigen::Affine3f>& node_world);

}  // namespace intent::engine
