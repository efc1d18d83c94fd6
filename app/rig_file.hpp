#pragma once
// The humanoid rig file (`<model>.rig.yaml` beside a skinned model, e.g.
// assets/human/human.rig.yaml; written by make_assets, described in docs/assets.md): the
// skeleton at rest with each bone's rotational DOFs and joint limits, a collision capsule per
// bone, the named hand postures, the hands' contact geometry, sites on bones, the chair and the
// stature. app/ reads it once (errors are FILE:LINE:COL into the rig file) and hands plain
// values to the planner's human and to the grasp-set checks.
//
// Conventions of the file, kept as they are here: model frame Z up, X forward, metres; every
// bone's rest rotation is identity (bone axes are model axes at rest); DOF axes are in the
// bone's frame and apply in order, R(axis_1, q_1) R(axis_2, q_2) ... about the bone's head.
// Angles are stored in radians (the file's limits are degrees).
//
// RigFile is a plain value: no ownership beyond its members, safe to share read-only.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/diagnostic.hpp"

namespace intent::app {

// One rotational degree of freedom of a bone.
struct RigDof {
  std::string name;                                 // "flexion", "abduction", "spread", ...
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit rotation axis, bone frame
  double min_rad = 0.0;                             // lower joint limit [rad]
  double max_rad = 0.0;                             // upper joint limit [rad]
  std::string posture_key;  // side-less hand-posture key ("indexProximal"); empty if none
  SourceLocation where;     // the DOF's entry in the rig file
};

// A capsule: the points within `radius_m` of the segment a-b.
struct RigCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // segment end, bone frame at rest [m]
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // other segment end, bone frame at rest [m]
  double radius_m = 0.0;                        // [m], > 0
};

// One bone of the skeleton, at rest.
struct RigBone {
  std::string name;       // VRM humanoid bone name ("leftHand")
  std::string parent;     // parent bone's name; empty for the root
  int parent_index = -1;  // index of the parent in RigFile::bones; -1 for the root
  Eigen::Vector3d head = Eigen::Vector3d::Zero();  // joint centre, model frame at rest [m]
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();  // bone end, model frame at rest [m]
  std::vector<RigDof> dofs;                        // rotational DOFs in application order
  std::optional<RigCapsule> collision;             // collision capsule, if the bone has one
  SourceLocation where;                            // the bone's entry in the rig file
  // The hand's own shape where the file gives one (`capsules`: hand bones, several for the
  // palm), else empty; `collision` is then the coarser capsule fitted to the bone's vertices.
  std::vector<RigCapsule> collision_parts;
  // `skin: true`: the planner collides this bone as the skin triangles it weights most (the
  // head, where worn glasses sit millimetres off the skin) instead of its capsules.
  bool collision_skin = false;
};

// A named hand posture: a value for side-less finger keys (applies to either hand).
struct RigPosture {
  std::string name;                      // "pinch", "palm", "wrap_30mm", ...
  std::map<std::string, double> values;  // posture_key -> joint value [rad]
  SourceLocation where;                  // the posture's entry in the rig file
};

// The contact geometry of one hand, in its hand bone's frame.
struct RigHand {
  std::string side;                                        // "left" or "right"
  std::string bone;                                        // the hand bone ("leftHand")
  Eigen::Vector3d palm_point = Eigen::Vector3d::Zero();    // palm centre [m]
  Eigen::Vector3d palm_normal = Eigen::Vector3d::UnitZ();  // unit, out of the palm
  Eigen::Vector3d finger_dir = Eigen::Vector3d::UnitY();   // unit, along the fingers
  Eigen::Vector3d pinch_point = Eigen::Vector3d::Zero();   // between thumb and index pads [m]
  double pinch_gap_m = 0.0;  // pad gap in the pinch posture (< 0: overlap) [m]
  SourceLocation where;
};

// A named frame on a bone.
struct RigSite {
  std::string name;                                    // "glasses_worn"
  std::string bone;                                    // the bone it is on
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // bone frame at rest [m]
  SourceLocation where;
};

// The chair the rig sits on.
struct RigChair {
  std::filesystem::path asset;                             // resolved against the rig file's folder
  Eigen::Vector3d swivel_axis = Eigen::Vector3d::UnitZ();  // unit, model frame
  double seat_height_m = 0.0;                              // [m]
};

// A whole rig file.
struct RigFile {
  std::string file;                  // the rig file as named in messages
  std::filesystem::path model;       // the skinned model it describes (resolved)
  std::string frame;                 // (text) the model frame
  std::string rest_pose;             // (text) the rest pose
  std::string dof_order;             // (text) how several DOFs of a bone compose
  double stature_m = 0.0;            // standing height [m]
  std::optional<RigChair> chair;     // the chair, if it sits on one
  std::vector<RigBone> bones;        // parents before children
  std::vector<RigPosture> postures;  // in file order
  std::vector<RigHand> hands;        // left, right (those the file has)
  std::vector<RigSite> sites;        // in file order

  // The bone called `name`, or nullptr.
  const RigBone* findBone(std::string_view name) const;
  // Index of the bone called `name` in `bones`, or -1.
  int boneIndex(std::string_view name) const;
  // The posture called `name`, or nullptr.
  const RigPosture* findPosture(std::string_view name) const;
  // The hand of `side` ("left"/"right"), or nullptr.
  const RigHand* findHand(std::string_view side) const;
  // The site called `name`, or nullptr.
  const RigSite* findSite(std::string_view name) const;
  // Names of the postures, in file order.
  std::vector<std::string> postureNames() const;
  // The side-less posture keys of one hand's DOFs (bones of the `side` hand's subtree), in
  // skeleton order, each once.
  std::vector<std::string> postureKeys(std::string_view side) const;
  // The DOF of the `side` hand that `posture_key` drives, or nullptr.
  const RigDof* findPostureDof(std::string_view side, std::string_view posture_key) const;
  // The DOFs of an arm (upper arm, lower arm, hand of `side`), in that order: the arm's joint
  // variables as a rest list gives them.
  std::vector<const RigDof*> armDofs(std::string_view side) const;
  // True when bone `name` is `ancestor` or below it.
  bool isUnder(std::string_view name, std::string_view ancestor) const;
};

// Reads the rig file at `path` (named as the caller spelt it). Throws InputError at the
// offending node: unknown or missing keys, non-numbers, non-unit axes, min > max, unknown or
// later parents, duplicate names, postures with keys no DOF has or values outside limits.
RigFile readRigFile(const std::filesystem::path& path);

// Parses rig-file text named `file`; relative paths resolve against `folder`. Throws InputError.
RigFile parseRigFile(std::string_view text, const std::string& file,
                     const std::filesystem::path& folder);

// The rig scaled by `factor` (a human actor's uniform `scale`/`units`, issue 15), as its model is
// scaled at import: every length (bone heads and tails, capsules and their radii, the hands'
// palm and pinch points and pinch gap, sites, the chair's seat height, the stature) times
// `factor`; angles, limits, axes and directions unchanged. factor must be positive and finite
// (std::invalid_argument otherwise).
RigFile scaledRigFile(RigFile rig, double factor);

// The rig file that ships with a model (`human.glb` -> `human.rig.yaml` beside it), if any.
std::optional<std::filesystem::path> rigFileFor(const std::filesystem::path& model);

}  // namespace intent::app
