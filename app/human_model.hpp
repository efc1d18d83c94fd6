#pragma once
// The planner's human built from a skinned humanoid asset (issue 9, "The human, built from the
// asset"; docs/kinematics.md "The human built from its asset"): segment lengths and shoulder
// frames from the skeleton's joint centres, finger chains from the finger bones, the swivel
// axis from the seat prop, collision capsules from the rig file (or fitted to the vertices each
// bone weights most), and the binding that poses the skeleton from planner joint values.
//
// Frames (one place for all of them):
//   model frame   X forward, Y left, Z up (engine::loadModel's Z-up model space);
//   torso frame   x right, y forward, z up (planner HumanBody "torso"; origin on the swivel
//                 axis at seat height): torso_from_model = Rz(-90 deg) about the model's Z;
//   bone frame    the rig's hand-bone (any bone's) frame: origin at the bone's head, axes = the
//                 model axes at rest, moving rigidly with the bone's node (grasp files'
//                 left_hand/right_hand poses are in this frame);
//   hand link     the IK's hand frame (planner HumanArm hand link): origin the wrist centre,
//                 fingers along -z, palm towards -x (right hand; +x left), thumb side +y.
// hand_link_from_bone is HumanBody::handFromEffector(side) (a rotation).
//
// Values here are plain and immutable once built; share them read-only between threads.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/rig_file.hpp"
#include "app/shot.hpp"
#include "engine/assets/model.hpp"
#include "planner/kinematics/human_body.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::app {

// One model node driven by a link of the planner's human: at every configuration q
// model_from_node = model_from_torso * torso_from_link(q) * link_from_node.
struct BoundBone {
  std::string bone;  // VRM humanoid name ("rightUpperArm")
  int node = -1;     // node index in the engine::Model
  int link = -1;     // link index in HumanBody::tree()
  Eigen::Isometry3d link_from_node = Eigen::Isometry3d::Identity();  // constant
};

// The chair the human sits on, when it is a prop with a turning node.
struct SeatBinding {
  std::string prop;  // the seat prop's name (ActorSpec::seat_prop)
  int node = -1;     // its turning node ("swivel"); -1 = the whole prop turns
  Eigen::Vector3d axis_in_node = Eigen::Vector3d::UnitZ();  // swivel axis, that node's frame
};

// How the planner's human maps onto one skinned model (the binding). Built by buildHumanActor;
// read by poseHuman, humanWorldFromModel and app::bind.
struct HumanRig {
  std::shared_ptr<const planner::HumanBody> body;  // the planner's human (shared with ActorModel)
  Eigen::Isometry3d world_from_seat = Eigen::Isometry3d::Identity();   // tree root placement
  Eigen::Isometry3d torso_from_model = Eigen::Isometry3d::Identity();  // constant
  std::vector<BoundBone> bones;     // the moving bones, in model node order (parents first)
  int hand_node[2] = {-1, -1};      // hand bone node per side (ArmSide order: right, left)
  Eigen::VectorXd bind_q;           // body configuration that reproduces the rest pose
  std::optional<SeatBinding> seat;  // the chair prop that turns with the swivel
  bool from_rig_file = false;       // capsules and finger DOFs came from the rig file
  // The bones' uniform world scale at rest: the model's import scaling (its file's unit times
  // the actor's `scale`); posed bones keep it, so the skin scales with the skeleton.
  double bone_scale = 1.0;
};

// Options for building the human.
struct HumanActorOptions {
  bool use_rig_file = true;  // false: ignore <model>.rig.yaml (fit capsules, infer finger DOFs)
};

// The planner pieces and the binding of one human actor.
struct HumanActor {
  planner::ActorModel model;  // info, human, world_from_base, links, rest_q, contact_links
  HumanRig rig;               // for posing the skeleton (renderer, exporter, tests)
  // Every bone's collision capsule on its link (HumanBody tree link frame), by bone name.
  std::vector<std::pair<std::string, planner::LinkCapsule>> capsules;
  // Pairs of link bodies (model.links mesh names) that touch at the rest pose or whose bones
  // are parent and child: for CollisionWorldSpec::always_allowed.
  std::vector<std::pair<std::string, std::string>> allowed_self_contacts;
};

// Builds the planner's human from `actor` (a humanoid: ActorSpec::asset) and its loaded model.
// `seat` is the prop named by actor.seat_prop (nullptr: none; its model, when given as
// seat_model, supplies the turning node). Reads the rig file beside the asset unless
// options.use_rig_file is false. Throws InputError at actor.where for a skeleton that lacks a
// bone the planner needs (naming it and the bones map entry that would supply it), a rest name
// the rig does not know, or a rest list of the wrong length.
HumanActor buildHumanActor(const ActorSpec& actor, const engine::Model& model,
                           const PropSpec* seat = nullptr,
                           const engine::Model* seat_model = nullptr,
                           const HumanActorOptions& options = {});

// The named rest postures of a human ("arms_out" = the asset's rest pose: upper arms out to the
// sides; "arms_down" = the arms hanging beside the body), for `check` and did-you-mean.
const std::vector<std::string>& humanRestNames();

// world_from_model of the human's model at body configuration q (the swivel turns it).
Eigen::Isometry3d humanWorldFromModel(const HumanRig& rig, const Eigen::VectorXd& q);

// The local (parent-from-node) transform of every bound bone at body configuration q, in
// rig.bones order: what app::bind writes into the animation and poseHuman into a Pose.
std::vector<Eigen::Affine3f> humanBoneLocals(const HumanRig& rig, const engine::Model& model,
                                             const Eigen::VectorXd& q);

// Sets the local transforms of every bound bone of `pose` for body configuration q.
void poseHuman(const HumanRig& rig, const engine::Model& model, const Eigen::VectorXd& q,
               engine::Pose& pose);

// The planner torso frame in the model frame: x right = model -Y, y forward = model X, z up.
Eigen::Matrix3d modelFromTorsoRotation();

}  // namespace intent::app
