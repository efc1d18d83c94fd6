#pragma once
// A compiled task script: everything the engine and the planner need, as plain values.
// app::compileTaskScript (YAML -> Shot) is the only producer; the render, plan and export
// commands are the consumers. Paths are absolute (resolved against the script's folder);
// lengths in metres, angles in radians; poses are world-from-body, Z up.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/diagnostic.hpp"
#include "planner/manipulation/grasp.hpp"
#include "planner/motion/timing_settings.hpp"

namespace intent::app {

class ModelCache;  // app/model_cache.hpp
struct UrdfRobot;  // app/urdf.hpp

// A static prop: a mesh placed in the world (table, chair, wall).
struct PropSpec {
  std::string name;
  std::filesystem::path asset;  // .glb/.gltf/.obj/... read by assimp
  Eigen::Isometry3d world_from_prop = Eigen::Isometry3d::Identity();
  SourceLocation where;                // the YAML entry, for later errors
  std::optional<double> top_height_m;  // its top surface above its origin [m] (after scale)
  // The script's `scale`/`units`, per axis of the model's Z-up frame, on top of the file's own
  // unit (engine::ImportOptions::scale): every consumer loads the model with it.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounding-box size after scaling [m]
};

// An actor: a skinned humanoid (asset) or a URDF robot (urdf), exactly one of the two.
struct ActorSpec {
  std::string name;
  std::filesystem::path asset;  // skinned humanoid .glb; empty for robots
  std::filesystem::path urdf;   // robot description; empty for humans
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  bool swivel_seat = false;       // seated on a swivel chair that turns
  std::vector<std::string> arms;  // "left", "right" for humans
  std::string rest = "arms_out";  // named non-obstructive configuration
  SourceLocation where;
  // Explicit rest posture; empty = `rest`. Robots: one value per movable URDF joint in file
  // order (revolute [rad], prismatic [m]). Humans: the rig's 7 arm DOFs (upper arm, lower
  // arm, hand, in the rig's DOF order) per arm of `arms`, in that order [rad].
  std::vector<double> rest_joints_rad;
  // Robots: the joint values of the named `rest` configuration (<urdf>.limits.yaml
  // named_configurations), by joint name; joints it does not name, and `home`, are 0.
  std::map<std::string, double> rest_named_joints;
  // Robots: the URDF as the compiler parsed it, so later stages do not parse it again.
  std::shared_ptr<const UrdfRobot> robot;
  std::string seat_prop;                          // the prop it sits on; empty if none
  double scale = 1.0;  // humans: uniform `scale`/`units` (model and rig file alike); robots 1
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // humans: bounding-box size [m]
  std::map<std::string, std::string> bone_names;  // humanoid (VRM) name -> asset bone
};

// A movable object with its grasp set and initial placement.
struct ObjectSpec {
  std::string name;
  std::filesystem::path asset;
  std::filesystem::path grasps;  // grasp-set YAML (docs/grasp-sets.md); empty when generated
  // `grasps: auto`, or no `grasps` key (docs/task-scripts.md): the set is generated for the
  // scene's hands and grippers when the shot is loaded (app/auto_grasps.hpp), if a task acts
  // on the object. grasps_where: the `grasps` value, else the object's entry.
  bool grasps_auto = false;
  bool grasps_unstated = false;  // auto because the entry has no `grasps` key (a note says so)
  SourceLocation grasps_where;
  // The grasp set read from `grasps` and validated against the scene's arms (empty when the
  // object has none): later stages use it and never re-read the file.
  planner::GraspSet grasp_set;
  std::vector<int> usable_grasps;  // ids of the grasps every effector of which has an arm here
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();
  std::string support;  // prop it rests on; empty if posed freely
  SourceLocation where;
  // Placement on a support (`on: {surface, at, yaw}`), in the support prop's frame. When the prop
  // states `top`, world_from_object is complete; otherwise its z is the prop origin's and the
  // consumer lifts it onto the top surface from the prop's bounds (support_height_known false).
  Eigen::Vector2d support_xy_m = Eigen::Vector2d::Zero();  // on the surface, prop frame [m]
  double support_yaw_rad = 0.0;                            // about the surface normal
  bool support_height_known = true;                        // false: z still to be resolved
  // The script's uniform `scale`/`units` (a grasp set must not be sheared), on top of the
  // file's unit; its grasp set is in the scaled object frame.
  double scale = 1.0;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounding-box size after scaling [m]
};

// A named site: a point/frame on an actor's bone, on a prop, or fixed in the world.
struct SiteSpec {
  std::string name;
  std::string actor, bone, prop;  // at most one of actor+bone or prop
  Eigen::Isometry3d offset =
      Eigen::Isometry3d::Identity();  // parent-from-site (world-from-site if none)
  SourceLocation where;
};

// The shot camera. When absent, the renderer frames the scene bounds.
struct CameraSpec {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d look_at = Eigen::Vector3d::Zero();
  double vertical_fov_rad = 0.6981317;  // 40 degrees
};

// A task verb (the sentence's first word or words).
enum class TaskVerb { kPut, kMove, kGive, kPickUp, kPlace, kHold };

// Where `move X to POSE` takes the object, in the world frame.
struct GoalPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world position [m]
  std::optional<Eigen::Matrix3d> rotation;               // absent: keep the object's orientation
};

// One task, from a sentence (`put glasses on head`) or its map form ({put: glasses, on: head}).
// Names are checked against the scene when compiled: `object` is always an object;
// `target` is a site or prop (put), an actor (give), a prop (place), a site (move), else empty.
struct TaskSpec {
  TaskVerb verb = TaskVerb::kHold;
  std::string object;                      // the object acted on
  std::string target;                      // see above; empty when none
  std::optional<GoalPose> goal;            // move X to a literal pose
  std::optional<Eigen::Vector2d> at_xy_m;  // place ... at [x, y], prop frame [m]
  std::optional<double> yaw_rad;           // place ... yaw, about the normal
  std::string text;                        // canonical sentence, for reports
  SourceLocation where;
};

// Something `intent check -v` reports that does not make the script invalid.
struct ShotWarning {
  SourceLocation where;  // the file and place it is about
  std::string message;
};

// The whole compiled script.
struct Shot {
  // Every model file the compiler read (support tops, sizes); loadShot reads the rest
  // through it, so each file is imported once per run (app/model_cache.hpp).
  std::shared_ptr<ModelCache> models;
  std::string name;              // output base name (frames: name.####.png)
  std::filesystem::path script;  // absolute path of the task script
  double fps = 24.0;             // frames per second
  std::optional<CameraSpec> camera;
  std::vector<PropSpec> props;
  std::vector<ActorSpec> actors;
  std::vector<ObjectSpec> objects;
  std::vector<SiteSpec> sites;
  std::vector<TaskSpec> tasks;        // run in order
  std::vector<ShotWarning> warnings;  // printed by `intent check -v`
  // One-line notes every command that compiles the script prints (an object without `grasps`
  // whose set is generated).
  std::vector<ShotWarning> notes;
  // The script's `timing:` coefficients over docs/timing.md's defaults (fps and the objects'
  // widths are filled in by whoever times the plan: app::timingSettingsFor).
  planner::TimingSettings timing;
};

}  // namespace intent::app
