#pragma once
// Skin weights: inverse-distance weights (power 6) from a vertex to the segments of the bones
// near its owner bone (itself, two generations up and down, never siblings), the strongest four
// kept and normalised. Pure functions.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "assets/src/scene_writer.hpp"
#include "assets/src/skeleton.hpp"

namespace intent::assets {

// Segments that stand for a bone: head -> each child's head, or head -> tail for a leaf.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boneSegments(const Skeleton& sk, int bone);
// The four strongest (weight, joint) influences, ties to the lower joint, with those under 1%
// of the total dropped and the rest renormalised to sum to one.
VertexWeights strongestFour(std::vector<std::pair<double, int>> influences);
// The weights of a surface point p owned by bone `owner`; segs[b] = boneSegments(sk, b).
VertexWeights skinWeights(
    const Skeleton& sk, const Eigen::Vector3d& p, int owner,
    const std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>>& segs);

}  // namespace intent::assets
