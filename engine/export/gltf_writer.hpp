#pragma once
// glTF 2.0 export of a whole shot (DESIGN.md "export"; docs/export.md): every instance's
// meshes, materials, node graph and skins (weights written here, normalised, at most four
// per vertex), an optional camera, and one animation at the shot's fps with LINEAR keys -
// baked (every frame) or sparse (key_reduction.hpp). Written with tinygltf (REFERENCE §8:
// it writes node extras and exact samplers). Intent's Z-up world is converted to glTF's
// Y-up once, by the root node "intent_world" (-90 degrees about X).
// Grasp and release events go on each object's node as extras (Blender: custom properties),
// and the frame range and fps on the scene's extras.
// Files appear atomically: .glb (binary) or .gltf (JSON with the buffer embedded).

#include <filesystem>
#include <optional>
#include <vector>

#include "engine/animation/animation.hpp"
#include "engine/assets/model.hpp"
#include "engine/export/key_reduction.hpp"
#include "engine/render/camera.hpp"

namespace intent::engine {

// What to export besides the shot itself.
struct GltfExportSettings {
  KeyMode keys = KeyMode::kBaked;   // every frame, or the fewest LINEAR keys
  KeyTolerance tolerance;           // sparse keys' bound on world transforms
  std::optional<Camera> camera;     // the shot camera, if any
  float aspect = 16.0f / 9.0f;      // the camera's image width / height
  std::string scene_name = "shot";  // the glTF scene's (and the animation's) name
};

// What was written.
struct GltfExportReport {
  int baked_keys = 0;     // keys the baked export has (channels x frames)
  int written_keys = 0;   // keys this file has
  int channels = 0;       // animation channels written
  std::size_t bytes = 0;  // file size
};

// Writes the shot to `file` (.glb or .gltf, by extension). Throws std::invalid_argument for
// another extension or for an animation that does not fit the instances (track on a missing
// node, wrong sample count), std::filesystem::filesystem_error when the file cannot be written.
GltfExportReport writeGltf(const std::filesystem::path& file, const std::vector<Model>& models,
                           const std::vector<ShotInstance>& instances, const Animation& animation,
                           const GltfExportSettings& settings = {});

}  // namespace intent::engine
