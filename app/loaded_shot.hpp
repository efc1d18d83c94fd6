#pragma once
// A compiled shot with its assets loaded once (issue 13: the compiler, planner and renderer
// must not each re-read them): every model file of the script read a single time through
// engine::loadModel, props' collision meshes and top heights, objects' meshes and resolved
// initial poses, URDF robots parsed with their collision meshes, grasp sets. The planning
// world (app/planning_world.hpp), the renderer and the exporter all take a LoadedShot.
//
// Ownership: owns the Shot and every loaded model (models are shared, read-only, between
// the entries that use the same file). Threading: immutable after loadShot; share freely.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/shot.hpp"
#include "app/urdf.hpp"
#include "engine/assets/model.hpp"
#include "planner/collision/triangle_mesh.hpp"
#include "planner/manipulation/grasp.hpp"

namespace intent::app {

// A prop of the shot with its model and collision mesh.
struct LoadedProp {
  std::shared_ptr<const engine::Model> model;  // as imported (Z up, metres)
  planner::TriangleMesh mesh;                  // every static mesh, prop frame, name = prop name
  double top_z_m = 0;                          // world height of its top surface
};

// A movable object with its model, collision mesh, initial pose and grasp set.
struct LoadedObject {
  std::shared_ptr<const engine::Model> model;
  planner::TriangleMesh mesh;  // object frame, name = object name
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // resolved: on its support
  planner::GraspSet grasps;  // the object's grasp set (docs/grasp-sets.md)
  // `grasps: auto` (app/auto_grasps.hpp): "generated" or "cache" (read from the grasp cache);
  // empty for a grasp file, or an auto object no task acts on (its set stays empty).
  std::string grasps_from;
  std::filesystem::path grasps_cache_file;  // the cache entry read or written; empty if none
};

// A URDF link's collision geometry as meshes in the link frame.
struct LoadedLinkGeometry {
  std::string link;            // URDF link name
  planner::TriangleMesh mesh;  // link frame (origin and scale applied)
};

// An actor: a skinned humanoid model, or a parsed URDF robot with its collision meshes.
struct LoadedActor {
  std::shared_ptr<const engine::Model> model;  // humans: the skinned model
  std::optional<UrdfRobot> robot;              // robots: the parsed URDF
  std::vector<LoadedLinkGeometry> collision;   // robots: one entry per collision shape
};

// The whole loaded shot; entries index like the Shot's lists.
struct LoadedShot {
  Shot shot;
  std::vector<LoadedProp> props;
  std::vector<LoadedActor> actors;
  std::vector<LoadedObject> objects;
  int models_read = 0;  // model files read from disk (each distinct file once)
  // Lines for the terminal ("FILE:LINE:COL: warning: ..."): problems with the grasp cache,
  // and what was generated. The commands print them.
  std::vector<std::string> notes;
};

// Loads every asset the shot names, each file once, before anything is written. Objects whose
// support height the script left open are lifted so their lowest point rests on the
// support's top. Objects with `grasps: auto` that a task acts on get their generated set
// (app/auto_grasps.hpp: from the grasp cache, else generated and cached). Throws InputError
// (located at the script entry) for unreadable assets.
LoadedShot loadShot(Shot shot);

// What the commands print on the terminal after loading (always, like errors): the script's
// notes (Shot::notes, "FILE:LINE:COL: note: ...") and the loader's (LoadedShot::notes).
std::vector<std::string> terminalNotes(const LoadedShot& loaded);

// The static (unskinned) meshes of `model`, posed at rest, as one triangle mesh in the model
// frame, scaled by `scale`.
planner::TriangleMesh staticMesh(const engine::Model& model, const std::string& name,
                                 const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace intent::app
