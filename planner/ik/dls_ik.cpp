#include "planner/ik/dls_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "planner/common/random.hpp"

namespace intent::planner {

DlsIk::DlsIk(const KinematicChain& chain, DlsIkOptions options)
    : chain_(&chain), options_(options) {}

Status DlsIk::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                    Eigen::VectorXd& q, DlsIkReport* report) const {
  const KinematicChain& chain = *chain_;
  const Eigen::VectorXd& lower = chain.lowerLimits();
  const Eigen::VectorXd& upper = chain.upperLimits();
  const int n = chain.dof();
  Random rng(options_.seed);
  DlsIkReport local;
  Eigen::Isometry3d pose;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac;
  const auto converged = [&](const Eigen::Matrix<double, 6, 1>& e) {
    return e.head<3>().norm() <= options_.position_tolerance_m &&
           e.tail<3>().norm() <= options_.orientation_tolerance_rad;
  };

  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    ++local.attempts;
    Eigen::VectorXd current(n);
    if (attempt == 0) {
      current = seed.cwiseMax(lower).cwiseMin(upper);
    } else {
      for (int i = 0; i < n; ++i) current[i] = rng.uniform(lower[i], upper[i]);
    }
    chain.tipPoseAndJacobian(current, pose, jac);
    Eigen::Matrix<double, 6, 1> error = poseError(target, pose);
    double cost = error.squaredNorm();
    double damping = options_.initial_damping;
    for (int it = 0; it < options_.max_iterations; ++it) {
      ++local.iterations;
      if (converged(error)) {
        q = current;
        if (report) *report = local;
        return Status::success();
      }
      // dq = J^T (J J^T + lambda I)^-1 e, then clamp into the limits.
      Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose();
      jjt.diagonal().array() += damping;
      Eigen::VectorXd dq = jac.transpose() * jjt.ldlt().solve(error);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > options_.max_step) dq *= options_.max_step / largest;
      const Eigen::VectorXd trial = (current + dq).cwiseMax(lower).cwiseMin(upper);
      Eigen::Isometry3d trial_pose;
      Eigen::Matrix<double, 6, Eigen::Dynamic> trial_jac;
      chain.tipPoseAndJacobian(trial, trial_pose, trial_jac);
      const Eigen::Matrix<double, 6, 1> trial_error = poseError(target, trial_pose);
      const double trial_cost = trial_error.squaredNorm();
      if (trial_cost < cost) {
        // Accept: trust the linear model more.
        current = trial;
        error = trial_error;
        cost = trial_cost;
        jac = trial_jac;
        damping = std::max(damping * 0.1, 1e-12);
      } else {
        // Reject: damp harder; a damping this large means a local minimum at the limits.
        damping *= 10.0;
        if (damping > 1e3) break;
      }
    }
    if (converged(error)) {
      q = current;
      if (report) *report = local;
      return Status::success();
    }
  }
  if (report) *report = local;
  return Status::failure(StatusCode::kNoSolution,
                         "DLS IK: no configuration within the joint limits reached the pose in " +
                             std::to_string(local.attempts) + " attempts");
}

}  // namespace intent::planner
