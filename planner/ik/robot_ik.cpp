#include "planner/ik/robot_ik.hpp"

namespace intent::planner {

RobotIk::RobotIk(const KinematicChain& chain, DlsIkOptions fallback_options)
    : chain_(&chain), dls_(chain, fallback_options) {
  SixRGeometry geometry;
  const Status status = extractSixRGeometry(chain, geometry);
  if (status.ok())
    closed_form_.emplace(geometry);
  else
    fallback_reason_ = status.message;
}

Status RobotIk::solveAll(const Eigen::Isometry3d& target, const Eigen::VectorXd& reference,
                         std::vector<Eigen::VectorXd>& solutions) const {
  solutions.clear();
  if (reference.size() != chain_->dof())
    return Status::failure(StatusCode::kInvalidInput, "robot IK: reference has the wrong size");
  if (closed_form_) {
    SixRSolutions found;
    closed_form_->solveAll(target, Vector6d(reference), found);
    for (int k = 0; k < found.count; ++k) solutions.emplace_back(found.q[k]);
    if (!solutions.empty()) return Status::success();
    Vector6d q;
    return closed_form_->solve(target, Vector6d(reference), q);  // says why
  }
  Eigen::VectorXd q;
  const Status status = dls_.solve(target, reference, q);
  if (status.ok()) solutions.push_back(q);
  return status;
}

Status RobotIk::solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& reference,
                      Eigen::VectorXd& q) const {
  std::vector<Eigen::VectorXd> solutions;
  const Status status = solveAll(target, reference, solutions);
  if (status.ok()) q = solutions.front();
  return status;
}

}  // namespace intent::planner
