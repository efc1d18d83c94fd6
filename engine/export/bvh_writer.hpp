#pragma once
// BVH export of one skeleton's motion (REFERENCE §8; docs/export.md): HIERARCHY from the
// model's node graph (the skin joints and their ancestors), MOTION with one line per frame.
// BVH has offsets only, no rest rotations: every joint's BVH frame is aligned with the world
// axes at rest, its OFFSET is the rest position relative to its parent, and each frame's
// rotation is the joint's world rotation relative to its rest (composed back to local). Root
// position and ZXY Euler angles in degrees; metres; Y up (Blender's default BVH import
// settings: forward -Z, up Y, scale 1). Only rotations are carried below the root: animated
// translations of non-root joints are not representable and are dropped.

#include <filesystem>
#include <vector>

#include "engine/animation/animation.hpp"
#include "engine/assets/model.hpp"

namespace intent::engine {

// Writes instance `instance` of the shot (a skinned model) to `file` atomically. Throws
// std::invalid_argument when the instance has no skin or the tracks do not fit it,
// std::filesystem::filesystem_error when the file cannot be written.
void writeBvh(const std::filesystem::path& file, const std::vector<Model>& models,
              const std::vector<ShotInstance>& instances, int instance, const Animation& animation);

// World (Z-up) transforms of every node of an instance's model at frame index `frame`
// (0-based), with the animation's tracks applied: the shared reference both exporters and
// their tests compose transforms with.
std::vector<Eigen::Affine3f> animatedNodeWorld(const std::vector<Model>& models,
                                               const std::vector<ShotInstance>& instances,
                                               int instance, const Animation& animation, int frame);

// The instance's placement at frame index `frame` (its node -1 track, else world_from_model).
Eigen::Affine3f animatedPlacement(const std::vector<ShotInstance>& instances, int instance,
                                  const Animation& animation, int frame);

}  // namespace intent::engine
