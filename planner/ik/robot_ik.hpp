#pragma once
// Inverse kinematics for a robot chain from a URDF: the closed-form 6R solver when the
// chain has the PUMA-like form (all solutions), otherwise the damped-least-squares
// fallback (one solution per call). The choice is made once, at construction.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "planner/common/status.hpp"
#include "planner/ik/dls_ik.hpp"
#include "planner/ik/six_r_ik.hpp"
#include "planner/kinematics/kinematic_chain.hpp"

namespace intent::planner {

// Ownership: keeps a reference to the chain (which must outlive it) and owns its solvers.
// Threading: immutable; const methods are thread-safe.
class RobotIk {
 public:
  explicit RobotIk(const KinematicChain& chain, DlsIkOptions fallback_options = {});

  // True when the closed-form solver is in use.
  bool closedForm() const { return closed_form_.has_value(); }
  // Why the closed form was not used (empty when it is).
  const std::string& fallbackReason() const { return fallback_reason_; }

  // Solutions within limits for base_from_tip, nearest `reference` first: every one (up
  // to 8) from the closed form, or the single DLS answer seeded at `reference`.
  Status solveAll(const Eigen::Isometry3d& base_from_tip, const Eigen::VectorXd& reference,
                  std::vector<Eigen::VectorXd>& solutions) const;
  // The solution nearest `reference`.
  Status solve(const Eigen::Isometry3d& base_from_tip, const Eigen::VectorXd& reference,
               Eigen::VectorXd& q) const;

 private:
  const KinematicChain* chain_;
  std::optional<SixRIk> closed_form_;
  DlsIk dls_;
  std::string fallback_reason_;
};

}  // namespace intent::planner
