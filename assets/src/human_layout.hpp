#pragma once
// The human's proportions and hand layout (internal to the generator): stature, the left arm's
// joints (the right is the mirror image), the finger, thumb and palm dimensions that the
// skeleton, the hand surface, the postures and the collision shapes are all built from.
// Left hand, offsets from the wrist, palm down, fingers along +Y; model frame (human.hpp).

#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

#include "assets/src/skeleton.hpp"

namespace intent::assets::human_layout {

using Eigen::Vector3d;
inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kStature = 1.75;  // metres

// Mirror across the sagittal plane (y -> -y).
inline Vector3d mirror(const Vector3d& v) {
  return {v.x(), -v.y(), v.z()};
}
// Mirror of a rotation axis (a pseudo-vector): -M a, so equal angles give mirrored motion.
inline Vector3d mirrorAxis(const Vector3d& a) {
  return -mirror(a);
}

inline std::string sideName(Side s) {
  return s == Side::kLeft ? "left" : "right";
}
inline std::string capitalised(std::string s) {
  s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// Hand layout (left hand, offsets from the wrist, palm down, fingers along +Y).
struct FingerLayout {
  const char* name;
  Vector3d knuckle;  // MCP joint offset from the wrist
  double splay_deg;  // rotation of the rest direction towards the thumb (+X)
  double length[3];  // proximal, intermediate, distal phalanx, metres
  double radius[4];  // at MCP, PIP, DIP, tip
};
inline const FingerLayout kFingers[4] = {
    {"index", {0.027, 0.094, -0.002}, 6.0, {0.045, 0.026, 0.021}, {0.0094, 0.0086, 0.0078, 0.0070}},
    {"middle", {0.008, 0.094, 0.000}, 1.0, {0.047, 0.028, 0.021}, {0.0097, 0.0088, 0.0080, 0.0071}},
    {"ring",
     {-0.011, 0.089, -0.002},
     -5.0,
     {0.043, 0.027, 0.020},
     {0.0092, 0.0083, 0.0075, 0.0067}},
    {"little",
     {-0.029, 0.081, -0.005},
     -12.0,
     {0.034, 0.021, 0.019},
     {0.0082, 0.0074, 0.0068, 0.0060}},
};
inline const Vector3d kThumbBase(0.024, 0.032, -0.014);
inline const Vector3d kThumbDir = Vector3d(0.60, 0.75, -0.26).normalized();
inline constexpr double kThumbLength[3] = {0.050, 0.036, 0.030};
inline constexpr double kThumbRadius[4] = {0.0135, 0.0115, 0.0105, 0.0088};
// Palm: a rounded box (centre offset from the wrist, half extents).
inline const Vector3d kPalmCentre(0.0, 0.050, -0.004);
inline const Vector3d kPalmHalf(0.040, 0.047, 0.013);

inline Vector3d fingerDir(double splay_deg) {
  return {std::sin(splay_deg * kDeg), std::cos(splay_deg * kDeg), 0.0};
}

// Joint positions of the left side (right = mirror), model frame.
inline const Vector3d kShoulderJoint(-0.025, 0.185, 1.06);
inline constexpr double kUpperArm = 0.186 * kStature;  // 0.3255 m (Winter)
inline constexpr double kForearm = 0.146 * kStature;   // 0.2555 m (Winter)
inline Vector3d elbowJoint() {
  return kShoulderJoint + Vector3d(0, kUpperArm, 0);
}
inline Vector3d wristJoint() {
  return elbowJoint() + Vector3d(0, kForearm, 0);
}

}  // namespace intent::assets::human_layout
