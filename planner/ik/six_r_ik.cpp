#include "planner/ik/six_r_ik.hpp"

#include <algorithm>
#include <cmath>

namespace intent::planner {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// Paden-Kahan subproblem 1: the angle of the rotation about unit w taking u to v.
double subproblem1(const Eigen::Vector3d& w, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d up = u - w * w.dot(u), vp = v - w * w.dot(v);
  return std::atan2(w.dot(up.cross(vp)), up.dot(vp));
}

// Distance from point x to the line (p, w).
double lineDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d& w) {
  const Eigen::Vector3d d = x - p;
  return (d - w * w.dot(d)).norm();
}

// The representative of angle x + 2 pi k inside [lo, hi] nearest `ref`; false if none.
bool fitLimits(double x, double lo, double hi, double ref, double& out) {
  const double k_lo = std::ceil((lo - x) / kTwoPi - 1e-12);
  const double k_hi = std::floor((hi - x) / kTwoPi + 1e-12);
  if (k_lo > k_hi) return false;
  const double k_ref = std::clamp(std::round((ref - x) / kTwoPi), k_lo, k_hi);
  out = std::clamp(x + k_ref * kTwoPi, lo, hi);
  return true;
}

}  // namespace

Status extractSixRGeometry(const KinematicChain& chain, SixRGeometry& g) {
  if (chain.dof() != 6)
    return Status::failure(
        StatusCode::kInvalidInput,
        "6R IK: the chain has " + std::to_string(chain.dof()) + " movable joints, not 6");
  const KinematicTree& tree = chain.tree();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int v = 0;
  for (int j : chain.joints()) {
    const JointSpec& spec = tree.joint(j);
    pose = pose * spec.origin;
    if (spec.type == JointType::kFixed) continue;
    if (spec.type != JointType::kRevolute)
      return Status::failure(StatusCode::kInvalidInput,
                             "6R IK: joint '" + spec.name + "' is not revolute");
    g.axis[v] = (pose.linear() * spec.axis).normalized();
    g.point[v] = pose.translation();
    ++v;
  }
  g.tip_at_zero = pose;
  g.lower = chain.lowerLimits();
  g.upper = chain.upperLimits();

  const double eps = 1e-9;
  if (g.axis[1].cross(g.axis[2]).norm() > eps)
    return Status::failure(StatusCode::kInvalidInput, "6R IK: joints 2 and 3 are not parallel");
  if (g.axis[0].cross(g.axis[1]).norm() < 1e-6)
    return Status::failure(StatusCode::kInvalidInput, "6R IK: joint 1 is parallel to joint 2");
  if (g.axis[3].cross(g.axis[4]).norm() < 1e-6 || g.axis[4].cross(g.axis[5]).norm() < 1e-6)
    return Status::failure(StatusCode::kInvalidInput, "6R IK: consecutive wrist axes are parallel");
  // The point nearest the three wrist axes (least squares), then check they meet there.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int i = 3; i < 6; ++i) {
    const Eigen::Matrix3d projector =
        Eigen::Matrix3d::Identity() - g.axis[i] * g.axis[i].transpose();
    a += projector;
    b += projector * g.point[i];
  }
  g.wrist_centre = a.ldlt().solve(b);
  double scale = 1.0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, g.point[i].norm());
  for (int i = 3; i < 6; ++i) {
    if (lineDistance(g.wrist_centre, g.point[i], g.axis[i]) > 1e-9 * scale)
      return Status::failure(StatusCode::kInvalidInput,
                             "6R IK: wrist axes 4, 5, 6 do not meet in one point");
  }
  return Status::success();
}

SixRIk::SixRIk(SixRGeometry geometry) : geometry_(std::move(geometry)) {
  const SixRGeometry& g = geometry_;
  wrist_in_tip_ = g.tip_at_zero.inverse() * g.wrist_centre;
  const Eigen::Vector3d& w2 = g.axis[1];
  plane_a_ = w2.unitOrthogonal();
  plane_b_ = w2.cross(plane_a_);
  c0_ = (g.wrist_centre - g.point[0]).dot(w2);
  const Eigen::Vector3d d1 = g.point[2] - g.point[1], d2 = g.wrist_centre - g.point[2];
  v1_ = {d1.dot(plane_a_), d1.dot(plane_b_)};
  v2_ = {d2.dot(plane_a_), d2.dot(plane_b_)};
  sign3_ = g.axis[2].dot(w2) > 0 ? 1.0 : -1.0;
}

int SixRIk::solveRaw(const Eigen::Isometry3d& target, double reference_q1,
                     std::array<Vector6d, 8>& raw) const {
  const SixRGeometry& g = geometry_;
  const Eigen::Vector3d& w1 = g.axis[0];
  const Eigen::Vector3d& w2 = g.axis[1];
  const Eigen::Vector3d wrist = target * wrist_in_tip_;
  const Eigen::Matrix3d target_r = target.linear() * g.tip_at_zero.linear().transpose();
  int count = 0;

  // q1: the wrist centre's coordinate along axis 2 is fixed by the geometry;
  // (Rot(w1, -q1)(p - o1)) . w2 = c0 is a + b cos q1 + c sin q1 = c0.
  const Eigen::Vector3d p = wrist - g.point[0];
  const Eigen::Vector3d w2_par = w1.dot(w2) * w1, w2_perp = w2 - w2_par;
  const double a = p.dot(w2_par), b = p.dot(w2_perp), c = p.dot(w1.cross(w2_perp));
  const double rho = std::hypot(b, c);
  double q1s[2];
  double delta = 0;
  if (rho < 1e-12) {
    // Wrist centre on axis 1 (shoulder singularity): every q1 works if the offset along
    // axis 2 matches; keep the reference's.
    if (std::abs(c0_ - a) > 1e-9) return 0;
    q1s[0] = q1s[1] = reference_q1;
  } else {
    const double k1 = (c0_ - a) / rho;
    if (std::abs(k1) > 1 + 1e-12) return 0;
    const double phi = std::atan2(c, b);
    delta = std::acos(std::clamp(k1, -1.0, 1.0));
    q1s[0] = phi + delta;
    q1s[1] = phi - delta;
  }

  const double l1 = v1_.norm(), l2 = v2_.norm();
  const double ang_v1 = std::atan2(v1_.y(), v1_.x()), ang_v2 = std::atan2(v2_.y(), v2_.x());
  for (int i1 = 0; i1 < (delta > 0 ? 2 : 1); ++i1) {
    const double q1 = q1s[i1];
    // q2, q3: a planar two-link problem in the plane normal to axis 2.
    const Eigen::Vector3d p1 = g.point[0] + rotation(w1, -q1) * p - g.point[1];
    const Eigen::Vector2d target2(p1.dot(plane_a_), p1.dot(plane_b_));
    const double k3 = (target2.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    if (std::abs(k3) > 1 + 1e-12) continue;
    const double gamma = std::acos(std::clamp(k3, -1.0, 1.0));
    for (int i3 = 0; i3 < (gamma > 0 ? 2 : 1); ++i3) {
      const double rel = (i3 == 0 ? gamma : -gamma) - ang_v2 + ang_v1;  // rotation of v2 about w2
      const Eigen::Vector2d reach = v1_ + Eigen::Rotation2Dd(rel) * v2_;
      const double q2 = std::atan2(target2.y(), target2.x()) - std::atan2(reach.y(), reach.x());
      const double q3 = sign3_ * rel;
      // Wrist: Rot(w4, q4) Rot(w5, q5) Rot(w6, q6) = R123^T R_target M^T.
      const Eigen::Matrix3d r123 = rotation(w1, q1) * rotation(w2, q2) * rotation(g.axis[2], q3);
      const Eigen::Matrix3d rw = r123.transpose() * target_r;
      const Eigen::Vector3d &w4 = g.axis[3], &w5 = g.axis[4], &w6 = g.axis[5];
      // Subproblem 2: Rot(w4, q4) Rot(w5, q5) w6 = rw w6.
      const Eigen::Vector3d t = rw * w6;
      const double d45 = w4.dot(w5), den = d45 * d45 - 1;
      const double alpha = (d45 * w5.dot(w6) - w4.dot(t)) / den;
      const double beta = (d45 * w4.dot(t) - w5.dot(w6)) / den;
      const Eigen::Vector3d cross45 = w4.cross(w5);
      double gamma2 =
          (1.0 - alpha * alpha - beta * beta - 2 * alpha * beta * d45) / cross45.squaredNorm();
      if (gamma2 < -1e-9) continue;
      gamma2 = std::max(0.0, gamma2);
      const double gw = std::sqrt(gamma2);
      for (int iw = 0; iw < (gw > 0 ? 2 : 1); ++iw) {
        const Eigen::Vector3d z = alpha * w4 + beta * w5 + (iw == 0 ? gw : -gw) * cross45;
        const double q5 = subproblem1(w5, w6, z);
        const double q4 = subproblem1(w4, z, t);
        // Subproblem 1 for q6 on a vector normal to w6.
        const Eigen::Matrix3d r6 = (rotation(w4, q4) * rotation(w5, q5)).transpose() * rw;
        const Eigen::Vector3d x = w6.unitOrthogonal();
        const double q6 = subproblem1(w6, x, r6 * x);
        raw[count++] << q1, q2, q3, q4, q5, q6;
      }
    }
  }
  return count;
}

void SixRIk::solveAll(const Eigen::Isometry3d& target, const Vector6d& reference,
                      SixRSolutions& solutions) const {
  std::array<Vector6d, 8> raw;
  const int n = solveRaw(target, reference[0], raw);
  solutions.count = 0;
  for (int i = 0; i < n; ++i) {
    Vector6d q;
    bool ok = true;
    for (int j = 0; j < 6 && ok; ++j)
      ok = fitLimits(raw[i][j], geometry_.lower[j], geometry_.upper[j], reference[j], q[j]);
    if (!ok) continue;
    bool duplicate = false;
    for (int k = 0; k < solutions.count && !duplicate; ++k)
      duplicate = (solutions.q[k] - q).cwiseAbs().maxCoeff() < 1e-9;
    if (!duplicate) solutions.q[solutions.count++] = q;
  }
  // Closest to the reference first (insertion sort: at most 8 entries).
  for (int i = 1; i < solutions.count; ++i) {
    for (int k = i; k > 0 && (solutions.q[k] - reference).squaredNorm() <
                                 (solutions.q[k - 1] - reference).squaredNorm();
         --k)
      std::swap(solutions.q[k], solutions.q[k - 1]);
  }
}

Status SixRIk::solve(const Eigen::Isometry3d& target, const Vector6d& reference,
                     Vector6d& q) const {
  std::array<Vector6d, 8> raw;
  if (solveRaw(target, reference[0], raw) == 0)
    return Status::failure(StatusCode::kUnreachable,
                           "6R IK: the pose is outside the arm's workspace");
  SixRSolutions solutions;
  solveAll(target, reference, solutions);
  if (solutions.count == 0)
    return Status::failure(StatusCode::kJointLimits,
                           "6R IK: the pose is reachable only outside the joint limits");
  q = solutions.q[0];
  return Status::success();
}

}  // namespace intent::planner
