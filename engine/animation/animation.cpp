#include "engine/animation/animation.hpp"

namespace intent::engine {

Eigen::Affine3f TransformSample::matrix() const {
  Eigen::Affine3f m = Eigen::Affine3f::Identity();
  m.translate(translation);
  m.rotate(rotation);
  m.scale(scale);
  return m;
}

}  // namespace intent::engine
