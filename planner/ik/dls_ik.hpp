#pragma once
// Generic inverse kinematics for any serial chain: damped least squares
// (Levenberg-Marquardt: Wampler 1986, Nakamura & Hanafusa 1986) with the joints clamped
// into their limits after every step, an adaptive damping factor, and seeded random
// restarts within the limits. The fallback for URDF robots without a closed form.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "planner/common/status.hpp"
#include "planner/kinematics/kinematic_chain.hpp"

namespace intent::planner {

// Settings; defaults reach 1e-9 m / 1e-9 rad or give up.
struct DlsIkOptions {
  int max_iterations = 60;                  // per attempt
  int max_attempts = 40;                    // the seed first, then random restarts
  double position_tolerance_m = 1e-9;       // success threshold on the tip position
  double orientation_tolerance_rad = 1e-9;  // success threshold on the tip orientation
  double initial_damping = 1e-2;            // lambda^2 of the first step
  double max_step = 0.5;                    // largest joint change per iteration [rad or m]
  std::uint64_t seed = 1;                   // restart generator seed (same seed, same answer)
};

// What a solve did.
struct DlsIkReport {
  int attempts = 0;    // attempts started
  int iterations = 0;  // iterations over all attempts
};

// The solver. Ownership: keeps a reference to the chain (and so its tree), which must
// outlive it. Threading: immutable; solve() may be called concurrently.
class DlsIk {
 public:
  explicit DlsIk(const KinematicChain& chain, DlsIkOptions options = {});

  // A configuration within limits whose tip reaches base_from_tip, starting from `seed`
  // (clamped into the limits); kNoSolution when every attempt failed.
  Status solve(const Eigen::Isometry3d& base_from_tip, const Eigen::VectorXd& seed,
               Eigen::VectorXd& q, DlsIkReport* report = nullptr) const;

  // The chain it solves for.
  const KinematicChain& chain() const { return *chain_; }

 private:
  const KinematicChain* chain_;
  DlsIkOptions options_;
};

}  // namespace intent::planner
