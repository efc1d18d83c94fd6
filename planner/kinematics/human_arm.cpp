#include "planner/kinematics/human_arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/kinematics/tree_builder.hpp"

namespace intent::planner {

HumanArmParameters HumanArmParameters::fromStature(double stature_m, ArmSide side,
                                                   const Eigen::Isometry3d& parent_from_shoulder) {
  HumanArmParameters p;
  p.side = side;
  p.parent_from_shoulder = parent_from_shoulder;
  p.upper_arm_length_m = 0.186 * stature_m;
  p.forearm_length_m = 0.146 * stature_m;
  p.hand_length_m = 0.108 * stature_m;
  return p;
}

HumanArmParameters HumanArmParameters::fromRestPose(ArmSide side, const Eigen::Vector3d& shoulder,
                                                    const Eigen::Vector3d& elbow,
                                                    const Eigen::Vector3d& wrist,
                                                    const Eigen::Vector3d& hand_end,
                                                    const Eigen::Vector3d& body_up,
                                                    const Eigen::Vector3d& body_forward) {
  HumanArmParameters p;
  p.side = side;
  p.upper_arm_length_m = (elbow - shoulder).norm();
  p.forearm_length_m = (wrist - elbow).norm();
  p.hand_length_m = (hand_end - wrist).norm();
  // Orthonormal shoulder frame: z = up, y = forward made perpendicular to up, x = y x z.
  const Eigen::Vector3d z = body_up.normalized();
  const Eigen::Vector3d y = (body_forward - body_forward.dot(z) * z);
  if (!(y.norm() > 1e-9) || !(body_up.norm() > 1e-9))
    throw std::invalid_argument("HumanArm: body up and forward directions are degenerate");
  Eigen::Matrix3d r;
  r.col(1) = y.normalized();
  r.col(2) = z;
  r.col(0) = r.col(1).cross(r.col(2));
  p.parent_from_shoulder.linear() = r;
  p.parent_from_shoulder.translation() = shoulder;
  if (!(p.upper_arm_length_m > 0 && p.forearm_length_m > 0 && p.hand_length_m > 0))
    throw std::invalid_argument("HumanArm: rest-pose joints coincide");
  return p;
}

Eigen::Matrix3d HumanArm::mirror() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (parameters_.side == ArmSide::kLeft) m(0, 0) = -1;
  return m;
}

HumanArm::HumanArm(HumanArmParameters parameters) : parameters_(std::move(parameters)) {
  const HumanArmParameters& p = parameters_;
  if (!(p.upper_arm_length_m > 0 && p.forearm_length_m > 0 && p.hand_length_m > 0))
    throw std::invalid_argument("HumanArm: segment lengths must be positive");
  prefix_ = !p.prefix.empty() ? p.prefix : (p.side == ArmSide::kRight ? "right" : "left");
  const HumanArmLimits& l = p.limits;
  const double v = p.max_velocity, a = p.max_acceleration;

  // The right arm's joints in its shoulder frame; mirrored below for the left arm.
  const Eigen::Isometry3d id = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  TreeBuilder builder("root");
  const std::string& n = prefix_;
  builder.addJoint(fixedJoint(n + "ShoulderMount", p.parent_from_shoulder), "root",
                   n + "ShoulderFrame");
  std::vector<JointSpec> arm = {
      revoluteJoint(n + "ShoulderYaw", id, -z, l.yaw_lower, l.yaw_upper, v, a),
      revoluteJoint(n + "ShoulderElevation", id, x, l.elevation_lower, l.elevation_upper, v, a),
      // omega = twist + eta (HumanArmLimits): its box holds every twist at every yaw.
      revoluteJoint(n + "HumeralRotation", id, z, l.humeral_lower + l.yaw_lower,
                    l.humeral_upper + l.yaw_upper, v, a),
      revoluteJoint(n + "ElbowFlexion", translation(0, 0, -p.upper_arm_length_m), x, l.elbow_lower,
                    l.elbow_upper, v, a),
      revoluteJoint(n + "ForearmPronation", id, z, l.pronation_lower, l.pronation_upper, v, a),
      revoluteJoint(n + "WristFlexion", translation(0, 0, -p.forearm_length_m), y, l.flexion_lower,
                    l.flexion_upper, v, a),
      revoluteJoint(n + "WristDeviation", id, x, l.deviation_lower, l.deviation_upper, v, a),
  };
  // Mirror: a rotation about axis a, reflected by M, is a rotation about -(M a) by the
  // same angle, and translations map to M t; so the left arm at q mirrors the right at q.
  const Eigen::Matrix3d m = mirror();
  for (JointSpec& spec : arm) {
    spec.axis = p.side == ArmSide::kLeft ? Eigen::Vector3d(-(m * spec.axis)) : spec.axis;
    spec.origin.translation() = m * spec.origin.translation();
    spec.origin.linear() = m * spec.origin.linear() * m;
  }
  const std::string links[] = {n + "UpperArmYaw",   n + "UpperArmElevation", n + "UpperArm",
                               n + "LowerArmElbow", n + "LowerArm",          n + "HandFlexion",
                               n + "Hand"};
  std::string parent = n + "ShoulderFrame";
  for (int i = 0; i < kDof; ++i) {
    builder.addJoint(arm[i], parent, links[i]);
    parent = links[i];
  }
  tree_ = builder.build();
  hand_link_ = tree_.findLink(n + "Hand");
  shoulder_link_ = tree_.findLink(n + "ShoulderFrame");
}

Eigen::Isometry3d HumanArm::handPose(const Eigen::VectorXd& q) const {
  return tree_.linkPose(q, hand_link_);
}

void HumanArm::segmentDirections(const Eigen::VectorXd& q, Eigen::Vector3d& upper_arm,
                                 Eigen::Vector3d& forearm) const {
  // In the right-arm convention: R_sh = Rz(-eta) Rx(theta) Rz(omega), elbow about x.
  const Eigen::Matrix3d shoulder =
      (Eigen::AngleAxisd(-q[kYaw], Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(q[kElevation], Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(q[kHumeralRotation], Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::Matrix3d elbow =
      shoulder * Eigen::AngleAxisd(q[kElbowFlexion], Eigen::Vector3d::UnitX()).toRotationMatrix();
  upper_arm = -shoulder.col(2);
  forearm = -elbow.col(2);
}

ArmAngles HumanArm::armAngles(const Eigen::VectorXd& q) const {
  Eigen::Vector3d u, f;
  segmentDirections(q, u, f);
  return armAnglesFromDirections(u, f);
}

Eigen::Vector3d upperArmDirection(const ArmAngles& a) {
  return {std::sin(a.theta) * std::sin(a.eta), std::sin(a.theta) * std::cos(a.eta),
          -std::cos(a.theta)};
}

Eigen::Vector3d forearmDirection(const ArmAngles& a) {
  return {std::sin(a.beta) * std::sin(a.alpha), std::sin(a.beta) * std::cos(a.alpha),
          std::cos(a.beta)};
}

ArmAngles armAnglesFromDirections(const Eigen::Vector3d& upper_arm,
                                  const Eigen::Vector3d& forearm) {
  const Eigen::Vector3d u = upper_arm.normalized(), f = forearm.normalized();
  ArmAngles a;
  a.theta = std::acos(std::clamp(-u.z(), -1.0, 1.0));
  a.eta = std::atan2(u.x(), u.y());
  a.beta = std::acos(std::clamp(f.z(), -1.0, 1.0));
  a.alpha = std::atan2(f.x(), f.y());
  return a;
}

double HumanArm::humeralTwist(const Eigen::VectorXd& q) const {
  const HumanArmLimits& l = parameters_.limits;
  const double mid = 0.5 * (l.humeral_lower + l.humeral_upper);
  return mid + std::remainder(q[kHumeralRotation] - q[kYaw] - mid, 2 * M_PI);
}

bool HumanArm::withinLimits(const Eigen::VectorXd& q) const {
  const HumanArmLimits& l = parameters_.limits;
  const double twist = humeralTwist(q);
  return tree_.withinLimits(q) && twist >= l.humeral_lower - 1e-9 && twist <= l.humeral_upper + 1e-9;
}

}  // namespace intent::planner
