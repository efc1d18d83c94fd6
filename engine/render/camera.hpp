#pragma once
// A perspective camera in the Z-up world, and the default framing that fits a scene.

#include <Eigen/Geometry>

namespace intent::engine {

struct Camera {
  Eigen::Vector3f position{3.0f, -3.0f, 2.0f};  // [m]
  Eigen::Vector3f look_at{0.0f, 0.0f, 0.8f};    // [m]
  float vertical_fov_rad = 0.6981317f;          // 40 degrees
  float near_m = 0.05f;
  float far_m = 100.0f;

  // World -> camera (OpenGL convention: looking down -Z, +Y up on screen; world Z is up).
  Eigen::Matrix4f view() const;
  // Camera -> clip space for an image of `aspect` = width / height.
  Eigen::Matrix4f projection(float aspect) const;
};

// A camera looking at `bounds` from `direction` (from the target towards the camera),
// placed so the bounding sphere fits the image with a small margin; near/far cover it.
Camera frameBounds(const Eigen::AlignedBox3f& bounds, float aspect,
                   const Eigen::Vector3f& direction = Eigen::Vector3f(1.0f, -1.3f, 0.75f),
                   float vertical_fov_rad = 0.6981317f);

}  // namespace intent::engine
