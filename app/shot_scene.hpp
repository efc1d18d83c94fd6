#pragma once
// The renderable scene of a compiled shot: every model loaded (props, humanoid actors, each
// visual of each robot link, objects) and placed at its rest - the list of engine::Model and
// engine::ShotInstance that an engine::Animation's tracks index (DESIGN.md "The flow of one
// shot"). Produced once per command, before anything is written; read by render and bind.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "app/loaded_shot.hpp"
#include "app/shot.hpp"
#include "engine/animation/animation.hpp"
#include "engine/assets/model.hpp"
#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::app {

// One URDF robot's links as shot instances, with what forward kinematics needs to move them.
struct RobotInstances {
  std::string actor;            // the actor's name
  planner::KinematicTree tree;  // from the URDF
  Eigen::VectorXd rest_q;       // the configuration the instances are placed at
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  struct Visual {
    int instance = -1;  // into ShotScene::instances
    int link = -1;      // tree link index
    Eigen::Isometry3d link_from_visual = Eigen::Isometry3d::Identity();  // the URDF origin
  };
  std::vector<Visual> visuals;
};

// Models and their placements, indexable by the Animation.
struct ShotScene {
  std::vector<engine::Model> models;            // one per instance (instance i uses models[i])
  std::vector<engine::ShotInstance> instances;  // names: prop/actor/object names, "ROBOT/LINK"
  std::vector<RobotInstances> robots;

  // Index of the instance called `name`, or -1.
  int find(const std::string& name) const;
};

// Loads every model of `shot` (throwing InputError that names the script entry and the
// loader's reason) and places it: props and humanoids where the script says, robot links by
// forward kinematics at the rest configuration (the script's joint values, else zero, clamped
// into the limits), objects on their support (lifted onto the prop's top when the script left
// the height open).
ShotScene loadShotScene(const Shot& shot);

// The same scene over assets already loaded (issue 13: each asset is read once per run): the
// LoadedShot's models (copied), its parsed URDFs, and its objects at their resolved initial
// poses - the poses the planner starts from. Only robot link visuals are read here (the
// LoadedShot holds their collision meshes, not their visuals).
ShotScene loadShotScene(const LoadedShot& loaded);

}  // namespace intent::app
