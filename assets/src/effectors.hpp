#pragma once
// The effectors grasps are made with (docs/grasp-sets.md "Collision shapes"): the human hand as
// a kinematic tree of its bones with collision capsules taken from the hand's own surface
// primitives (human_shape.hpp), not fitted to vertices, and the arm6 gripper's palm and
// fingers with their collision meshes. The rig file writes the same hand capsules, so the
// grasp check of tests/app/assets sees exactly this hand.
//
// Hand capsules, bone frame at rest: a phalanx or thumb bone's capped cone becomes the capsule
// on its axis with the cone's larger radius (it contains the cone; at most 0.9 mm wider at the
// thin end). The palm, a rounded box 80 x 94 x 26 mm, becomes kPalmCapsules capsules of its
// half thickness laid side by side along the finger direction: their union spans the box's
// extents, and between neighbouring axes its flat faces sag by at most 0.8 mm.

#include <string>
#include <vector>

#include "assets/src/skeleton.hpp"
#include "planner/manipulation/grasp_effector.hpp"

namespace intent::assets {

inline constexpr int kPalmCapsules = 7;

// The collision capsules of a hand bone (palm, thumb or finger bone of either side) in its bone
// frame at rest; empty for other bones.
std::vector<planner::Capsule> handBoneCapsules(const Skeleton& skeleton, const std::string& bone);

// One hand (the hand bone and its descendants, finger DOFs by posture key; the effector frame is
// the hand bone's frame).
planner::EffectorModel handEffector(const Skeleton& skeleton, Side side);

// The gripper (palm, finger1..3 with finger1_joint..finger3_joint; effector frame = "tool").
planner::EffectorModel gripperEffector();

}  // namespace intent::assets
