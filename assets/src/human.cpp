#include "assets/src/human.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "assets/src/props.hpp"
#include "assets/src/surface_nets.hpp"
#include "assets/src/text.hpp"

namespace intent::assets {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStature = 1.75;  // metres

// Mirror across the sagittal plane (y -> -y).
Vector3d mirror(const Vector3d& v) {
  return {v.x(), -v.y(), v.z()};
}
// Mirror of a rotation axis (a pseudo-vector): -M a, so equal angles give mirrored motion.
Vector3d mirrorAxis(const Vector3d& a) {
  return -mirror(a);
}

std::string sideName(Side s) {
  return s == Side::kLeft ? "left" : "right";
}
std::string capitalised(std::string s) {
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
const FingerLayout kFingers[4] = {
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
const Vector3d kThumbBase(0.024, 0.032, -0.014);
const Vector3d kThumbDir = Vector3d(0.60, 0.75, -0.26).normalized();
const double kThumbLength[3] = {0.050, 0.036, 0.030};
const double kThumbRadius[4] = {0.0135, 0.0115, 0.0105, 0.0088};
// Palm: a rounded box (centre offset from the wrist, half extents).
const Vector3d kPalmCentre(0.0, 0.050, -0.004);
const Vector3d kPalmHalf(0.040, 0.047, 0.013);

Vector3d fingerDir(double splay_deg) {
  return {std::sin(splay_deg * kDeg), std::cos(splay_deg * kDeg), 0.0};
}

// ---- Signed distance primitives ----

enum class PrimKind { kCone, kEllipsoid, kRoundBox };
struct Prim {
  PrimKind kind = PrimKind::kCone;
  Vector3d a = Vector3d::Zero(), b = Vector3d::Zero();  // cone ends / centre (a)
  double ra = 0, rb = 0;                                // cone radii
  Vector3d radii = Vector3d::Ones();                    // ellipsoid radii / box half extents
  double round = 0;                                     // box rounding
  std::string bone, material;
  double blend = 0.02;  // smooth-union radius with what precedes
};

double primDistance(const Prim& p, const Vector3d& x) {
  switch (p.kind) {
    case PrimKind::kCone: {
      const Vector3d ab = p.b - p.a;
      const double t = std::clamp((x - p.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      return (x - (p.a + t * ab)).norm() - (p.ra + t * (p.rb - p.ra));
    }
    case PrimKind::kEllipsoid: {
      const Vector3d q = x - p.a;
      const double k0 = q.cwiseQuotient(p.radii).norm();
      const double k1 = q.cwiseQuotient(p.radii.cwiseProduct(p.radii)).norm();
      if (k1 < 1e-12) return -p.radii.minCoeff();
      return k0 * (k0 - 1.0) / k1;
    }
    case PrimKind::kRoundBox: {
      const Vector3d q = (x - p.a).cwiseAbs() - (p.radii - Vector3d::Constant(p.round));
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - p.round;
    }
  }
  return 1e9;
}

double smoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

Prim cone(Vector3d a, Vector3d b, double ra, double rb, std::string bone, std::string mat,
          double blend = 0.02) {
  Prim p;
  p.kind = PrimKind::kCone;
  p.a = a;
  p.b = b;
  p.ra = ra;
  p.rb = rb;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}
Prim ellipsoid(Vector3d c, Vector3d r, std::string bone, std::string mat, double blend = 0.03) {
  Prim p;
  p.kind = PrimKind::kEllipsoid;
  p.a = c;
  p.radii = r;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}
Prim roundBox(Vector3d c, Vector3d half, double round, std::string bone, std::string mat,
              double blend = 0.02) {
  Prim p;
  p.kind = PrimKind::kRoundBox;
  p.a = c;
  p.radii = half;
  p.round = round;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}

// A surface built from primitives: the body is one smooth union (with hard unions where
// blend = 0); each hand groups its fingers so that neighbouring fingers never fuse.
struct Shape {
  std::vector<Prim> prims;                 // evaluated in order with smooth unions
  std::vector<std::vector<Prim>> fingers;  // hand only: each finger a chain, hard-min between
  double finger_blend = 0.0;               // smooth union of the fingers with `prims`

  double operator()(const Vector3d& x) const {
    double d = 1e9;
    for (const Prim& p : prims) d = smoothMin(d, primDistance(p, x), p.blend);
    double f = 1e9;
    for (const auto& chain : fingers) {
      double c = 1e9;
      for (const Prim& p : chain) c = smoothMin(c, primDistance(p, x), p.blend);
      f = std::min(f, c);
    }
    return fingers.empty() ? d : smoothMin(d, f, finger_blend);
  }
  // Distance from x to the nearest primitive of each material (1e9 where none).
  std::map<std::string, double> materialDistances(const Vector3d& x) const {
    std::map<std::string, double> out;
    auto consider = [&](const Prim& p) {
      const double d = primDistance(p, x);
      auto [it, inserted] = out.emplace(p.material, d);
      if (!inserted) it->second = std::min(it->second, d);
    };
    for (const Prim& p : prims) consider(p);
    for (const auto& chain : fingers)
      for (const Prim& p : chain) consider(p);
    return out;
  }
  // The primitive nearest to x (owner bone and material of a surface point).
  const Prim& nearest(const Vector3d& x) const {
    const Prim* best = nullptr;
    double best_d = 1e18;
    auto consider = [&](const Prim& p) {
      const double d = primDistance(p, x);
      if (d < best_d) {
        best_d = d;
        best = &p;
      }
    };
    for (const Prim& p : prims) consider(p);
    for (const auto& chain : fingers)
      for (const Prim& p : chain) consider(p);
    return *best;
  }
};

// ---- Skeleton ----

struct SkeletonBuilder {
  Skeleton s;
  int add(const std::string& name, const std::string& parent, const Vector3d& head,
          const Vector3d& tail, std::vector<DofDef> dofs = {}) {
    BoneDef b;
    b.name = name;
    b.parent = parent.empty() ? -1 : s.find(parent);
    b.head = head;
    b.tail = tail;
    b.dofs = std::move(dofs);
    s.bones.push_back(b);
    return static_cast<int>(s.bones.size()) - 1;
  }
};

DofDef dof(std::string name, Vector3d axis, double min_deg, double max_deg, std::string key = {}) {
  return DofDef{std::move(name), axis.normalized(), min_deg * kDeg, max_deg * kDeg, std::move(key)};
}

// Joint positions of the left side (right = mirror), model frame.
const Vector3d kShoulderJoint(-0.025, 0.185, 1.06);
const double kUpperArm = 0.186 * kStature;  // 0.3255 m (Winter)
const double kForearm = 0.146 * kStature;   // 0.2555 m (Winter)
Vector3d elbowJoint() {
  return kShoulderJoint + Vector3d(0, kUpperArm, 0);
}
Vector3d wristJoint() {
  return elbowJoint() + Vector3d(0, kForearm, 0);
}

}  // namespace

int Skeleton::find(const std::string& name) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == name) return static_cast<int>(i);
  return -1;
}

const std::vector<std::string>& handPostureKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"thumbMetacarpal", "thumbProximal", "thumbDistal"};
    for (const auto& f : kFingers) {
      const std::string n = f.name;
      k.push_back(n + "Proximal");
      k.push_back(n + "Spread");
      k.push_back(n + "Intermediate");
      k.push_back(n + "Distal");
    }
    return k;
  }();
  return keys;
}

Skeleton makeSkeleton() {
  SkeletonBuilder b;
  const Vector3d hips(-0.01, 0, 0.58), spine(-0.02, 0, 0.68), chest(-0.025, 0, 0.82),
      upper_chest(-0.025, 0, 0.94), neck(-0.02, 0, 1.10), head(-0.005, 0, 1.19);
  b.add("hips", "", hips, spine);
  b.add("spine", "hips", spine, chest);
  b.add("chest", "spine", chest, upper_chest);
  b.add("upperChest", "chest", upper_chest, neck);
  b.add("neck", "upperChest", neck, head,
        {dof("flexion", {0, 1, 0}, -40, 40), dof("rotation", {0, 0, 1}, -70, 70)});
  b.add("head", "neck", head, Vector3d(-0.005, 0, 1.375),
        {dof("flexion", {0, 1, 0}, -30, 30), dof("tilt", {1, 0, 0}, -30, 30)});
  for (Side side : {Side::kLeft, Side::kRight}) {
    const bool left = side == Side::kLeft;
    const std::string s = sideName(side);
    auto P = [&](const Vector3d& v) { return left ? v : mirror(v); };
    auto A = [&](const Vector3d& v) { return left ? v : mirrorAxis(v); };
    const Vector3d sh = kShoulderJoint, el = elbowJoint(), wr = wristJoint();
    b.add(s + "Shoulder", "upperChest", P({-0.01, 0.025, 1.04}), P(sh));
    b.add(s + "UpperArm", s + "Shoulder", P(sh), P(el),
          {dof("flexion", A({0, 0, -1}), -45, 130), dof("abduction", A({1, 0, 0}), -95, 90),
           dof("rotation", A({0, 1, 0}), -70, 90)});
    b.add(s + "LowerArm", s + "UpperArm", P(el), P(wr),
          {dof("flexion", A({0, 0, -1}), 0, 150), dof("supination", A({0, -1, 0}), -10, 160)});
    b.add(s + "Hand", s + "LowerArm", P(wr), P(wr + kPalmCentre + Vector3d(0, 0.044, 0.004)),
          {dof("flexion", A({-1, 0, 0}), -70, 80), dof("radialDeviation", A({0, 0, -1}), -30, 20)});
    // Thumb: opposition at the metacarpal, then two flexions across the palm.
    Vector3d j = wr + kThumbBase;
    const char* thumb_bones[3] = {"ThumbMetacarpal", "ThumbProximal", "ThumbDistal"};
    std::string parent = s + "Hand";
    for (int k = 0; k < 3; ++k) {
      const Vector3d next = j + kThumbLength[k] * kThumbDir;
      std::vector<DofDef> dofs;
      const std::string key = k == 0 ? "thumbMetacarpal" : k == 1 ? "thumbProximal" : "thumbDistal";
      if (k == 0) dofs.push_back(dof("opposition", A({0, 1, 0}), -15, 75, key));
      if (k == 1) dofs.push_back(dof("flexion", A({0, 0, 1}), -10, 60, key));
      if (k == 2) dofs.push_back(dof("flexion", A({0, 0, 1}), -15, 80, key));
      b.add(s + thumb_bones[k], parent, P(j), P(next), dofs);
      parent = s + thumb_bones[k];
      j = next;
    }
    // Fingers: spread + flexion at the knuckle, one flexion at each of the two other joints.
    for (const auto& f : kFingers) {
      const Vector3d dir = fingerDir(f.splay_deg);
      const Vector3d flex_axis = dir.cross(Vector3d(0, 0, -1));  // curls towards the palm
      const std::string fname = capitalised(f.name), key = f.name;
      Vector3d p = wr + f.knuckle;
      const char* segs[3] = {"Proximal", "Intermediate", "Distal"};
      std::string par = s + "Hand";
      for (int k = 0; k < 3; ++k) {
        const Vector3d next = p + f.length[k] * dir;
        std::vector<DofDef> dofs;
        if (k == 0) {
          dofs.push_back(dof("spread", A({0, 0, -1}), -20, 20, key + "Spread"));
          dofs.push_back(dof("flexion", A(flex_axis), -20, 90, key + "Proximal"));
        } else if (k == 1) {
          dofs.push_back(dof("flexion", A(flex_axis), 0, 110, key + "Intermediate"));
        } else {
          dofs.push_back(dof("flexion", A(flex_axis), -5, 80, key + "Distal"));
        }
        b.add(s + fname + segs[k], par, P(p), P(next), dofs);
        par = s + fname + segs[k];
        p = next;
      }
    }
    // Legs: seated, thighs forward, shins vertical; no DOFs (the legs do not move).
    const Vector3d hip(0.02, 0.09, 0.555), knee(0.455, 0.10, 0.51), ankle(0.455, 0.10, 0.095),
        ball(0.585, 0.10, 0.025);
    b.add(s + "UpperLeg", "hips", P(hip), P(knee));
    b.add(s + "LowerLeg", s + "UpperLeg", P(knee), P(ankle));
    b.add(s + "Foot", s + "LowerLeg", P(ankle), P(ball));
    b.add(s + "Toes", s + "Foot", P(ball), P(ball + Vector3d(0.06, 0, 0)));
  }
  return b.s;
}

std::vector<Eigen::Isometry3d> poseSkeleton(const Skeleton& skeleton,
                                            const std::map<std::string, std::vector<double>>& q) {
  std::vector<Eigen::Isometry3d> world(skeleton.bones.size());
  for (std::size_t i = 0; i < skeleton.bones.size(); ++i) {
    const BoneDef& b = skeleton.bones[i];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    const Vector3d parent_head =
        b.parent < 0 ? Vector3d::Zero() : skeleton.bones[static_cast<std::size_t>(b.parent)].head;
    local.translation() = b.head - parent_head;
    const auto it = q.find(b.name);
    if (it != q.end()) {
      Matrix3d r = Matrix3d::Identity();
      for (std::size_t k = 0; k < b.dofs.size() && k < it->second.size(); ++k)
        r = r * Eigen::AngleAxisd(it->second[k], b.dofs[k].axis).toRotationMatrix();
      local.linear() = r;
    }
    world[i] = b.parent < 0 ? local : world[static_cast<std::size_t>(b.parent)] * local;
  }
  return world;
}

void applyHandPosture(const Skeleton& skeleton, Side side, const HandPosture& posture,
                      std::map<std::string, std::vector<double>>& q) {
  const std::string s = sideName(side);
  for (const BoneDef& b : skeleton.bones) {
    if (b.name.rfind(s, 0) != 0 || b.dofs.empty() || b.dofs[0].posture_key.empty()) continue;
    std::vector<double> values;
    for (const DofDef& d : b.dofs) {
      const auto it = posture.find(d.posture_key);
      values.push_back(it == posture.end() ? 0.0 : it->second);
    }
    q[b.name] = values;
  }
}

namespace {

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

namespace {

// ---- The body and hand surfaces ----

Shape bodyShape() {
  Shape s;
  auto& P = s.prims;
  const std::string skin = "skin", shirt = "shirt", trousers = "trousers", shoes = "shoes",
                    hair = "hair", eye = "eye";
  P.push_back(ellipsoid({-0.03, 0, 0.56}, {0.13, 0.165, 0.10}, "hips", trousers));
  P.push_back(ellipsoid({-0.03, 0, 0.71}, {0.115, 0.145, 0.13}, "spine", shirt, 0.05));
  P.push_back(ellipsoid({-0.03, 0, 0.87}, {0.12, 0.16, 0.14}, "chest", shirt, 0.05));
  P.push_back(ellipsoid({-0.035, 0, 0.98}, {0.11, 0.17, 0.09}, "upperChest", shirt, 0.04));
  P.push_back(cone({-0.025, 0, 1.03}, {-0.012, 0, 1.20}, 0.056, 0.05, "neck", skin, 0.03));
  P.push_back(ellipsoid({0.005, 0, 1.265}, {0.098, 0.078, 0.11}, "head", skin, 0.03));
  P.push_back(ellipsoid({0.035, 0, 1.195}, {0.06, 0.057, 0.045}, "head", skin, 0.03));
  P.push_back(ellipsoid({-0.012, 0, 1.29}, {0.10, 0.083, 0.09}, "head", hair, 0.01));
  P.push_back(cone({0.094, 0, 1.272}, {0.108, 0, 1.245}, 0.010, 0.013, "head", skin, 0.012));
  for (double y : {1.0, -1.0}) {
    const std::string s_ = y > 0 ? "left" : "right";
    auto Y = [&](Vector3d v) { return Vector3d(v.x(), y * v.y(), v.z()); };
    P.push_back(ellipsoid(Y({-0.005, 0.077, 1.262}), {0.016, 0.009, 0.028}, "head", skin, 0.006));
    // Shoulders, sleeves (the shirt ends short of the wrist; the hand mesh starts inside it).
    P.push_back(cone(Y({-0.03, 0.07, 1.03}), Y({-0.028, 0.175, 1.045}), 0.06, 0.055,
                     s_ + "Shoulder", shirt, 0.05));
    const Vector3d sh = Y(kShoulderJoint), el = Y(elbowJoint());
    P.push_back(cone(sh, el, 0.050, 0.039, s_ + "UpperArm", shirt, 0.03));
    P.push_back(cone(el, Y(wristJoint() - Vector3d(0, 0.056, 0)), 0.038, 0.032, s_ + "LowerArm",
                     shirt, 0.02));
    // Legs.
    const Vector3d hip = Y({0.02, 0.09, 0.555}), knee = Y({0.455, 0.10, 0.51}),
                   ankle = Y({0.455, 0.10, 0.095});
    P.push_back(cone(hip, knee, 0.082, 0.054, s_ + "UpperLeg", trousers, 0.05));
    P.push_back(cone(knee, ankle, 0.051, 0.036, s_ + "LowerLeg", trousers, 0.02));
    P.push_back(
        ellipsoid(Y({0.44, 0.10, 0.35}), {0.05, 0.046, 0.09}, s_ + "LowerLeg", trousers, 0.03));
    P.push_back(
        roundBox(Y({0.48, 0.10, 0.045}), {0.085, 0.046, 0.045}, 0.025, s_ + "Foot", shoes, 0.02));
    P.push_back(
        roundBox(Y({0.605, 0.10, 0.030}), {0.055, 0.045, 0.030}, 0.022, s_ + "Toes", shoes, 0.02));
  }
  // Eyes: hard union, so they stay distinct dark beads.
  for (double y : {0.032, -0.032}) {
    Prim e = ellipsoid({0.084, y, 1.288}, {0.0125, 0.0125, 0.0125}, "head", eye, 0.0);
    P.push_back(e);
  }
  return s;
}

Shape handShape(Side side) {
  const bool left = side == Side::kLeft;
  const std::string s = sideName(side);
  auto P = [&](const Vector3d& v) { return left ? v : mirror(v); };
  const Vector3d wr = wristJoint();
  Shape shape;
  shape.prims.push_back(cone(P(wr - Vector3d(0, 0.075, 0)), P(wr + Vector3d(0, 0.01, 0)), 0.026,
                             0.0235, s + "LowerArm", "skin", 0.0));
  shape.prims.push_back(roundBox(P(wr + kPalmCentre), kPalmHalf, 0.011, s + "Hand", "skin", 0.018));
  Vector3d j = wr + kThumbBase;
  const char* thumb_bones[3] = {"ThumbMetacarpal", "ThumbProximal", "ThumbDistal"};
  for (int k = 0; k < 3; ++k) {
    const Vector3d next = j + kThumbLength[k] * kThumbDir;
    shape.prims.push_back(cone(P(j), P(next), kThumbRadius[k], kThumbRadius[k + 1],
                               s + thumb_bones[k], "skin", k == 0 ? 0.014 : 0.004));
    j = next;
  }
  for (const auto& f : kFingers) {
    const Vector3d dir = fingerDir(f.splay_deg);
    Vector3d p = wr + f.knuckle;
    std::vector<Prim> chain;
    const char* segs[3] = {"Proximal", "Intermediate", "Distal"};
    for (int k = 0; k < 3; ++k) {
      const Vector3d next = p + f.length[k] * dir;
      chain.push_back(cone(P(p), P(next), f.radius[k], f.radius[k + 1],
                           s + capitalised(f.name) + segs[k], "skin", 0.003));
      p = next;
    }
    shape.fingers.push_back(chain);
  }
  shape.finger_blend = 0.008;
  return shape;
}

// ---- Skin weights ----

// Segments that stand for a bone: head -> each child's head, or head -> tail for a leaf.
std::vector<std::pair<Vector3d, Vector3d>> boneSegments(const Skeleton& sk, int bone) {
  std::vector<std::pair<Vector3d, Vector3d>> segs;
  const BoneDef& b = sk.bones[static_cast<std::size_t>(bone)];
  for (const BoneDef& c : sk.bones)
    if (c.parent == bone) segs.emplace_back(b.head, c.head);
  if (segs.empty()) segs.emplace_back(b.head, b.tail);
  return segs;
}

double segmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Bones allowed to influence a vertex owned by `bone`: itself, two generations up and down
// (never siblings, so neighbouring fingers and the two legs stay independent).
std::vector<int> candidateBones(const Skeleton& sk, int bone) {
  std::set<int> out{bone};
  int p = bone;
  for (int up = 0; up < 2 && sk.bones[static_cast<std::size_t>(p)].parent >= 0; ++up) {
    p = sk.bones[static_cast<std::size_t>(p)].parent;
    out.insert(p);
  }
  std::vector<int> frontier{bone};
  for (int down = 0; down < 2; ++down) {
    std::vector<int> next;
    for (std::size_t i = 0; i < sk.bones.size(); ++i)
      for (int f : frontier)
        if (sk.bones[i].parent == f) next.push_back(static_cast<int>(i));
    out.insert(next.begin(), next.end());
    frontier = next;
  }
  return {out.begin(), out.end()};
}
// The four strongest (weight, joint) influences, ties to the lower joint, with those under 1%
// of the total dropped and the rest renormalised to sum to one.
VertexWeights strongestFour(std::vector<std::pair<double, int>> influences) {
  std::sort(influences.begin(), influences.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  influences.resize(std::min<std::size_t>(influences.size(), 4));
  double total = 0;
  for (const auto& e : influences) total += e.first;
  std::vector<std::pair<double, int>> kept;
  for (const auto& e : influences)
    if (e.first / total >= 0.01) kept.push_back(e);
  total = 0;
  for (const auto& e : kept) total += e.first;
  VertexWeights out;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    out.joint[k] = kept[k].second;
    out.weight[k] = kept[k].first / total;
  }
  return out;
}


// Inverse-distance weights (power 6) over the candidates, top four, normalised.
VertexWeights skinWeights(const Skeleton& sk, const Vector3d& p, int owner,
                          const std::vector<std::vector<std::pair<Vector3d, Vector3d>>>& segs) {
  std::vector<std::pair<double, int>> w;
  for (int b : candidateBones(sk, owner)) {
    double d = 1e9;
    for (const auto& [a, c] : segs[static_cast<std::size_t>(b)])
      d = std::min(d, segmentDistance(p, a, c));
    d = std::max(d, 1e-4);
    w.emplace_back(std::pow(1.0 / d, 6.0), b);
  }
  return strongestFour(std::move(w));
}

// The smallest capsule around the given points along their principal axis.
struct Capsule {
  Vector3d a, b;
  double radius = 0;
};
Capsule fitCapsule(const std::vector<Vector3d>& pts) {
  Vector3d mean = Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Matrix3d cov = Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig(cov);
  const Vector3d axis = eig.eigenvectors().col(2);
  double r = 0;
  for (const auto& p : pts) {
    const Vector3d d = p - mean;
    r = std::max(r, (d - d.dot(axis) * axis).norm());
  }
  double t0 = 1e9, t1 = -1e9;
  for (const auto& p : pts) {
    const Vector3d d = p - mean;
    const double t = d.dot(axis), rho = (d - t * axis).norm();
    const double cap = std::sqrt(std::max(r * r - rho * rho, 0.0));
    t0 = std::min(t0, t + cap);
    t1 = std::max(t1, t - cap);
  }
  if (t0 > t1) t0 = t1 = 0.5 * (t0 + t1);
  return {mean + t0 * axis, mean + t1 * axis, r * 1.0001 + 1e-5};
}

std::string degrees(double rad) {
  return num(rad / kDeg, 3);
}

}  // namespace

std::string generateHuman(const std::string& assets_dir, std::string& report) {
  const Skeleton sk = makeSkeleton();
  // 1. Surfaces: the clothed body at 13 mm, each hand at 3 mm.
  const Shape body = bodyShape();
  GridSpec body_grid{{-0.26, -0.80, -0.01}, {0.72, 0.80, 1.42}, 0.016};
  Mesh skin_mesh = polygonise(body, body_grid);
  std::vector<const Shape*> owner_shape(skin_mesh.positions.size(), &body);
  const Shape hands[2] = {handShape(Side::kLeft), handShape(Side::kRight)};
  for (int h = 0; h < 2; ++h) {
    const Vector3d wr = h == 0 ? wristJoint() : mirror(wristJoint());
    const double sy = h == 0 ? 1.0 : -1.0;
    GridSpec g;
    g.min_corner = wr + Vector3d(-0.055, sy > 0 ? -0.08 : -0.22, -0.055);
    g.max_corner = wr + Vector3d(0.12, sy > 0 ? 0.22 : 0.08, 0.035);
    g.spacing_m = 0.004;
    const Mesh hand = polygonise(hands[h], g);
    append(skin_mesh, hand);
    owner_shape.resize(skin_mesh.positions.size(), &hands[h]);
  }

  // 2. Per vertex: owner bone and material from the nearest primitive, then skin weights.
  std::vector<std::vector<std::pair<Vector3d, Vector3d>>> segs(sk.bones.size());
  for (std::size_t b = 0; b < sk.bones.size(); ++b) segs[b] = boneSegments(sk, static_cast<int>(b));
  const std::vector<std::string> materials = {"skin", "shirt", "trousers", "shoes", "hair", "eye"};
  const auto materialIndex = [&](const std::string& m) {
    return static_cast<int>(std::find(materials.begin(), materials.end(), m) - materials.begin());
  };
  std::size_t nv = skin_mesh.positions.size();
  std::vector<int> vertex_material(nv);
  std::vector<std::vector<double>> material_distance(nv,
                                                     std::vector<double>(materials.size(), 1e9));
  std::vector<VertexWeights> weights(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const Prim& p = owner_shape[v]->nearest(skin_mesh.positions[v]);
    vertex_material[v] = materialIndex(p.material);
    for (const auto& [m, d] : owner_shape[v]->materialDistances(skin_mesh.positions[v]))
      material_distance[v][static_cast<std::size_t>(materialIndex(m))] = d;
    weights[v] = skinWeights(sk, skin_mesh.positions[v], sk.find(p.bone), segs);
  }

  // 2b. Smooth the weights over the surface (a few Jacobi steps of w <- (w + mean of the
  //     neighbours' w) / 2): owners change abruptly between neighbouring vertices, weights must
  //     not. Then keep the top four again and renormalise.
  {
    std::vector<std::vector<std::uint32_t>> neighbours(nv);
    for (const auto& t : skin_mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        neighbours[t[k]].push_back(t[(k + 1) % 3]);
        neighbours[t[k]].push_back(t[(k + 2) % 3]);
      }
    std::vector<std::map<int, double>> w(nv);
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 4; ++k)
        if (weights[v].weight[k] > 0) w[v][weights[v].joint[k]] += weights[v].weight[k];
    for (int iteration = 0; iteration < 4; ++iteration) {
      std::vector<std::map<int, double>> next(nv);
      for (std::size_t v = 0; v < nv; ++v) {
        next[v] = w[v];
        for (auto& [j, x] : next[v]) x *= 0.5;
        if (neighbours[v].empty()) {
          next[v] = w[v];
          continue;
        }
        const double share = 0.5 / static_cast<double>(neighbours[v].size());
        for (std::uint32_t n : neighbours[v])
          for (const auto& [j, x] : w[n]) next[v][j] += share * x;
      }
      w.swap(next);
    }
    for (std::size_t v = 0; v < nv; ++v) {
      std::vector<std::pair<double, int>> influences;
      for (const auto& [j, x] : w[v]) influences.emplace_back(x, j);
      weights[v] = strongestFour(std::move(influences));
    }
  }

  // 3. Cut triangles that straddle two materials along the boundary where the two materials'
  //    primitive distances are equal, so seams between cloth and skin are smooth curves.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> cut_vertex;
  const auto cutEdge = [&](std::uint32_t a, std::uint32_t b, int ma, int mb) {
    const auto key = std::minmax(a, b);
    if (const auto it = cut_vertex.find(key); it != cut_vertex.end()) return it->second;
    const auto fa = material_distance[a][static_cast<std::size_t>(ma)] -
                    material_distance[a][static_cast<std::size_t>(mb)];
    const auto fb = material_distance[b][static_cast<std::size_t>(ma)] -
                    material_distance[b][static_cast<std::size_t>(mb)];
    const double t = std::clamp(fa / (fa - fb), 0.02, 0.98);
    const auto id = static_cast<std::uint32_t>(skin_mesh.positions.size());
    skin_mesh.positions.push_back((1 - t) * skin_mesh.positions[a] + t * skin_mesh.positions[b]);
    skin_mesh.normals.push_back(
        ((1 - t) * skin_mesh.normals[a] + t * skin_mesh.normals[b]).normalized());
    std::map<int, double> mix;
    for (int k = 0; k < 4; ++k) {
      mix[weights[a].joint[k]] += (1 - t) * weights[a].weight[k];
      mix[weights[b].joint[k]] += t * weights[b].weight[k];
    }
    std::vector<std::pair<double, int>> sorted;
    for (const auto& [j, w] : mix)
      if (w > 0) sorted.emplace_back(w, j);
    std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first > y.first : x.second < y.second;
    });
    sorted.resize(std::min<std::size_t>(sorted.size(), 4));
    double total = 0;
    for (const auto& e : sorted) total += e.first;
    VertexWeights w;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      w.joint[k] = sorted[k].second;
      w.weight[k] = sorted[k].first / total;
    }
    weights.push_back(w);
    cut_vertex.emplace(key, id);
    return id;
  };
  std::vector<std::vector<std::array<std::uint32_t, 3>>> material_triangles(materials.size());
  for (const auto& t : skin_mesh.triangles) {
    const int m0 = vertex_material[t[0]], m1 = vertex_material[t[1]], m2 = vertex_material[t[2]];
    if (m0 == m1 && m1 == m2) {
      material_triangles[static_cast<std::size_t>(m0)].push_back(t);
      continue;
    }
    if (m0 != m1 && m1 != m2 && m0 != m2) {  // three materials meet: keep it whole
      material_triangles[static_cast<std::size_t>(m0)].push_back(t);
      continue;
    }
    // Rotate so that vertex 0 is the lone one.
    int lone = m1 == m2 ? 0 : (m0 == m2 ? 1 : 2);
    const std::uint32_t i = t[static_cast<std::size_t>(lone)],
                        j = t[static_cast<std::size_t>((lone + 1) % 3)],
                        k = t[static_cast<std::size_t>((lone + 2) % 3)];
    const int mi = vertex_material[i], mj = vertex_material[j];
    const std::uint32_t pij = cutEdge(i, j, mi, mj), pik = cutEdge(i, k, mi, mj);
    material_triangles[static_cast<std::size_t>(mi)].push_back({i, pij, pik});
    material_triangles[static_cast<std::size_t>(mj)].push_back({pij, j, k});
    material_triangles[static_cast<std::size_t>(mj)].push_back({pij, k, pik});
  }
  nv = skin_mesh.positions.size();

  // 4. One mesh per material.
  SceneSpec scene;
  scene.materials = {
      {"skin", {0.78, 0.57, 0.45, 1}, 0.0, 0.55},     {"shirt", {0.18, 0.32, 0.58, 1}, 0.0, 0.8},
      {"trousers", {0.20, 0.20, 0.23, 1}, 0.0, 0.85}, {"shoes", {0.09, 0.06, 0.05, 1}, 0.0, 0.4},
      {"hair", {0.14, 0.09, 0.06, 1}, 0.0, 0.7},      {"eye", {0.04, 0.04, 0.05, 1}, 0.0, 0.15}};
  scene.nodes.push_back({"human", -1, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
  scene.nodes.push_back({"body", 0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
  const int first_bone_node = 2;
  for (const BoneDef& b : sk.bones) {
    const Vector3d parent_head =
        b.parent < 0 ? Vector3d::Zero() : sk.bones[static_cast<std::size_t>(b.parent)].head;
    scene.nodes.push_back({b.name,
                           b.parent < 0 ? 0 : b.parent + first_bone_node,
                           b.head - parent_head,
                           Eigen::Quaterniond::Identity(),
                           {}});
  }
  std::size_t triangles = 0;
  for (std::size_t m = 0; m < materials.size(); ++m) {
    Mesh part;
    part.material = materials[m];
    std::vector<VertexWeights> part_weights;
    std::vector<std::int64_t> remap(nv, -1);
    for (const auto& t : material_triangles[m]) {
      std::array<std::uint32_t, 3> out{};
      for (int k = 0; k < 3; ++k) {
        if (remap[t[k]] < 0) {
          remap[t[k]] = static_cast<std::int64_t>(part.positions.size());
          part.positions.push_back(skin_mesh.positions[t[k]]);
          part.normals.push_back(skin_mesh.normals[t[k]]);
          VertexWeights w = weights[t[k]];
          for (int j = 0; j < 4; ++j) w.joint[j] += first_bone_node;
          part_weights.push_back(w);
        }
        out[k] = static_cast<std::uint32_t>(remap[t[k]]);
      }
      part.triangles.push_back(out);
    }
    if (part.triangles.empty()) continue;
    triangles += part.triangles.size();
    scene.nodes[1].meshes.push_back(static_cast<int>(scene.meshes.size()));
    scene.meshes.push_back(part);
    scene.skins.push_back(part_weights);
  }
  const std::string glb = assets_dir + "/human/human.glb";
  std::filesystem::create_directories(assets_dir + "/human");
  if (std::string e = writeGlb(scene, glb); !e.empty()) return e;

  // 5. The rig file: bones, DOFs, limits, collision capsules, postures, hand contacts.
  std::vector<std::vector<Vector3d>> owned(sk.bones.size());
  for (std::size_t v = 0; v < nv; ++v) {
    int best = 0;
    for (int k = 1; k < 4; ++k)
      if (weights[v].weight[k] > weights[v].weight[best]) best = k;
    owned[static_cast<std::size_t>(weights[v].joint[best])].push_back(skin_mesh.positions[v]);
  }
  std::ostringstream y;
  y << "# Generated by make_assets (assets/src/human.cpp); do not edit. See docs/assets.md.\n"
    << "model: human.glb\n"
    << "frame: model frame, Z up, X forward (the way the person faces), Y to the person's left, "
       "metres; the glTF file stores (x, y, z) as (x, z, -y)\n"
    << "stature_m: " << num(kStature) << "\n"
    << "rest_pose: seated, upper arms straight out to the sides, palms down, fingers straight; "
       "every bone's rest rotation is identity, so bone axes are model axes at rest\n"
    << "dof_order: a bone with several DOFs rotates by R(axis_1, q_1) R(axis_2, q_2) ... about its "
       "head, axes in the bone's own frame\n"
    << "chair: {asset: ../props/swivel_chair.glb, swivel_axis: [0, 0, 1], seat_height_m: 0.46}\n"
    << "bones:\n";
  int dof_count = 0;
  for (std::size_t i = 0; i < sk.bones.size(); ++i) {
    const BoneDef& b = sk.bones[i];
    y << "  - name: " << b.name << "\n"
      << "    parent: "
      << (b.parent < 0 ? std::string("null") : sk.bones[static_cast<std::size_t>(b.parent)].name)
      << "\n    head: " << vec(b.head) << "\n    tail: " << vec(b.tail) << "\n";
    if (b.dofs.empty()) {
      y << "    dofs: []\n";
    } else {
      y << "    dofs:\n";
      for (const DofDef& d : b.dofs) {
        y << "      - {name: " << d.name << ", axis: " << vec(d.axis)
          << ", min_deg: " << degrees(d.min_rad) << ", max_deg: " << degrees(d.max_rad);
        if (!d.posture_key.empty()) y << ", posture_key: " << d.posture_key;
        y << "}\n";
        ++dof_count;
      }
    }
    const auto& pts = owned[i];
    if (pts.size() >= 4) {
      const Capsule c = fitCapsule(pts);
      y << "    collision: {capsule: {a: " << vec(c.a - b.head) << ", b: " << vec(c.b - b.head)
        << ", radius: " << num(c.radius) << "}}  # bone frame, rest\n";
    }
  }
  y << "postures:  # radians, side-less keys; applies to either hand\n";
  for (const auto& [name, posture] : namedPostures(sk)) {
    y << "  " << name << ": {";
    bool first = true;
    for (const auto& k : handPostureKeys()) {
      y << (first ? "" : ", ") << k << ": " << num(posture.at(k), 4);
      first = false;
    }
    y << "}\n";
  }
  y << "hands:  # contact geometry in each hand bone's frame\n";
  for (Side side : {Side::kLeft, Side::kRight}) {
    const HandContact c = handContact(sk, side);
    y << "  " << sideName(side) << ":\n"
      << "    bone: " << sideName(side) << "Hand\n"
      << "    palm_point: " << vec(c.palm_point) << "\n"
      << "    palm_normal: " << vec(c.palm_normal) << "\n"
      << "    finger_dir: " << vec(c.finger_dir) << "\n"
      << "    pinch_point: " << vec(c.pinch_point) << "\n"
      << "    pinch_gap_m: " << num(c.pinch_gap_m) << "\n";
  }
  // Where worn glasses sit: lens centres level with the eyes, the lens plane 12 mm in front of
  // the eyeballs' front; expressed as the glasses' origin in the head bone's frame.
  {
    const GlassesGeometry g = glassesGeometry();
    const Vector3d eyes_front(0.084 + 0.0125, 0.0, 1.288);
    const Vector3d lens_centre_model = eyes_front + Vector3d(0.012, 0, 0);
    const Vector3d origin_model = lens_centre_model - g.lens_centre;
    y << "sites:  # frames on bones, bone frame at rest (model axes)\n"
      << "  glasses_worn: {bone: head, offset: "
      << vec(origin_model - sk.bones[static_cast<std::size_t>(sk.find("head"))].head)
      << "}  # origin of ../props/glasses.glb when worn\n";
  }
  const std::string rig = assets_dir + "/human/human.rig.yaml";
  if (std::string e = writeText(rig, y.str()); !e.empty()) return e;
  report += "human.glb: " + std::to_string(sk.bones.size()) + " bones, " +
            std::to_string(dof_count) + " DOFs, " + std::to_string(nv) + " vertices, " +
            std::to_string(triangles) + " triangles, " + std::to_string(scene.meshes.size()) +
            " meshes; pinch gap " + num(handContact(sk, Side::kLeft).pinch_gap_m * 1000, 2) +
            " mm\n";
  return {};
}

}  // namespace intent::assets
