#include "app/rig_effector.hpp"

#include <charconv>
#include <map>

#include "app/diagnostic.hpp"

namespace intent::app {
namespace {

using Eigen::Isometry3d;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw InputError({file, 0, 0}, message);
}

}  // namespace

planner::GeneratorEffector rigHandEffector(const RigFile& rig, const std::string& side) {
  planner::GeneratorEffector e;
  e.kind = planner::GeneratorEffector::Kind::kHand;
  const std::string hand_bone = side + "Hand";
  const int hand = rig.boneIndex(hand_bone);
  if (hand < 0) fail(rig.file, "the rig has no bone '" + hand_bone + "': no " + side + " hand to grasp with");
  e.model.name = side + "_hand";
  std::map<std::string, int> link_of;
  for (std::size_t i = 0; i < rig.bones.size(); ++i) {
    const RigBone& b = rig.bones[i];
    if (!rig.isUnder(b.name, hand_bone)) continue;
    planner::EffectorLink l;
    l.name = b.name;
    const bool root = static_cast<int>(i) == hand;
    l.parent = root ? -1 : link_of.at(b.parent);
    if (!root)
      l.parent_from_link = Eigen::Translation3d(b.head - rig.bones[static_cast<std::size_t>(b.parent_index)].head) *
                           Isometry3d::Identity();
    for (const RigDof& d : b.dofs)
      if (!d.posture_key.empty()) l.dofs.push_back({d.posture_key, d.axis, d.min_rad, d.max_rad});
    if (!b.collision_parts.empty())
      for (const RigCapsule& c : b.collision_parts) l.capsules.push_back({c.a, c.b, c.radius_m});
    else if (b.collision)
      l.capsules.push_back({b.collision->a, b.collision->b, b.collision->radius_m});
    link_of[b.name] = static_cast<int>(e.model.links.size());
    e.model.links.push_back(std::move(l));
  }
  // A link's index by name (EffectorModel::find, kept here so the task-script compiler links
  // without the generator's effector code).
  auto linkIndex = [&](const std::string& name) {
    for (std::size_t i = 0; i < e.model.links.size(); ++i)
      if (e.model.links[i].name == name) return static_cast<int>(i);
    return -1;
  };
  planner::HandRoles& h = e.hand;
  h.palm = hand_bone;
  auto chain = [&](const std::string& finger, const std::vector<std::string>& segs) {
    planner::HandRoles::Chain c;
    for (const auto& seg : segs) {
      const std::string name = side + finger + seg;
      const int li = linkIndex(name);
      if (li < 0) return planner::HandRoles::Chain{};
      std::string key;
      for (const auto& d : e.model.links[static_cast<std::size_t>(li)].dofs)
        if (d.key.find("Spread") == std::string::npos) key = d.key;
      if (key.empty()) return planner::HandRoles::Chain{};
      c.links.push_back(name);
      c.keys.push_back(key);
    }
    return c;
  };
  h.thumb = chain("Thumb", {"Metacarpal", "Proximal", "Distal"});
  for (const char* f : {"Index", "Middle", "Ring", "Little"}) {
    auto c = chain(f, {"Proximal", "Intermediate", "Distal"});
    if (!c.links.empty()) h.fingers.push_back(c);
  }
  if (h.thumb.links.empty() || h.fingers.empty() || linkIndex(h.fingers[0].links[0]) < 0 ||
      h.fingers[0].links[0] != side + "IndexProximal")
    fail(rig.file, "the " + side + " hand has no finger bones with finger DOFs (" + side +
                       "ThumbMetacarpal..Distal and " + side +
                       "IndexProximal..Distal, each with a posture_key): it cannot grasp");
  if (const RigHand* rh = rig.findHand(side)) {
    h.palm_point = rh->palm_point;
    h.palm_normal = rh->palm_normal;
    h.finger_dir = rh->finger_dir;
  } else {
    fail(rig.file, "the rig has no `hands: " + side + "` contact geometry (palm point, normal, "
                   "finger direction) for the " + side + " hand");
  }
  if (const RigPosture* p = rig.findPosture("pinch")) h.pinch = p->values;
  for (const RigPosture& p : rig.postures) {
    double mm = 0;
    if (p.name.rfind("wrap_", 0) == 0 && p.name.size() > 7 &&
        p.name.compare(p.name.size() - 2, 2, "mm") == 0) {
      const std::string digits = p.name.substr(5, p.name.size() - 7);
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), mm);
      if (ec == std::errc() && end == digits.data() + digits.size())
        h.wrap_postures.push_back({mm / 1000.0, p.name});
    }
  }
  if (rig.findPosture("palm")) h.palm_posture = "palm";
  return e;
}

}  // namespace intent::app
