#include "assets/src/skeleton.hpp"

#include "assets/src/human_layout.hpp"

namespace intent::assets {
namespace {

using namespace human_layout;
using Eigen::Matrix3d;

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

}  // namespace intent::assets
