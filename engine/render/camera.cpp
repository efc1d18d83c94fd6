#include "engine/render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace intent::engine {

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f forward = (look_at - position).normalized();
  // World Z is up, unless the camera looks straight along it.
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  if (std::abs(forward.dot(up)) > 0.999f) up = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f right = forward.cross(up).normalized();
  const Eigen::Vector3f true_up = right.cross(forward);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = true_up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(position);
  m(1, 3) = -true_up.dot(position);
  m(2, 3) = forward.dot(position);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float f = 1.0f / std::tan(vertical_fov_rad / 2);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1;
  return m;
}

Camera frameBounds(const Eigen::AlignedBox3f& bounds, float aspect,
                   const Eigen::Vector3f& direction, float vertical_fov_rad) {
  Camera camera;
  camera.vertical_fov_rad = vertical_fov_rad;
  const Eigen::Vector3f centre = bounds.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Zero())
                                                  : Eigen::Vector3f(bounds.center());
  const float radius = bounds.isEmpty() ? 1.0f : std::max(0.5f * bounds.diagonal().norm(), 0.05f);
  // The narrower of the two fields of view decides the distance.
  const float horizontal = 2 * std::atan(std::tan(vertical_fov_rad / 2) * aspect);
  const float half_fov = 0.5f * std::min(vertical_fov_rad, horizontal);
  const float distance = 1.08f * radius / std::sin(half_fov);
  camera.look_at = centre;
  camera.position = centre + direction.normalized() * distance;
  camera.near_m = std::max(0.01f, distance - 4 * radius);
  camera.far_m = distance + 40 * radius;
  return camera;
}

}  // namespace intent::engine
