#pragma once
// The planning world of a shot: LoadedShot -> planner::ManipulationProblem (DESIGN.md "The flow
// of one shot"). Props become obstacles (their meshes placed, with their top heights for
// supports); the seat prop of a seated actor travels with the actor's torso (the swivel chair
// turns with it); humans become the seated HumanBody built from their skinned asset
// (buildHumanActor, app/human_model.hpp: the skeleton the renderer poses), robots their URDF tree with the arm
// chain to the tool link, the gripper's finger joints and the URDF collision meshes; objects
// their meshes, grasp sets and initial poses; sites frames on actor links, props or the world;
// tasks TaskGoals. Conventions: docs/plan-format.md "The planning world".

#include <string>

#include "app/loaded_shot.hpp"
#include "planner/manipulation/problem.hpp"

namespace intent::app {

// The manipulation problem of a loaded shot. Grasp poses are in the effector links' frames
// (a human's hand bones, a robot's tool link: PlanArm::effector_link), used as given.
// Throws InputError (located at the script entry) for scene content the planner cannot take:
// a robot without a tool link, a site on a bone or link the actor does not have.
planner::ManipulationProblem buildManipulationProblem(const LoadedShot& loaded);

}  // namespace intent::app
