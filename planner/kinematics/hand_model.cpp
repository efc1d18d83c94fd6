#include "planner/kinematics/hand_model.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

namespace intent::planner {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Phalanx lengths as fractions of hand length, after Buchholz, Armstrong & Goldstein
// (1992) "Anthropometric data for describing the kinematics of the human hand".
struct FingerGeometry {
  const char* name;
  double base_y;      // MCP position across the palm, fraction of hand length (+ = thumb side)
  double base_z;      // MCP position along the hand, fraction of hand length
  double lengths[3];  // proximal, intermediate, distal
  double radius;      // capsule radius, fraction of hand length
};
constexpr FingerGeometry kFingers[4] = {
    {"Index", 0.095, 0.47, {0.245, 0.143, 0.097}, 0.045},
    {"Middle", 0.032, 0.46, {0.266, 0.170, 0.108}, 0.047},
    {"Ring", -0.032, 0.45, {0.244, 0.165, 0.107}, 0.044},
    {"Little", -0.092, 0.42, {0.204, 0.117, 0.093}, 0.040},
};
constexpr double kThumbLengths[3] = {0.251, 0.196, 0.158};  // metacarpal, proximal, distal

Eigen::Isometry3d place(const Eigen::Vector3d& t, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.translation() = t;
  iso.linear() = r;
  return iso;
}

}  // namespace

std::vector<std::pair<std::string, FingerSegment>> HandModel::appendTo(
    TreeBuilder& builder, const std::string& hand_link, ArmSide side, double hand_length_m,
    const std::string& prefix_in) {
  if (!(hand_length_m > 0)) throw std::invalid_argument("HandModel: hand length must be positive");
  const std::string prefix =
      !prefix_in.empty() ? prefix_in : (side == ArmSide::kRight ? "right" : "left");
  const double h = hand_length_m;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const Eigen::Matrix3d id = Eigen::Matrix3d::Identity();
  const double v = 4.0, a = 20.0;  // finger joint speed limits [rad/s], [rad/s^2]

  // Collect the right hand's specs, mirror them for the left (as HumanArm does).
  struct Pending {
    JointSpec spec;
    std::string parent, child;
  };
  std::vector<Pending> pending;
  std::vector<std::pair<std::string, FingerSegment>> segments;

  // Thumb: the metacarpal leaves the base of the palm towards the thumb side, tilted 40
  // deg from the hand's axis; its three joints flex towards the palm (-x), the first one
  // (carpometacarpal) swinging the thumb in front of the palm (opposition).
  const Eigen::Matrix3d thumb_tilt = Eigen::AngleAxisd(40 * kDeg, x).toRotationMatrix();
  const std::string thumb[3] = {prefix + "ThumbMetacarpal", prefix + "ThumbProximal",
                                prefix + "ThumbDistal"};
  pending.push_back(
      {revoluteJoint(thumb[0] + "Flexion", place({-0.03 * h, 0.10 * h, -0.12 * h}, thumb_tilt), y,
                     0.0, 70 * kDeg, v, a),
       hand_link, thumb[0]});
  pending.push_back({revoluteJoint(thumb[1] + "Flexion", place({0, 0, -kThumbLengths[0] * h}, id),
                                   y, -10 * kDeg, 60 * kDeg, v, a),
                     thumb[0], thumb[1]});
  pending.push_back({revoluteJoint(thumb[2] + "Flexion", place({0, 0, -kThumbLengths[1] * h}, id),
                                   y, -15 * kDeg, 80 * kDeg, v, a),
                     thumb[1], thumb[2]});
  for (int s = 0; s < 3; ++s) segments.push_back({thumb[s], {0, kThumbLengths[s] * h, 0.05 * h}});

  for (const FingerGeometry& g : kFingers) {
    const std::string base = prefix + g.name;
    const std::string spread = base + "ProximalSpread", proximal = base + "Proximal",
                      intermediate = base + "Intermediate", distal = base + "Distal";
    // Spread about the palm normal (x), then three flexions about y towards the palm.
    pending.push_back({revoluteJoint(base + "Spread", place({0, g.base_y * h, -g.base_z * h}, id),
                                     x, -15 * kDeg, 15 * kDeg, v, a),
                       hand_link, spread});
    pending.push_back({revoluteJoint(proximal + "Flexion", Eigen::Isometry3d::Identity(), y,
                                     -20 * kDeg, 90 * kDeg, v, a),
                       spread, proximal});
    pending.push_back({revoluteJoint(intermediate + "Flexion", place({0, 0, -g.lengths[0] * h}, id),
                                     y, 0.0, 100 * kDeg, v, a),
                       proximal, intermediate});
    pending.push_back({revoluteJoint(distal + "Flexion", place({0, 0, -g.lengths[1] * h}, id), y,
                                     0.0, 80 * kDeg, v, a),
                       intermediate, distal});
    segments.push_back({proximal, {0, g.lengths[0] * h, g.radius * h}});
    segments.push_back({intermediate, {0, g.lengths[1] * h, g.radius * h}});
    segments.push_back({distal, {0, g.lengths[2] * h, 0.9 * g.radius * h}});
  }

  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (side == ArmSide::kLeft) m(0, 0) = -1;
  for (Pending& p : pending) {
    if (side == ArmSide::kLeft) p.spec.axis = -(m * p.spec.axis);
    p.spec.origin.translation() = m * p.spec.origin.translation();
    p.spec.origin.linear() = m * p.spec.origin.linear() * m;
    builder.addJoint(p.spec, p.parent, p.child);
  }
  return segments;
}

HandModel::HandModel(ArmSide side, double hand_length_m, std::string prefix) {
  const std::string p = !prefix.empty() ? prefix : (side == ArmSide::kRight ? "right" : "left");
  TreeBuilder builder(p + "Hand");
  const auto segments = appendTo(builder, p + "Hand", side, hand_length_m, p);
  tree_ = builder.build();
  for (const auto& [name, segment] : segments) {
    FingerSegment s = segment;
    s.link = tree_.findLink(name);
    segments_.push_back(s);
    capsules_.push_back(
        {s.link, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -s.length_m), s.radius_m});
  }
}

HandModel::HandModel(const HandGeometry& g) : hand_from_bone_(g.hand_from_bone) {
  const std::string p =
      !g.prefix.empty() ? g.prefix : (g.side == ArmSide::kRight ? "right" : "left");
  const std::string bone = !g.bone_link.empty() ? g.bone_link : p + "HandBone";
  const double v = 4.0, a = 20.0;  // finger joint speed limits [rad/s], [rad/s^2]
  TreeBuilder builder(p + "Hand");
  builder.addJoint(fixedJoint(bone + "Mount", g.hand_from_bone), p + "Hand", bone);
  int next_posture = 0;
  for (const FingerBoneSpec& b : g.bones) {
    const std::string parent = b.parent.empty() ? bone : b.parent;
    if (builder.findLink(parent) < 0)
      throw std::invalid_argument("HandModel: finger bone '" + b.name + "' has unknown parent '" +
                                  parent + "'");
    if (b.dofs.empty()) {
      builder.addJoint(fixedJoint(b.name + "Mount", b.parent_from_bone), parent, b.name);
      continue;
    }
    // One revolute joint per DOF; all but the last end in an intermediate link, so the bone's
    // link is parent_from_bone * R(axis_1, q_1) * R(axis_2, q_2) ...
    std::string from = parent;
    for (size_t d = 0; d < b.dofs.size(); ++d) {
      const FingerDofSpec& dof = b.dofs[d];
      if (dof.posture_index != next_posture)
        throw std::invalid_argument(
            "HandModel: DOF '" + dof.name + "' of '" + b.name + "' drives posture value " +
            std::to_string(dof.posture_index) + ", expected " + std::to_string(next_posture) +
            " (" + (next_posture < kDof ? postureKeys()[next_posture] : "none") + ")");
      ++next_posture;
      if (!(std::abs(dof.axis.norm() - 1.0) < 1e-6))
        throw std::invalid_argument("HandModel: DOF '" + dof.name + "' of '" + b.name +
                                    "' has a non-unit axis");
      std::string name = dof.name;
      if (!name.empty()) name[0] = static_cast<char>(std::toupper(name[0]));
      const std::string to = d + 1 == b.dofs.size() ? b.name : b.name + "." + dof.name;
      builder.addJoint(
          revoluteJoint(b.name + name, d == 0 ? b.parent_from_bone : Eigen::Isometry3d::Identity(),
                        dof.axis.normalized(), dof.lower, dof.upper, v, a),
          from, to);
      from = to;
    }
  }
  if (next_posture != kDof)
    throw std::invalid_argument("HandModel: the finger bones drive " +
                                std::to_string(next_posture) + " posture values, expected 19 (" +
                                postureKeys()[next_posture] + " is missing)");
  tree_ = builder.build();
  bone_link_ = tree_.findLink(bone);
  if (g.bone_capsule) {
    LinkCapsule c = *g.bone_capsule;
    c.link = bone_link_;
    capsules_.push_back(c);
  }
  for (const FingerBoneSpec& b : g.bones) {
    if (!b.capsule) continue;
    LinkCapsule c = *b.capsule;
    c.link = tree_.findLink(b.name);
    capsules_.push_back(c);
  }
}

const std::array<std::string, HandModel::kDof>& HandModel::postureKeys() {
  static const std::array<std::string, kDof> keys = {
      "thumbMetacarpal", "thumbProximal",      "thumbDistal",  "indexSpread",
      "indexProximal",   "indexIntermediate",  "indexDistal",  "middleSpread",
      "middleProximal",  "middleIntermediate", "middleDistal", "ringSpread",
      "ringProximal",    "ringIntermediate",   "ringDistal",   "littleSpread",
      "littleProximal",  "littleIntermediate", "littleDistal"};
  return keys;
}

int HandModel::postureIndex(const std::string& key) {
  const auto& keys = postureKeys();
  for (int i = 0; i < kDof; ++i)
    if (keys[i] == key) return i;
  return -1;
}

Eigen::VectorXd HandModel::openPosture() {
  return Eigen::VectorXd::Zero(kDof);
}

Eigen::VectorXd HandModel::fistPosture() {
  Eigen::VectorXd q(kDof);
  q << 50 * kDeg, 40 * kDeg, 50 * kDeg,    // thumb
      0, 85 * kDeg, 95 * kDeg, 60 * kDeg,  // index
      0, 85 * kDeg, 95 * kDeg, 60 * kDeg,  // middle
      0, 85 * kDeg, 95 * kDeg, 60 * kDeg,  // ring
      0, 85 * kDeg, 95 * kDeg, 60 * kDeg;  // little
  return q;
}

void HandModel::linkPoses(const Eigen::Isometry3d& world_from_hand, const Eigen::VectorXd& posture,
                          std::vector<Eigen::Isometry3d>& world_from_link) const {
  tree_.forwardKinematics(posture, world_from_link, world_from_hand);
}

}  // namespace intent::planner
