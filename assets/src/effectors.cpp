#include "assets/src/effectors.hpp"

#include <algorithm>
#include <memory>

#include "assets/src/human_layout.hpp"
#include "assets/src/human_shape.hpp"
#include "assets/src/robot.hpp"

namespace intent::assets {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

planner::TriangleMesh toPlanner(const Mesh& m, const std::string& name) {
  planner::TriangleMesh out;
  out.name = name;
  out.vertices = m.positions;
  for (const auto& t : m.triangles)
    out.triangles.emplace_back(static_cast<int>(t[0]), static_cast<int>(t[1]),
                               static_cast<int>(t[2]));
  return out;
}

bool isHandBone(const Skeleton& sk, int bone) {
  for (int b = bone; b >= 0; b = sk.bones[static_cast<std::size_t>(b)].parent) {
    const std::string& n = sk.bones[static_cast<std::size_t>(b)].name;
    if (n == "leftHand" || n == "rightHand") return true;
  }
  return false;
}

}  // namespace

std::vector<planner::Capsule> handBoneCapsules(const Skeleton& sk, const std::string& bone) {
  const int index = sk.find(bone);
  if (index < 0 || !isHandBone(sk, index)) return {};
  const Vector3d head = sk.bones[static_cast<std::size_t>(index)].head;
  const Side side = bone.rfind("left", 0) == 0 ? Side::kLeft : Side::kRight;
  const Shape shape = handShape(side);
  std::vector<planner::Capsule> out;
  auto consider = [&](const Prim& p) {
    if (p.bone != bone) return;
    if (p.kind == PrimKind::kCone) {
      out.push_back({p.a - head, p.b - head, std::max(p.ra, p.rb)});
    } else if (p.kind == PrimKind::kRoundBox) {
      // Capsules of the half thickness along the box's Y (finger direction), spread over X.
      const double r = p.radii.z();
      const double half_x = p.radii.x() - r, half_y = p.radii.y() - r;
      for (int k = 0; k < kPalmCapsules; ++k) {
        const double x = -half_x + 2 * half_x * k / (kPalmCapsules - 1);
        out.push_back(
            {p.a + Vector3d(x, -half_y, 0) - head, p.a + Vector3d(x, half_y, 0) - head, r});
      }
    }
  };
  for (const Prim& p : shape.prims) consider(p);
  for (const auto& chain : shape.fingers)
    for (const Prim& p : chain) consider(p);
  return out;
}

planner::EffectorModel handEffector(const Skeleton& sk, Side side) {
  const std::string s = human_layout::sideName(side);
  planner::EffectorModel m;
  m.name = s + "_hand";
  const int hand = sk.find(s + "Hand");
  std::vector<int> link_of_bone(sk.bones.size(), -1);
  for (std::size_t i = 0; i < sk.bones.size(); ++i) {
    const BoneDef& b = sk.bones[i];
    const bool root = static_cast<int>(i) == hand;
    if (!root && (b.parent < 0 || link_of_bone[static_cast<std::size_t>(b.parent)] < 0)) continue;
    planner::EffectorLink l;
    l.name = b.name;
    l.parent = root ? -1 : link_of_bone[static_cast<std::size_t>(b.parent)];
    if (!root)
      l.parent_from_link =
          Eigen::Translation3d(b.head - sk.bones[static_cast<std::size_t>(b.parent)].head) *
          Isometry3d::Identity();
    for (const DofDef& d : b.dofs)
      if (!d.posture_key.empty()) l.dofs.push_back({d.posture_key, d.axis, d.min_rad, d.max_rad});
    l.capsules = handBoneCapsules(sk, b.name);
    link_of_bone[i] = static_cast<int>(m.links.size());
    m.links.push_back(std::move(l));
  }
  return m;
}

planner::EffectorModel gripperEffector() {
  const GripperCollision g = gripperCollision();
  planner::EffectorModel m;
  m.name = "gripper";
  planner::EffectorLink palm;
  palm.name = "gripper_palm";
  palm.mesh = std::make_shared<const planner::ContactObject>(toPlanner(g.palm, "gripper_palm"));
  m.links.push_back(palm);
  const auto finger = std::make_shared<const planner::ContactObject>(toPlanner(g.finger, "finger"));
  for (int i = 0; i < 3; ++i) {
    planner::EffectorLink f;
    f.name = "finger" + std::to_string(i + 1);
    f.parent = 0;
    f.parent_from_link = g.palm_from_joint[static_cast<std::size_t>(i)];
    f.dofs.push_back({f.name + "_joint", g.axis, g.min_rad, g.max_rad});
    f.mesh = finger;
    m.links.push_back(f);
  }
  m.root_from_effector = g.palm_from_tool;
  return m;
}

}  // namespace intent::assets
