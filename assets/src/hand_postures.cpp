#include "assets/src/hand_postures.hpp"

#include <algorithm>
#include <cmath>

#include "assets/src/human_layout.hpp"

namespace intent::assets {
namespace {

using namespace human_layout;
using Eigen::Matrix3d;

// Fingertip (distal tail) and the palmar pad normal of a finger chain in hand-bone coordinates.
struct Tip {
  Vector3d point, pad_normal;
};
Tip fingerTip(const Skeleton& sk, Side side, const HandPosture& posture,
              const std::string& finger) {
  std::map<std::string, std::vector<double>> q;
  applyHandPosture(sk, side, posture, q);
  const auto world = poseSkeleton(sk, q);
  const std::string s = sideName(side);
  const int hand = sk.find(s + "Hand");
  const int distal = sk.find(s + capitalised(finger) + "Distal");
  const Eigen::Isometry3d hand_from_distal =
      world[static_cast<std::size_t>(hand)].inverse() * world[static_cast<std::size_t>(distal)];
  const BoneDef& d = sk.bones[static_cast<std::size_t>(distal)];
  Tip t;
  t.point = hand_from_distal * (d.tail - d.head);
  // The pad faces the palm side at rest; the thumb's pad faces across the palm (towards -X).
  const Vector3d rest_pad =
      finger == "thumb" ? Vector3d(-0.62, 0.75, -0.3).normalized() : Vector3d(0, 0, -1);
  t.pad_normal = hand_from_distal.linear() * (side == Side::kLeft ? rest_pad : mirror(rest_pad));
  return t;
}

// Limits of a posture key (from the left hand's bones).
std::pair<double, double> postureLimits(const Skeleton& sk, const std::string& key) {
  for (const BoneDef& b : sk.bones) {
    if (b.name.rfind("left", 0) != 0) continue;
    for (const DofDef& d : b.dofs)
      if (d.posture_key == key) return {d.min_rad, d.max_rad};
  }
  return {0, 0};
}

// Solves the three thumb angles so the thumb pad meets the index pad across a gap.
HandPosture solvePinch(const Skeleton& sk, HandPosture posture, double gap_m) {
  const Tip index = fingerTip(sk, Side::kLeft, posture, "index");
  const Vector3d target = index.point + (0.0070 + 0.0088 + gap_m) * index.pad_normal;
  const char* keys[3] = {"thumbMetacarpal", "thumbProximal", "thumbDistal"};
  auto residual = [&](const HandPosture& p) {
    return Vector3d(fingerTip(sk, Side::kLeft, p, "thumb").point - target);
  };
  for (int it = 0; it < 60; ++it) {
    const Vector3d r = residual(posture);
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      HandPosture p = posture;
      p[keys[k]] += 1e-5;
      J.col(k) = (residual(p) - r) / 1e-5;
    }
    // Damped least squares step, clamped to the joint limits.
    const Eigen::Vector3d step =
        -(J.transpose() * J + 1e-6 * Eigen::Matrix3d::Identity()).ldlt().solve(J.transpose() * r);
    for (int k = 0; k < 3; ++k) {
      const auto [lo, hi] = postureLimits(sk, keys[k]);
      posture[keys[k]] = std::clamp(posture[keys[k]] + step[k], lo, hi);
    }
  }
  return posture;
}

}  // namespace

std::map<std::string, HandPosture> namedPostures(const Skeleton& sk) {
  std::map<std::string, HandPosture> out;
  HandPosture open;
  for (const auto& k : handPostureKeys()) open[k] = 0.0;
  out["open"] = open;
  // Palm: nearly flat, for pressing on box faces.
  HandPosture palm = open;
  for (const auto& f : kFingers) {
    const std::string n = f.name;
    palm[n + "Proximal"] = 0.10;
    palm[n + "Intermediate"] = 0.12;
    palm[n + "Distal"] = 0.06;
  }
  palm["thumbMetacarpal"] = 0.15;
  out["palm"] = palm;
  // Pinch: index curled, the others tucked, thumb solved to meet the index pad.
  HandPosture pinch = open;
  pinch["indexProximal"] = 0.60;
  pinch["indexIntermediate"] = 0.80;
  pinch["indexDistal"] = 0.45;
  const double tuck[3][3] = {{0.95, 1.2, 0.7}, {1.05, 1.25, 0.7}, {1.15, 1.25, 0.7}};
  for (int f = 1; f < 4; ++f) {
    const std::string n = kFingers[f].name;
    pinch[n + "Proximal"] = tuck[f - 1][0];
    pinch[n + "Intermediate"] = tuck[f - 1][1];
    pinch[n + "Distal"] = tuck[f - 1][2];
  }
  pinch["thumbMetacarpal"] = 0.6;
  pinch["thumbProximal"] = 0.3;
  pinch["thumbDistal"] = 0.3;
  out["pinch"] = solvePinch(sk, pinch, 0.003);
  out["wrap_30mm"] = wrapPosture(sk, 0.015);
  out["wrap_82mm"] = wrapPosture(sk, 0.041);
  // Fist: every flexion at 90% of its limit.
  HandPosture fist = open;
  for (const auto& k : handPostureKeys()) {
    if (k.find("Spread") != std::string::npos) continue;
    fist[k] = 0.9 * postureLimits(sk, k).second;
  }
  fist["thumbMetacarpal"] = 0.8;
  out["fist"] = fist;
  return out;
}

HandPosture wrapPosture(const Skeleton& sk, double radius) {
  HandPosture wrap;
  for (const auto& k : handPostureKeys()) wrap[k] = 0.0;
  for (const auto& f : kFingers) {
    const double rho = radius + f.radius[1];
    double chord[3];
    for (int k = 0; k < 3; ++k) chord[k] = 2.0 * std::asin(std::min(1.0, f.length[k] / (2 * rho)));
    const std::string n = f.name;
    const double values[3] = {0.5 * chord[0], 0.5 * (chord[0] + chord[1]),
                              0.5 * (chord[1] + chord[2])};
    const char* segs[3] = {"Proximal", "Intermediate", "Distal"};
    for (int k = 0; k < 3; ++k) {
      const auto [lo, hi] = postureLimits(sk, n + segs[k]);
      wrap[n + segs[k]] = std::clamp(values[k], lo, hi);
    }
  }
  // The thumb closes over the fingers in proportion to how far they curl.
  const double curl = std::clamp(0.02 / radius, 0.3, 1.0);
  wrap["thumbMetacarpal"] = 0.9 * curl + 0.2;
  wrap["thumbProximal"] = 0.45 * curl;
  wrap["thumbDistal"] = 0.5 * curl;
  return wrap;
}

HandContact handContact(const Skeleton& sk, Side side) {
  HandContact c;
  c.palm_point = kPalmCentre - Vector3d(0, 0, kPalmHalf.z());
  c.palm_normal = Vector3d(0, 0, -1);
  c.finger_dir = Vector3d(0, 1, 0);
  const HandPosture pinch = namedPostures(sk).at("pinch");
  const Tip index = fingerTip(sk, Side::kLeft, pinch, "index");
  const Tip thumb = fingerTip(sk, Side::kLeft, pinch, "thumb");
  // The fingertips end in spheres (radii of the tip sections); the pinch point is midway
  // between the two sphere surfaces along the line of their centres.
  const double r_index = kFingers[0].radius[3], r_thumb = kThumbRadius[3];
  const Vector3d along = (index.point - thumb.point).normalized();
  const Vector3d index_pad = index.point - r_index * along;
  const Vector3d thumb_pad = thumb.point + r_thumb * along;
  c.pinch_point = 0.5 * (index_pad + thumb_pad);
  c.pinch_gap_m = (index.point - thumb.point).norm() - r_index - r_thumb;
  const Vector3d k = (index.point - thumb.point).normalized();
  Vector3d a = c.pinch_point - c.palm_point;
  a = (a - a.dot(k) * k).normalized();
  c.pinch_frame.col(0) = k;
  c.pinch_frame.col(1) = a.cross(k);
  c.pinch_frame.col(2) = a;
  if (side == Side::kRight) {
    // Mirror points and directions; re-orthonormalise the frame as a proper rotation.
    Matrix3d M = Vector3d(1, -1, 1).asDiagonal();
    c.palm_point = mirror(c.palm_point);
    c.palm_normal = mirror(c.palm_normal);
    c.finger_dir = mirror(c.finger_dir);
    c.pinch_point = mirror(c.pinch_point);
    c.pinch_frame = M * c.pinch_frame * M;
  }
  return c;
}

}  // namespace intent::assets
