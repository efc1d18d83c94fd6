#pragma once
// The seated human: a VRM-named skeleton with 7-DOF arms and 19-DOF hands (Koga et al.
// 1994, §4: "each hand has 19 degrees of freedom"), a smooth clothed skin polygonised from
// a union of capsules and ellipsoids, and skin weights from distances to bone segments.
// Proportions follow Winter's segment fractions of stature (REFERENCE §2).
// All coordinates are the model frame: Z up, X forward (the way the person faces), Y to
// the person's left, metres, origin on the floor under the chair's swivel axis.
// Plain values and pure functions; single-threaded.
//   skeleton.hpp       bones, DOFs, forward kinematics
//   hand_postures.hpp  named postures (pinch, palm, wraps) and hand contact geometry
//   human_layout.hpp   proportions and hand dimensions (internal)
//   sdf.hpp, human_shape.hpp  the body and hand surfaces as signed distance fields
//   skin_weights.hpp   skin weights; rig_writer.hpp  the rig file

#include <string>

#include "assets/src/hand_postures.hpp"
#include "assets/src/skeleton.hpp"

namespace intent::assets {

// Generates assets/human/human.glb and human.rig.yaml under `assets_dir`. Returns "" or an
// error; `report` receives one line of statistics per file.
std::string generateHuman(const std::string& assets_dir, std::string& report);

}  // namespace intent::assets
