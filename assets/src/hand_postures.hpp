#pragma once
// The hand's named postures and contact geometry: the pinch solved so the thumb pad meets the
// index pad, power wraps from the chords of a cylinder, and where the palm and the pinch touch
// things in the hand bone's frame. Pure functions of the skeleton.

#include <Eigen/Geometry>
#include <map>
#include <string>

#include "assets/src/skeleton.hpp"

namespace intent::assets {

// Where a hand touches things, in its hand bone's frame, for a given posture.
struct HandContact {
  Eigen::Vector3d palm_point;   // centre of the palm surface
  Eigen::Vector3d palm_normal;  // outward from the palm
  Eigen::Vector3d finger_dir;   // from the wrist towards the middle fingertip (rest)
  Eigen::Vector3d pinch_point;  // between the thumb and index finger pads (pinch posture)
  Eigen::Matrix3d pinch_frame;  // columns: closing dir (thumb->index), wire dir, approach dir
  double pinch_gap_m = 0.0;     // distance between the two pad surfaces
};

// Named postures: "open", "pinch", "palm", "wrap_30mm", "fist".
std::map<std::string, HandPosture> namedPostures(const Skeleton& skeleton);
// A power grasp around a cylinder of `radius`: each phalanx a chord of the circle the finger
// axis follows; a joint's flexion is the mean of its two chords' angles (clamped to limits).
HandPosture wrapPosture(const Skeleton& skeleton, double radius);
// Contact geometry of the left or right hand (the right is the mirror of the left).
HandContact handContact(const Skeleton& skeleton, Side side);

}  // namespace intent::assets
