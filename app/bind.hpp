#pragma once
// app::bind (DESIGN.md "The flow of one shot"; issue 11 "Binding"): a timed planner::Motion ->
// the ONE engine::Animation that the renderer and the exporters consume, indexed by the
// ShotScene's instance list. Per frame: each human's model placement (turned by the swivel) and
// the local transforms of its bound bones (arms, hands, fingers; app/human_model), the seat
// prop's turning node, every robot link visual's placement (URDF forward kinematics) and every
// object's placement; grasp/release events with the holding bone or link.
//
// Plain functions over plain values; thread-safe.

#include <string>
#include <vector>

#include "app/human_model.hpp"
#include "app/loaded_shot.hpp"
#include "app/shot_scene.hpp"
#include "engine/animation/animation.hpp"
#include "planner/manipulation/problem.hpp"
#include "planner/motion/motion.hpp"

namespace intent::app {

// One humanoid actor's binding, by actor name.
struct HumanBindingEntry {
  std::string actor;  // the actor's name (= its ShotInstance name and PlanMechanism name)
  HumanRig rig;       // from buildHumanActor
};

// The bindings of every humanoid actor of a loaded shot (buildHumanActor with its seat prop).
std::vector<HumanBindingEntry> humanBindings(const LoadedShot& loaded);

// Binds `motion` (its mechanisms in problem.actors order, its objects in problem.objects
// order) to the scene's instances. Throws std::invalid_argument when the motion's
// configurations do not fit the mechanisms or a name has no instance.
engine::Animation bindMotion(const ShotScene& scene, const std::vector<HumanBindingEntry>& humans,
                             const planner::ManipulationProblem& problem,
                             const planner::Motion& motion);

// A transform as the animation stores it (translation, rotation, scale).
engine::TransformSample toSample(const Eigen::Affine3f& transform);

}  // namespace intent::app
