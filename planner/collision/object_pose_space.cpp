#include "planner/collision/object_pose_space.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace intent::planner {
namespace {

Eigen::VectorXd bounds(const Eigen::Vector3d& position, double rotation) {
  Eigen::VectorXd b(6);
  b << position, rotation, rotation, rotation;
  return b;
}

const CollisionWorld& requireObject(const CollisionWorld& world) {
  if (world.objectBody() < 0) throw std::invalid_argument("ObjectPoseSpace: world has no object");
  return world;
}

}  // namespace

ObjectPoseSpace::ObjectPoseSpace(const CollisionWorld& world, WorldState base,
                                 const Eigen::Vector3d& position_lower,
                                 const Eigen::Vector3d& position_upper)
    : ConfigurationSpace(requireObject(world), bounds(position_lower, -std::numbers::pi),
                         bounds(position_upper, std::numbers::pi)),
      base_(std::move(base)),
      radius_(world.body(world.objectBody()).bounding_radius_m) {
  if (static_cast<int>(base_.arm_q.size()) != world.armCount()) {
    throw std::invalid_argument("ObjectPoseSpace: base state has the wrong number of arms");
  }
}

double ObjectPoseSpace::distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return (b.head<3>() - a.head<3>()).norm() + radius_ * (b.tail<3>() - a.tail<3>()).norm();
}

double ObjectPoseSpace::displacementBound(const Eigen::VectorXd& a,
                                          const Eigen::VectorXd& b) const {
  return distance(a, b);
}

bool ObjectPoseSpace::movesRelatively(BodyId a, BodyId b) const {
  const BodyId object = world().objectBody();
  return (a == object) != (b == object);
}

void ObjectPoseSpace::toWorldState(const Eigen::VectorXd& q, WorldState& state) const {
  state = base_;
  state.world_from_object = pose(q);
}

std::string ObjectPoseSpace::coordinateName(int i) const {
  static constexpr const char* kNames[6] = {"x", "y", "z", "rx", "ry", "rz"};
  return i >= 0 && i < 6 ? kNames[i] : "q" + std::to_string(i);
}

Eigen::Isometry3d ObjectPoseSpace::pose(const Eigen::VectorXd& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = q.head<3>();
  const Eigen::Vector3d r = q.tail<3>();
  const double angle = r.norm();
  if (angle > 0.0) pose.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  return pose;
}

Eigen::Vector3d ObjectPoseSpace::uniformRotationVector(Random& random) {
  // Shoemake 1992: three uniforms give a unit quaternion uniform on S^3.
  const double u1 = random.uniform01(), u2 = random.uniform01(), u3 = random.uniform01();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double two_pi = 2.0 * std::numbers::pi;
  Eigen::Quaterniond q(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2),
                       a * std::cos(two_pi * u2), b * std::sin(two_pi * u3));
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // angle in [0, pi]
  const double s = q.vec().norm();
  if (s < 1e-15) return Eigen::Vector3d::Zero();
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

Eigen::VectorXd ObjectPoseSpace::configuration(const Eigen::Isometry3d& pose) {
  Eigen::VectorXd q(6);
  const Eigen::AngleAxisd aa(pose.linear());
  q << pose.translation(), aa.angle() * aa.axis();
  return q;
}

}  // namespace intent::planner
