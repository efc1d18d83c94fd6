#pragma once
// The planning world of a shot: LoadedShot -> planner::ManipulationProblem (DESIGN.md "The flow
// of one shot"). Props become obstacles (their meshes placed, with their top heights for
// supports); the seat prop of a seated actor travels with the actor's torso (the swivel chair
// turns with it); humans become the seated HumanBody, robots their URDF tree with the arm
// chain to the tool link, the gripper's finger joints and the URDF collision meshes; objects
// their meshes, grasp sets and initial poses; sites frames on actor links, props or the world;
// tasks TaskGoals. Conventions: docs/plan-format.md "The planning world".

#include <string>

#include "app/loaded_shot.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::app {

// The manipulation problem of a loaded shot. Grasp poses are re-expressed for the effector
// links of the problem's trees (PlanArm::effector_link), so the planner uses them as given.
// Throws InputError (located at the script entry) for scene content the planner cannot take:
// a robot without a tool link, a site on a bone or link the actor does not have.
planner::ManipulationProblem buildManipulationProblem(const LoadedShot& loaded);

// Rotation from the asset rig's hand-bone frame (human.rig.yaml: axes = model axes at rest,
// the grasp files' left_hand/right_hand frames) into HumanBody's hand link frame (fingers along
// -z, thumb +y; palm -x right, +x left; docs/kinematics.md), for side "left" or "right".
Eigen::Matrix3d humanHandLinkFromRigHand(const std::string& side);

}  // namespace intent::app
