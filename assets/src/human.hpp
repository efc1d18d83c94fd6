#pragma once
// The seated human: a VRM-named skeleton with 7-DOF arms and 19-DOF hands (Koga et al.
// 1994, §4: "each hand has 19 degrees of freedom"), a smooth clothed skin polygonised from
// a union of capsules and ellipsoids, and skin weights from distances to bone segments.
// Proportions follow Winter's segment fractions of stature (REFERENCE §2).
// All coordinates are the model frame: Z up, X forward (the way the person faces), Y to
// the person's left, metres, origin on the floor under the chair's swivel axis.
// Plain values and pure functions; single-threaded.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "assets/src/scene_writer.hpp"

namespace intent::assets {

// One rotational degree of freedom of a bone, about an axis fixed in the bone's frame.
struct DofDef {
  std::string name;         // e.g. "flexion"; finger DOFs use the posture key instead
  Eigen::Vector3d axis;     // unit, bone frame (= model axes at rest: rest rotations are identity)
  double min_rad = 0.0;     // lower limit
  double max_rad = 0.0;     // upper limit
  std::string posture_key;  // for finger DOFs: the key in a hand posture ("indexSpread")
};

// One bone: VRM humanoid name, parent, rest head/tail and DOFs (applied in order).
struct BoneDef {
  std::string name;          // VRM 1.0 humanoid bone name
  int parent = -1;           // index into Skeleton::bones
  Eigen::Vector3d head;      // rest joint position, model frame
  Eigen::Vector3d tail;      // rest end point (child joint or tip), model frame
  std::vector<DofDef> dofs;  // empty = rigid with its parent
};

// The whole skeleton; parents precede children.
struct Skeleton {
  std::vector<BoneDef> bones;
  // Index of a bone by name, or -1.
  int find(const std::string& name) const;
};

// Hand side.
enum class Side { kLeft, kRight };

// The 19 finger DOF keys of one hand, side-less ("thumbMetacarpal", ..., "littleDistal").
const std::vector<std::string>& handPostureKeys();

// A hand posture: radians per handPostureKeys() entry (missing keys = 0).
using HandPosture = std::map<std::string, double>;

// Builds the skeleton (stature 1.75 m, seated, arms out to the sides, palms down).
Skeleton makeSkeleton();

// World (model-frame) transform of every bone for the given joint values (bone name ->
// values in DOF order). Bones absent from `q` stay at rest.
std::vector<Eigen::Isometry3d> poseSkeleton(const Skeleton& skeleton,
                                            const std::map<std::string, std::vector<double>>& q);
// Sets the finger DOFs of one hand in a joint-value map from a posture.
void applyHandPosture(const Skeleton& skeleton, Side side, const HandPosture& posture,
                      std::map<std::string, std::vector<double>>& q);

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

// Generates assets/human/human.glb and human.rig.yaml under `assets_dir`. Returns "" or an
// error; `report` receives one line of statistics per file.
std::string generateHuman(const std::string& assets_dir, std::string& report);

}  // namespace intent::assets
