#pragma once
// The grasp-set reader: a grasp file (docs/grasp-sets.md, "Schema") -> planner::GraspSet,
// validated completely against the schema and against the scene that will use it. Every
// error is InputError at FILE:LINE:COL inside the grasp file.
//
// What the scene offers is given as a GraspEffectorCatalogue: for each effector name
// (left_hand, right_hand, gripper) the arms that end in it, each with its finger DOFs and
// limits. The task-script compiler builds it from the actors (a human's arms from its rig
// file, a robot's gripper from its URDF's finger joints).
//
// Plain functions over plain values; thread-safe.

#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "app/diagnostic.hpp"
#include "app/rig_file.hpp"
#include "app/urdf.hpp"
#include "planner/manipulation/grasp.hpp"

namespace intent::app {

// The effector names a grasp file may use.
const std::vector<std::string>& graspEffectorNames();

// The 19 side-less finger keys of a humanoid hand (docs/grasp-sets.md), used for hands of
// humans whose asset ships no rig file.
const std::vector<std::string>& standardHandPostureKeys();

// One arm of the scene that ends in an effector.
struct EffectorArm {
  std::string description;  // "the left arm of actor 'human'", for messages
  std::string source;       // where its fingers are defined ("human.rig.yaml", "arm6.urdf")
  std::vector<std::string> finger_keys;  // the finger DOFs a grasp must give, exactly these
  std::vector<double> finger_min;        // lower limit per key [rad or m]; -inf = unknown
  std::vector<double> finger_max;        // upper limit per key [rad or m]; +inf = unknown
  std::vector<std::string> postures;     // named postures it knows; empty = any name is accepted
};

// What the scene offers grasps: effector name -> the arms that end in it.
struct GraspEffectorCatalogue {
  std::map<std::string, std::vector<EffectorArm>> arms;
};

// The `side` ("left"/"right") arm of human `actor`: its hand's posture keys, their limits and
// the postures from `rig`; without a rig, the standard 19 keys with unknown limits.
EffectorArm humanHandArm(const std::string& actor, const std::string& side, const RigFile* rig);

// The gripper of robot `actor`: the URDF's finger joints with their limits.
EffectorArm robotGripperArm(const std::string& actor, const UrdfRobot& robot);

// The gripper's finger joints: the movable joints off the chain from the root to link `tool`
// (the grasp files' gripper frame). None when the robot has no `tool` link.
std::vector<const UrdfJoint*> robotFingerJoints(const UrdfRobot& robot);

// A note for `intent check -v` that does not stop the script (grasps no arm can use).
struct GraspSetWarning {
  SourceLocation where;  // in the grasp file
  std::string message;
};

// A parsed grasp set with what the reader noticed.
struct GraspSetReading {
  planner::GraspSet set;                  // the grasps, ids == indices
  std::vector<GraspSetWarning> warnings;  // e.g. "12 grasps need a gripper; no robot"
  std::vector<int> usable;  // ids of the grasps every effector of which has an arm here
};

// Reads the grasp file `path` (named in messages as given) for `scene`. Throws InputError.
GraspSetReading readGraspSet(const std::filesystem::path& path,
                             const GraspEffectorCatalogue& scene);

// Parses grasp-file text named `file`. Throws InputError.
GraspSetReading parseGraspSet(std::string_view text, const std::string& file,
                              const GraspEffectorCatalogue& scene);

// Quaternions must have |norm - 1| <= this (see grasp_set_reader.cpp for why).
inline constexpr double kGraspQuaternionNormTolerance = 1e-4;
// Finger values may pass a joint limit by at most this [rad or m] (4-decimal rounding).
inline constexpr double kGraspFingerLimitSlack = 1e-4;

}  // namespace intent::app
