#pragma once
// `grasps: auto` (issue 14, "How users reach it"; docs/task-scripts.md, docs/grasp-sets.md
// "Generated sets"): an object's grasp set generated for the hands and grippers of the scene's
// actors (what `intent grasps --for` does), cached on disk so a second run costs nothing.
//
// The cache: $XDG_CACHE_HOME/intent/grasps, else $HOME/.cache/intent/grasps. One grasp file
// per entry (the documented schema, as `intent grasps` writes it), named by the SHA-256 of
// what the set depends on: the object's mesh as used (after its scale), the scale, every
// effector model's content (links, DOFs, capsules, collision meshes, roles, postures), the
// generator's options and kGraspGeneratorVersion. An entry is written atomically (temporary
// and rename); one that cannot be read or parsed is regenerated and rewritten; a folder that
// cannot be written only costs a warning (the set is still used).
//
// Only app/ code: reads and writes files. The generator itself stays pure in planner/.

#include <filesystem>
#include <string>
#include <vector>

#include "app/diagnostic.hpp"
#include "planner/collision/triangle_mesh.hpp"
#include "planner/manipulation/grasp.hpp"
#include "planner/manipulation/grasp_generator.hpp"

namespace intent::app {

class ModelCache;
struct Shot;

// The cache folder: $XDG_CACHE_HOME/intent/grasps when XDG_CACHE_HOME is set to an absolute
// path (the XDG rule), else $HOME/.cache/intent/grasps; empty when neither is known.
std::filesystem::path graspCacheFolder();

// The cache key (64 hex digits) of a generated set.
std::string graspCacheKey(const planner::TriangleMesh& object_mesh, double scale,
                          const std::vector<planner::GeneratorEffector>& effectors,
                          const planner::GraspGeneratorOptions& options);

// The effectors of the shot's actors that may act on an object: each human's hands (the
// sides of its `arms`, from the rig file beside its model, scaled with the actor) and each
// robot's gripper (its URDF's finger joints), the first actor that offers an effector name
// providing it. `skipped` (optional) receives why an actor offers none (no rig file).
std::vector<planner::GeneratorEffector> shotEffectors(const Shot& shot, ModelCache& cache,
                                                      std::vector<std::string>* skipped = nullptr);

// Where an auto set came from.
enum class AutoGraspSource { kGenerated, kCache };

struct AutoGraspSet {
  planner::GraspSet set;          // object = the object's name; made_for_scale = scale
  AutoGraspSource source = AutoGraspSource::kGenerated;
  std::filesystem::path cache_file;  // the entry read or written (empty: no cache folder)
  std::vector<std::string> warnings;  // cache problems (unwritable folder, corrupt entry)
  std::string summary;                // "kept/tried per family" of a generation, else empty
};

// The set for `object_mesh` (object frame, scaled by `scale`) and `effectors`: read from
// `cache_folder` when an entry for its key parses as a grasp file, else generated (and
// written there). An empty `cache_folder` generates without caching. Throws InputError at
// `where` when no grasp holds (the generator's reason).
AutoGraspSet autoGraspSet(const planner::TriangleMesh& object_mesh, const std::string& object_name,
                          const std::string& asset_name, double scale,
                          const std::vector<planner::GeneratorEffector>& effectors,
                          const std::filesystem::path& cache_folder,
                          const SourceLocation& where,
                          const planner::GraspGeneratorOptions& options = {});

}  // namespace intent::app
