#include "planner/kinematics/puma_arm.hpp"

#include <cmath>

#include "planner/kinematics/tree_builder.hpp"

namespace intent::planner {

PumaParameters PumaParameters::puma560() {
  constexpr double kDeg = M_PI / 180.0;
  PumaParameters p;
  // alpha, a, d, offset, lower, upper.
  p.rows[0] = {0.0, 0.0, 0.0, 0.0, -160 * kDeg, 160 * kDeg};
  p.rows[1] = {-90 * kDeg, 0.0, 0.0, 0.0, -225 * kDeg, 45 * kDeg};
  p.rows[2] = {0.0, 0.4318, 0.1500, 0.0, -45 * kDeg, 225 * kDeg};
  p.rows[3] = {-90 * kDeg, -0.0203, 0.4318, 0.0, -110 * kDeg, 170 * kDeg};
  p.rows[4] = {90 * kDeg, 0.0, 0.0, 0.0, -100 * kDeg, 100 * kDeg};
  p.rows[5] = {-90 * kDeg, 0.0, 0.0, 0.0, -266 * kDeg, 266 * kDeg};
  p.base_height_m = 0.6604;
  p.flange_offset_m = 0.0563;
  return p;
}

KinematicTree buildPumaTree(const PumaParameters& parameters) {
  const std::string& n = parameters.prefix;
  TreeBuilder builder(n + "_base");
  std::string parent = n + "_base";
  for (int i = 0; i < 6; ++i) {
    const ModifiedDhRow& row = parameters.rows[i];
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    if (i == 0) origin.translation().z() = parameters.base_height_m;
    origin = origin * Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()) *
             Eigen::Translation3d(row.a, 0, 0) *
             Eigen::AngleAxisd(row.offset, Eigen::Vector3d::UnitZ()) *
             Eigen::Translation3d(0, 0, row.d);
    const std::string child = n + "_link" + std::to_string(i + 1);
    builder.addJoint(
        revoluteJoint(n + "_joint_" + std::to_string(i + 1), origin, Eigen::Vector3d::UnitZ(),
                      row.lower, row.upper, row.max_velocity, row.max_acceleration),
        parent, child);
    parent = child;
  }
  builder.addJoint(fixedJoint(n + "_flange_mount", translation(0, 0, parameters.flange_offset_m)),
                   parent, n + "_flange");
  return builder.build();
}

}  // namespace intent::planner
