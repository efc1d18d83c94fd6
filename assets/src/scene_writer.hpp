#pragma once
// Writing generated assets to disk through assimp's exporters: binary glTF ("glb2") for
// models, binary STL for URDF link meshes. Everything is authored in the project's Z-up
// world convention (x, y, z); the glTF writer converts to glTF's Y-up once, here, as
// (x, y, z) -> (x, z, -y). STL files keep the coordinates as given (URDF is Z-up).

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "assets/src/mesh.hpp"

namespace intent::assets {

// A metallic-roughness material (glTF 2.0 PBR).
struct Material {
  std::string name;                                // referenced by Mesh::material
  Eigen::Vector4d base_color{0.8, 0.8, 0.8, 1.0};  // linear RGBA; alpha < 1 blends
  double metallic = 0.0;                           // 0 dielectric .. 1 metal
  double roughness = 0.6;                          // 0 mirror .. 1 matte
};

// Up to four (joint, weight) influences per vertex; weights sum to 1.
struct VertexWeights {
  std::array<int, 4> joint{0, 0, 0, 0};  // index into SceneSpec::nodes
  std::array<double, 4> weight{0, 0, 0, 0};
};

// A node of the scene graph. Bind pose = the node's transform; local to its parent.
struct NodeSpec {
  std::string name;                                       // unique
  int parent = -1;                                        // index into SceneSpec::nodes; -1 root
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // parent-from-node, Z-up metres
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // parent-from-node, Z-up
  std::vector<int> meshes;                                       // indices into SceneSpec::meshes
};

// A whole scene to write: nodes (node 0 must be the single root), meshes, materials, and
// optional skin weights per mesh (empty = rigid mesh).
struct SceneSpec {
  std::vector<NodeSpec> nodes;
  std::vector<Mesh> meshes;
  std::vector<std::vector<VertexWeights>> skins;  // parallel to meshes, or empty
  std::vector<Material> materials;
};

// Writes `scene` as binary glTF 2.0. Returns an empty string on success, else the error.
std::string writeGlb(const SceneSpec& scene, const std::filesystem::path& path);
// Writes `mesh` as binary STL. Returns an empty string on success, else the error.
std::string writeStl(const Mesh& mesh, const std::filesystem::path& path);
// World (Z-up) position of every node at bind pose.
std::vector<Eigen::Isometry3d> worldFromNode(const SceneSpec& scene);

}  // namespace intent::assets
