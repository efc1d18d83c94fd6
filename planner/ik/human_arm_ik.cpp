#include "planner/ik/human_arm_ik.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace intent::planner {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// The swivel circle of the elbow for a wrist at w (shoulder at the origin).
struct SwivelCircle {
  Eigen::Vector3d centre, u, v;
  double radius = 0;
  Eigen::Vector3d elbow(double phi) const {
    return centre + radius * (std::cos(phi) * u + std::sin(phi) * v);
  }
};

SwivelCircle swivelCircle(const Eigen::Vector3d& w, double lu, double lf) {
  const double d = w.norm();
  const Eigen::Vector3d n = w / d;
  const double cos_g = std::clamp((lu * lu + d * d - lf * lf) / (2 * lu * d), -1.0, 1.0);
  SwivelCircle circle;
  circle.centre = lu * cos_g * n;
  circle.radius = lu * std::sqrt(std::max(0.0, 1 - cos_g * cos_g));
  // phi = 0 puts the elbow lowest (a = straight down); when the wrist is straight below
  // or above the shoulder, "lowest" is undefined and backward (-y) is used instead.
  Eigen::Vector3d a(0, 0, -1);
  Eigen::Vector3d u = a - a.dot(n) * n;
  if (u.norm() < 1e-9) {
    a = Eigen::Vector3d(0, -1, 0);
    u = a - a.dot(n) * n;
  }
  circle.u = u.normalized();
  circle.v = n.cross(circle.u);
  return circle;
}

// The representative of angle x (mod 2 pi) inside [lo, hi] nearest the range's middle,
// or, if none is inside, the one closest to the range.
double wrapInto(double x, double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  x = mid + std::remainder(x - mid, kTwoPi);
  return x;
}

double excess(double x, double lo, double hi) {
  return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
}

// One candidate posture (right-arm convention) and how far it is outside the limits.
struct Candidate {
  double q[7] = {0, 0, 0, 0, 0, 0, 0};
  double shoulder_excess = std::numeric_limits<double>::infinity();
  double wrist_excess = std::numeric_limits<double>::infinity();
  double phi = 0;
  double total() const { return shoulder_excess + wrist_excess; }
};

Eigen::Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}
Eigen::Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

// Shoulder angles (both Euler branches) and wrist angles for one swivel angle.
Candidate evaluate(const SwivelCircle& circle, double phi, const Eigen::Vector3d& w, double lu,
                   double lf, double elbow, const Eigen::Matrix3d* hand, const HumanArmLimits& l) {
  const Eigen::Vector3d e = circle.elbow(phi);
  const Eigen::Vector3d u = e / lu, f = (w - e) / lf;
  Candidate c;
  c.phi = phi;
  const double theta0 = std::acos(std::clamp(-u.z(), -1.0, 1.0));
  double eta0 = std::atan2(u.x(), u.y());
  if (std::sin(theta0) < 1e-9) eta0 = std::clamp(0.0, l.yaw_lower, l.yaw_upper);  // arm vertical
  // The two Euler branches (theta, eta, omega) and (-theta, eta + pi, omega + pi) are the
  // same shoulder rotation; keep the one nearer the limits.
  Eigen::Matrix3d shoulder;
  for (int branch = 0; branch < 2; ++branch) {
    const double theta = branch == 0 ? theta0 : -theta0;
    const double eta = wrapInto(branch == 0 ? eta0 : eta0 + M_PI, l.yaw_lower, l.yaw_upper);
    const Eigen::Matrix3d r0 = rotZ(-eta) * rotX(theta);
    const Eigen::Vector3d fl = r0.transpose() * f;
    // The humeral-rotation limits bound the twist about the upper arm measured from the
    // shortest swing off the hanging arm (Codman's paradox): R = Rz(-eta) Rx(theta) Rz(omega)
    // = swing * Rz(omega - eta), so twist = omega - eta (HumanArmLimits).
    const double twist = wrapInto(std::atan2(-fl.x(), fl.y()) - eta, l.humeral_lower,
                                  l.humeral_upper);
    const double omega = twist + eta;
    const double violation = excess(eta, l.yaw_lower, l.yaw_upper) +
                             excess(theta, l.elevation_lower, l.elevation_upper) +
                             excess(twist, l.humeral_lower, l.humeral_upper);
    if (branch == 0 || violation < c.shoulder_excess) {
      c.q[HumanArm::kYaw] = eta;
      c.q[HumanArm::kElevation] = theta;
      c.q[HumanArm::kHumeralRotation] = omega;
      c.shoulder_excess = violation;
      if (branch == 0) shoulder = r0 * rotZ(omega);
    }
  }
  c.q[HumanArm::kElbowFlexion] = elbow;
  c.wrist_excess = 0;
  if (hand) {
    // Spherical wrist (§4.2): W = R_forearm^T R_hand = Rz(pronation) Ry(flexion) Rx(deviation).
    const Eigen::Matrix3d wr = (shoulder * rotX(elbow)).transpose() * (*hand);
    const double pronation = std::atan2(wr(1, 0), wr(0, 0));
    const double flexion = std::asin(std::clamp(-wr(2, 0), -1.0, 1.0));
    const double deviation = std::atan2(wr(2, 1), wr(2, 2));
    c.q[HumanArm::kPronation] = pronation;
    c.q[HumanArm::kWristFlexion] = flexion;
    c.q[HumanArm::kWristDeviation] = deviation;
    c.wrist_excess = excess(pronation, l.pronation_lower, l.pronation_upper) +
                     excess(flexion, l.flexion_lower, l.flexion_upper) +
                     excess(deviation, l.deviation_lower, l.deviation_upper);
  }
  return c;
}

}  // namespace

HumanArmIk::HumanArmIk(const HumanArm& arm, HumanArmIkOptions options)
    : arm_(&arm), options_(options), chain_(arm.tree(), 0, arm.handLink()) {}

Status HumanArmIk::solve(const Eigen::Isometry3d& parent_from_hand,
                         HumanArmIkSolution& solution) const {
  return solveFrom(parent_from_hand, nullptr, solution);
}

Status HumanArmIk::solveAtSwivel(const Eigen::Isometry3d& parent_from_hand, double swivel_rad,
                                 HumanArmIkSolution& solution) const {
  return solveFrom(parent_from_hand, &swivel_rad, solution);
}

double HumanArmIk::swivelOf(const Eigen::VectorXd& q,
                            const Eigen::Isometry3d& parent_from_hand) const {
  const HumanArmParameters& p = arm_->parameters();
  const Eigen::Vector3d wrist =
      arm_->mirror() * (p.parent_from_shoulder.inverse() * parent_from_hand).translation();
  const SwivelCircle circle = swivelCircle(wrist, p.upper_arm_length_m, p.forearm_length_m);
  // The upper arm's direction for (eta, theta) (evaluate() below: theta = acos(-u.z),
  // eta = atan2(u.x, u.y)); canonical (right-arm) values for either arm.
  const double eta = q[HumanArm::kYaw], theta = q[HumanArm::kElevation];
  const Eigen::Vector3d u(std::sin(theta) * std::sin(eta), std::sin(theta) * std::cos(eta),
                          -std::cos(theta));
  const Eigen::Vector3d offset = p.upper_arm_length_m * u - circle.centre;
  return std::atan2(offset.dot(circle.v), offset.dot(circle.u));
}

Status HumanArmIk::solveFrom(const Eigen::Isometry3d& parent_from_hand, const double* start_swivel,
                             HumanArmIkSolution& solution) const {
  // Into the right-arm shoulder frame: undo the shoulder placement, then mirror.
  const Eigen::Isometry3d shoulder_from_hand =
      arm_->parameters().parent_from_shoulder.inverse() * parent_from_hand;
  const Eigen::Matrix3d m = arm_->mirror();
  const Eigen::Vector3d wrist = m * shoulder_from_hand.translation();
  const Eigen::Matrix3d hand = m * shoulder_from_hand.linear() * m;
  Status status = solveCanonical(wrist, &hand, start_swivel, solution);
  // Outside the reach, or an elbow flexion out of range: no swivel angle can help.
  if (!status.ok() && solution.swivel_candidates == 0) return status;

  // §4.3 final adjustment: exact pose, within limits, with least joint motion.
  if (!refine(parent_from_hand, solution.q, solution.refinement_iterations)) {
    const std::string why = status.ok() ? std::string("human arm IK") : status.message;
    return Status::failure(StatusCode::kJointLimits,
                           why +
                               "; the closest posture within the limits still misses the hand "
                               "pose after " +
                               std::to_string(solution.refinement_iterations) +
                               " final-adjustment steps");
  }
  return Status::success();
}

Status HumanArmIk::solvePosition(const Eigen::Vector3d& wrist_in_parent,
                                 HumanArmIkSolution& solution) const {
  const Eigen::Vector3d wrist =
      arm_->mirror() * (arm_->parameters().parent_from_shoulder.inverse() * wrist_in_parent);
  return solveCanonical(wrist, nullptr, nullptr, solution);
}

Status HumanArmIk::solveCanonical(const Eigen::Vector3d& wrist, const Eigen::Matrix3d* hand,
                                  const double* start_swivel,
                                  HumanArmIkSolution& solution) const {
  const HumanArmParameters& p = arm_->parameters();
  const HumanArmLimits& l = p.limits;
  const double lu = p.upper_arm_length_m, lf = p.forearm_length_m;
  const double d = wrist.norm();
  solution.q = Eigen::VectorXd::Zero(HumanArm::kDof);
  solution.swivel_candidates = 0;
  solution.refinement_iterations = 0;
  if (d > lu + lf - 1e-12 || d < std::abs(lu - lf) + 1e-12)
    return Status::failure(StatusCode::kUnreachable,
                           "human arm IK: the wrist target is " + std::to_string(d) +
                               " m from the shoulder, outside the reach " +
                               std::to_string(std::abs(lu - lf)) + " .. " +
                               std::to_string(lu + lf) + " m");
  // The elbow flexion is fixed by the shoulder-wrist distance.
  const double elbow =
      M_PI - std::acos(std::clamp((lu * lu + lf * lf - d * d) / (2 * lu * lf), -1.0, 1.0));
  if (elbow < l.elbow_lower || elbow > l.elbow_upper)
    return Status::failure(StatusCode::kJointLimits,
                           "human arm IK: the wrist target needs an elbow flexion of " +
                               std::to_string(elbow * 180 / M_PI) + " deg, outside its limits");

  // 1. The model's elbow gives the swivel angle phi0.
  const SwivelCircle circle = swivelCircle(wrist, lu, lf);
  solution.model_angles = soechtingFlanders(wrist, options_.model);
  const Eigen::Vector3d model_elbow = lu * upperArmDirection(solution.model_angles);
  const Eigen::Vector3d offset = model_elbow - circle.centre;
  solution.model_swivel_rad = std::atan2(offset.dot(circle.v), offset.dot(circle.u));
  // Where the search starts: the model's swivel, or the caller's.
  const double phi0 =
      start_swivel ? std::remainder(*start_swivel, kTwoPi) : solution.model_swivel_rad;

  Candidate chosen = evaluate(circle, phi0, wrist, lu, lf, elbow, hand, l);
  Candidate closest = chosen;
  int tried = 1;
  if (chosen.total() > 0) {
    // 2./3. Sweep the swivel. A shoulder violation moves the elbow upward first (|phi|
    // grows towards the top of the circle), then downward; a wrist-only violation tries
    // the nearest angles first, alternating sides.
    const double up = phi0 >= 0 ? 1.0 : -1.0;
    const bool shoulder_first = chosen.shoulder_excess > 0;
    const int steps = static_cast<int>(std::ceil(kTwoPi / options_.swivel_step_rad));
    const double step = kTwoPi / steps;
    const int up_steps = static_cast<int>(std::floor((M_PI - std::abs(phi0)) / step));
    // Violation at grid point phi0 + m step (m mod steps), for the local search below.
    std::vector<double> violation(steps, 0.0);
    violation[0] = chosen.total();
    bool found = false;
    for (int k = 1; k < steps && !found; ++k) {
      int grid;  // offset from phi0, in steps
      if (shoulder_first) {
        grid = k <= up_steps ? static_cast<int>(up) * k : -static_cast<int>(up) * (k - up_steps);
      } else {
        const int half = (k + 1) / 2;
        grid = (k % 2 == 1) ? static_cast<int>(up) * half : -static_cast<int>(up) * half;
      }
      const Candidate c = evaluate(circle, phi0 + grid * step, wrist, lu, lf, elbow, hand, l);
      ++tried;
      violation[((grid % steps) + steps) % steps] = c.total();
      if (c.total() == 0) {
        chosen = c;
        found = true;
      } else if (c.shoulder_excess < closest.shoulder_excess ||
                 (c.shoulder_excess == closest.shoulder_excess &&
                  c.wrist_excess < closest.wrist_excess)) {
        closest = c;
      }
    }
    if (!found) {
      // The feasible swivel range can be narrower than the grid (near the shoulder's
      // singularity, theta ~ 0, the Euler angles turn quickly with phi): refine the
      // deepest local minima of the violation by golden-section search.
      std::vector<int> minima;
      for (int m = 0; m < steps; ++m) {
        const double here = violation[m];
        if (here <= violation[(m + 1) % steps] && here <= violation[(m + steps - 1) % steps])
          minima.push_back(m);
      }
      std::sort(minima.begin(), minima.end(),
                [&](int a, int b) { return violation[a] < violation[b]; });
      if (minima.size() > 4) minima.resize(4);
      const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int m : minima) {
        double a = phi0 + (m - 1) * step, b = phi0 + (m + 1) * step;
        double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
        Candidate c1 = evaluate(circle, x1, wrist, lu, lf, elbow, hand, l);
        Candidate c2 = evaluate(circle, x2, wrist, lu, lf, elbow, hand, l);
        tried += 2;
        for (int it = 0; it < 40 && !found; ++it) {
          for (const Candidate* c : {&c1, &c2}) {
            if (c->total() == 0 && !found) {
              chosen = *c;
              found = true;
            } else if (c->total() < closest.total()) {
              closest = *c;
            }
          }
          if (found) break;
          if (c1.total() < c2.total()) {
            b = x2;
            x2 = x1;
            c2 = c1;
            x1 = b - golden * (b - a);
            c1 = evaluate(circle, x1, wrist, lu, lf, elbow, hand, l);
          } else {
            a = x1;
            x1 = x2;
            c1 = c2;
            x2 = a + golden * (b - a);
            c2 = evaluate(circle, x2, wrist, lu, lf, elbow, hand, l);
          }
          ++tried;
        }
        if (found) break;
      }
    }
    if (!found) chosen = closest;
  }
  solution.swivel_candidates = tried;
  solution.swivel_rad = chosen.phi;
  for (int i = 0; i < HumanArm::kDof; ++i) solution.q[i] = chosen.q[i];
  if (chosen.total() > 0) {
    // The closest feasible posture: clamp into the limits (§4.2); the caller's final
    // adjustment decides whether the exact pose can still be met.
    solution.q = arm_->tree().clampToLimits(solution.q);
    if (!hand || chosen.shoulder_excess > 0)
      return Status::failure(StatusCode::kJointLimits,
                             "human arm IK: no swivel angle keeps the shoulder within its limits");
    return Status::failure(StatusCode::kJointLimits,
                           "human arm IK: no swivel angle keeps the wrist within its limits");
  }
  return Status::success();
}

bool HumanArmIk::refine(const Eigen::Isometry3d& target, Eigen::VectorXd& q,
                        int& iterations) const {
  const Eigen::VectorXd& lower = chain_.lowerLimits();
  const Eigen::VectorXd& upper = chain_.upperLimits();
  Eigen::Isometry3d pose;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac;
  double previous_error = std::numeric_limits<double>::infinity();
  for (iterations = 0;; ++iterations) {
    chain_.tipPoseAndJacobian(q, pose, jac);
    const Eigen::Matrix<double, 6, 1> e = poseError(target, pose);
    if (e.head<3>().norm() <= options_.position_tolerance_m &&
        e.tail<3>().norm() <= options_.orientation_tolerance_rad)
      return arm_->withinLimits(q);  // the box and the humeral twist
    if (iterations >= options_.max_refinement_iterations) return false;
    // Stuck against the limits (HumanArmIkOptions::stall_after_iterations): not converging.
    const double error = e.head<3>().norm() + e.tail<3>().norm();
    if (options_.stall_after_iterations > 0 && iterations >= options_.stall_after_iterations &&
        error > 0.5 * previous_error)
      return false;
    previous_error = error;
    // Eq. 3: a (damped) minimum-norm step dq0 plus the 1-D null space n (Eq. 4).
    // dq0 = J^T (J J^T + d^2 I)^-1 e, the damped pseudo-inverse (equal to summing
    // s / (s^2 + d^2) over the singular values, at a fraction of a Jacobi SVD's cost: this loop
    // is most of the grasp enumeration's time, bench_grasps). n: the last column of the Q of
    // J^T = QR, orthogonal to J's six rows (Householder QR of a 7 x 6 matrix).
    const Eigen::Matrix<double, 6, 7> j = jac;
    const double damping2 = 1e-6;
    const Eigen::Matrix<double, 6, 6> jjt =
        j * j.transpose() + damping2 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 7, 1> dq0 = j.transpose() * jjt.ldlt().solve(e);
    const Eigen::HouseholderQR<Eigen::Matrix<double, 7, 6>> qr(j.transpose());
    const Eigen::Matrix<double, 7, 1> n =
        qr.householderQ() * Eigen::Matrix<double, 7, 1>::Unit(6);
    // Eq. 4: q + dq0 + r n must stay within the limits; among those r, the one with the
    // least joint motion |dq0 + r n| (r = -dq0.n, clamped into the feasible interval).
    double r_lo = -std::numeric_limits<double>::infinity();
    double r_hi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 7; ++i) {
      const double lo = lower[i] - q[i] - dq0[i], hi = upper[i] - q[i] - dq0[i];
      if (std::abs(n[i]) < 1e-12) continue;
      const double a = lo / n[i], b = hi / n[i];
      r_lo = std::max(r_lo, std::min(a, b));
      r_hi = std::min(r_hi, std::max(a, b));
    }
    double r = -dq0.dot(n);
    if (r_lo <= r_hi)
      r = std::clamp(r, r_lo, r_hi);
    else
      r = std::clamp(r, std::min(r_lo, r_hi), std::max(r_lo, r_hi));
    Eigen::VectorXd dq = dq0 + r * n;
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.2) dq *= 0.2 / largest;  // keep the linearisation valid
    q = (q + dq).cwiseMax(lower).cwiseMin(upper);
  }
}

}  // namespace intent::planner
