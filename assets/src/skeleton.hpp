#pragma once
// The seated human's skeleton: VRM-named bones with 7-DOF arms and 19-DOF hands (Koga et al.
// 1994, §4: "each hand has 19 degrees of freedom"), rest joints from Winter's segment fractions
// of stature (REFERENCE §2), and forward kinematics. Model frame: Z up, X forward (the way the
// person faces), Y to the person's left, metres, origin on the floor under the chair's swivel
// axis. Plain values and pure functions.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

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

}  // namespace intent::assets
