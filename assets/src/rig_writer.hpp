#pragma once
// The rig file (assets/human/human.rig.yaml, docs/assets.md): the bones with their DOFs and
// limits, a collision capsule per bone fitted to the vertices it weights most, the named
// postures, the hands' contact geometry and the sites (where worn glasses sit).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "assets/src/scene_writer.hpp"
#include "assets/src/skeleton.hpp"

namespace intent::assets {

// The text of the rig file for the skinned mesh (vertex positions and their weights, joint
// indices into sk.bones); dof_count receives the number of DOFs written.
std::string rigFileText(const Skeleton& sk, const std::vector<Eigen::Vector3d>& positions,
                        const std::vector<VertexWeights>& weights, int& dof_count);

}  // namespace intent::assets
