#pragma once
// Validation of the files a task script names (models, URDF robots), before anything runs.
// Assets are untrusted input: every check reads bounded data and reports, never crashes.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/assets/model.hpp"

namespace intent::app {

// What a file is expected to hold.
enum class AssetKind {
  kModel,  // a mesh/scene file read by the engine's importer (.glb, .gltf, .obj, ...)
  kUrdf,   // a robot description (URDF XML)
};

// Checks that `file` exists, is a readable, non-empty regular file, and is structurally sound
// for its kind: GLB header, version, declared length and chunk table (catches truncation);
// glTF JSON well-formed with its external buffers present and long enough; OBJ has vertices
// and no face of fewer than three; OFF's declared counts fit in the file; any other format
// assimp imports (engine::importableExtensions) goes straight to the importer; URDF parses and the meshes it names exist; then models are imported by the engine's importer
// (engine::loadModel), exactly as the renderer will load them. Returns what is wrong, or
// nothing when it is fine.
std::optional<std::string> validateAssetFile(const std::filesystem::path& file, AssetKind kind);

// The height of a model's highest vertex above its origin, in its rest pose after the
// importer's conversion to Z-up metres and `scale` [m]; nothing if it cannot be loaded or has
// no vertices.
std::optional<double> modelTopHeight(const std::filesystem::path& file,
                                     const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// What `intent check -v` shows of a model: its bounding box in its rest pose after the file's
// unit and `scale` (Z-up metres), and where its unit came from.
struct ModelFacts {
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounding-box size [m]
  double top_m = 0;                                  // highest point above the origin [m]
  double bottom_m = 0;                               // lowest point [m]
  double file_unit_m = 1;                            // the file's unit [m per unit]
  std::string unit_source;                           // engine::Model::file_unit_source
};
// The facts of a model already imported (at its scale).
std::optional<ModelFacts> modelFacts(const engine::Model& model);
std::optional<ModelFacts> modelFacts(const std::filesystem::path& file,
                                     const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// The node names of a skinned model (its skeleton); empty when it has no skin or cannot be
// loaded.
std::vector<std::string> modelSkeletonNodeNames(const std::filesystem::path& file);

// The model file extensions accepted (lower case, with the dot): every one assimp imports.
const std::vector<std::string>& supportedModelExtensions();

}  // namespace intent::app
