#pragma once
// Pictures of the grasp sets for docs/grasp-sets.md: for each family of each prop, its first
// grasp drawn as the physical check sees it - the prop's mesh (grey) and the effector's collision
// shapes (the hand's rig capsules in skin colour, contact pads darker; the gripper's link
// meshes) - by a small depth-buffered orthographic rasteriser, written as PNG.
//   make_assets ASSETS_DIR --pictures OUT_DIR

#include <string>

namespace intent::assets {

// Writes OUT_DIR/<object>_<family>.png for every family of the grasp files in assets_dir.
std::string writeGraspPictures(const std::string& assets_dir, const std::string& out_dir,
                               std::string& report);

}  // namespace intent::assets
