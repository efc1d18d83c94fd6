#include "planner/manipulation/carry_continuity.hpp"

#include <algorithm>
#include <utility>

namespace intent::planner {
namespace {

bool densify(const GraspAssigner& assigner, const CarryContinuity& limits, const CarryState& a,
             const CarryState& b, int depth, std::vector<CarryState>& out, std::int64_t* ik_calls) {
  std::vector<Eigen::VectorXd> mid_q(a.q.size());
  for (std::size_t m = 0; m < a.q.size(); ++m) mid_q[m] = 0.5 * (a.q[m] + b.q[m]);
  Eigen::Isometry3d mid_x = Eigen::Isometry3d::Identity();
  mid_x.translation() = 0.5 * (a.x.translation() + b.x.translation());
  mid_x.linear() = Eigen::Quaterniond(a.x.rotation())
                       .slerp(0.5, Eigen::Quaterniond(b.x.rotation()))
                       .toRotationMatrix();
  if (graspDrift(assigner.scene(), limits.object_radius_m, b, mid_q, mid_x) <=
      limits.max_grasp_drift_m) {
    out.push_back(b);
    return true;
  }
  if (depth == 0) return false;
  CarryState mid;
  mid.x = mid_x;
  if (assigner.track(a.posture, mid_x, limits.continuity_rad, mid.posture, ik_calls) !=
      Infeasibility::kFeasible)
    return false;
  mid.q = assigner.configuration(mid.posture, mid_x);
  return densify(assigner, limits, a, mid, depth - 1, out, ik_calls) &&
         densify(assigner, limits, mid, b, depth - 1, out, ik_calls);
}

}  // namespace

CarryState carryState(const GraspAssigner& assigner, PosedAssignment posture,
                      const Eigen::Isometry3d& x) {
  CarryState s;
  s.q = assigner.configuration(posture, x);
  s.posture = std::move(posture);
  s.x = x;
  return s;
}

double graspDrift(const ManipulationScene& scene, double object_radius_m, const CarryState& ref,
                  const std::vector<Eigen::VectorXd>& q, const Eigen::Isometry3d& x) {
  double worst = 0;
  for (int a : ref.posture.scene_arms) {
    const SceneArm& arm = scene.arms()[a];
    const Eigen::Isometry3d grip =
        scene.linkPose(arm.mechanism, ref.q[arm.mechanism], arm.effector_link).inverse() * ref.x;
    const Eigen::Isometry3d d =
        x.inverse() * scene.linkPose(arm.mechanism, q[arm.mechanism], arm.effector_link) * grip;
    worst = std::max(
        worst, d.translation().norm() + object_radius_m * Eigen::AngleAxisd(d.rotation()).angle());
  }
  return worst;
}

bool densifyCarry(const GraspAssigner& assigner, const CarryContinuity& limits, const CarryState& a,
                  const CarryState& b, std::vector<CarryState>& out, std::int64_t* ik_calls) {
  return densify(assigner, limits, a, b, limits.max_depth, out, ik_calls);
}

}  // namespace intent::planner
