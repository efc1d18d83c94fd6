#pragma once
// A human rig's hand as a grasp-generator effector (app/ reads the rig file; the generator in
// planner/manipulation stays pure). Its own file so that the task-script compiler (which
// checks that `grasps: auto` has a hand to generate for) and its fuzz target need nothing of
// the `intent grasps` command.

#include <string>

#include "app/rig_file.hpp"
#include "planner/manipulation/grasp_generator.hpp"

namespace intent::app {

// One hand of a rig as a generator effector ("left_hand"/"right_hand"): the hand bone and its
// descendants, their posture-key DOFs and collision capsules (`capsules` where the rig gives
// them, else the fitted one), the roles by VRM bone names, the rig's hand contact geometry
// and its pinch and wrap postures. Throws InputError at the rig file when the hand has no
// finger bones with finger DOFs.
planner::GeneratorEffector rigHandEffector(const RigFile& rig, const std::string& side);

}  // namespace intent::app
