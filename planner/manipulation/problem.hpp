#pragma once
// The manipulation problem: everything the manipulation planner needs, as plain values built
// by app/ from a compiled task script (DESIGN.md "The flow of one shot"). Immutable once
// built: the planner takes it by const reference and keeps its scratch elsewhere (STYLE.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/kinematics/human_body.hpp"
#include "planner/kinematics/kinematic_tree.hpp"
#include "planner/manipulation/grasp.hpp"
#include "planner/manipulation/plan.hpp"

namespace intent::planner {

// One actor: a seated human (HumanBody: swivel, two arms, two hands) or a robot (a tree
// with its arm chain and gripper), placed in the world, with its collision geometry.
struct ActorModel {
  PlanMechanism info;                               // name, kind, variables, arms
  std::shared_ptr<const HumanBody> human;           // set for humans (tree = human->tree())
  std::shared_ptr<const KinematicTree> robot_tree;  // set for robots (arm + gripper)
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();  // root placement
  std::vector<LinkGeometrySpec> links;  // collision geometry per link of the tree
  Eigen::VectorXd rest_q;               // the non-obstructive configuration (full q)
  // Per arm (PlanMechanism::arms order): links that may touch an object this arm holds
  // (palm and phalanges of a hand, the gripper's fingers).
  std::vector<std::vector<int>> contact_links;
  // Pairs of this actor's link bodies (LinkGeometrySpec mesh names) never checked against each
  // other: neighbours in the skeleton, or bodies that already touch at the rest pose.
  std::vector<std::pair<std::string, std::string>> self_contacts;
};

// A static prop as an obstacle; a support when it has a top.
struct ObstacleModel {
  std::string name;                                          // the prop's name
  TriangleMesh mesh;                                         // in the prop frame
  Eigen::Isometry3d world_from_prop = Eigen::Isometry3d::Identity();
  std::optional<double> top_z_m;                             // world height of its top surface
};

// A movable object.
struct ObjectModel {
  std::string name;                                                    // the object's name
  TriangleMesh mesh;                                                   // object frame (scaled)
  GraspSet grasps;                                                     // its grasp set
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();  // initial pose
  std::string support;                                                 // prop it rests on ("" none)
};

// A named site: a frame on an actor's link, or fixed in the world (actor < 0).
struct SiteModel {
  std::string name;
  int actor = -1;                                                 // index into actors, or -1
  int link = -1;                                                  // link of that actor's tree
  Eigen::Isometry3d parent_from_site = Eigen::Isometry3d::Identity();  // link- or world-from-site
};

// What one task asks for (the task language's verbs, docs/task-scripts.md).
struct TaskGoal {
  enum class Verb { kPut, kMove, kGive, kPickUp, kPlace, kHold };
  Verb verb = Verb::kHold;
  int object = -1;                          // index into objects
  int site = -1;                            // put/move: the target site, or -1
  int support = -1;                         // place/put on a prop: index into obstacles, or -1
  int receiver = -1;                        // give: index into actors, or -1
  std::optional<Eigen::Vector3d> position_m;  // move to a literal world position
  std::optional<Eigen::Matrix3d> rotation;    // with this orientation (absent: free)
  std::optional<Eigen::Vector2d> at_xy_m;     // place at, in the support prop's frame
  std::optional<double> yaw_rad;              // place with this yaw
  std::string text;                         // the sentence, for messages
};

// The whole problem.
struct ManipulationProblem {
  std::vector<ActorModel> actors;
  std::vector<ObstacleModel> obstacles;
  std::vector<ObjectModel> objects;
  std::vector<SiteModel> sites;
  std::vector<TaskGoal> tasks;  // run in order; the world carries over
};

}  // namespace intent::planner
