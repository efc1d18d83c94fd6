#pragma once
// Polygonising a signed distance field with Surface Nets (Gibson 1998, "Constrained
// Elastic Surface Nets"; the naive dual variant): one vertex per grid cell the surface
// crosses, one quad per crossed grid edge, vertices projected onto the zero level set
// along the gradient. Produces a closed, smooth, evenly sampled mesh. Pure function.

#include <Eigen/Core>
#include <functional>

#include "assets/src/mesh.hpp"

namespace intent::assets {

// A signed distance (negative inside), metres.
using DistanceField = std::function<double(const Eigen::Vector3d&)>;

// The box and spacing of the sampling grid.
struct GridSpec {
  Eigen::Vector3d min_corner = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector3d max_corner = Eigen::Vector3d::Ones();  // metres
  double spacing_m = 0.01;                               // cell edge length
};

// Polygonises the zero level set of `field` inside `grid`. Normals are the field's gradient.
Mesh polygonise(const DistanceField& field, const GridSpec& grid);

}  // namespace intent::assets
