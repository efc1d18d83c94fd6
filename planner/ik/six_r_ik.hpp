#pragma once
// Closed-form inverse kinematics of a PUMA-like 6R arm, returning every solution (up to
// 8) within the joint limits, ordered by distance to a reference configuration.
// The arm's geometry is not hard-coded: it is extracted from any KinematicChain as screw
// axes at q = 0 (product of exponentials, Brockett 1984) and accepted when
//   - joints 2 and 3 are parallel and joint 1 is not parallel to them, and
//   - joints 4, 5, 6 intersect in one point (a spherical wrist), 4 and 5, 5 and 6 not parallel.
// Then the wrist centre gives q1 (two roots of a + b cos q1 + c sin q1 = d), q2 and q3 (a
// planar two-link problem, two elbow branches), and the wrist orientation q4, q5, q6
// (Paden-Kahan subproblems 2 and 1, two wrist flips). Revolute ranges wider than 2 pi
// are handled by choosing the in-limit representative nearest the reference.
// Chains of any other form are rejected (kInvalidInput), so callers fall back to DlsIk.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "planner/common/status.hpp"
#include "planner/kinematics/kinematic_chain.hpp"

namespace intent::planner {

// Six joint values.
using Vector6d = Eigen::Matrix<double, 6, 1>;

// The arm's geometry in the chain's base frame at q = 0.
struct SixRGeometry {
  std::array<Eigen::Vector3d, 6> axis;                            // unit joint axes
  std::array<Eigen::Vector3d, 6> point;                           // one point on each axis
  Eigen::Isometry3d tip_at_zero = Eigen::Isometry3d::Identity();  // base_from_tip at q = 0
  Eigen::Vector3d wrist_centre = Eigen::Vector3d::Zero();         // where axes 4-6 meet
  Vector6d lower = Vector6d::Zero(), upper = Vector6d::Zero();    // joint limits [rad]
};

// Reads the geometry of a 6R chain; kInvalidInput (message names the failed condition)
// when the chain is not of the PUMA-like form above.
Status extractSixRGeometry(const KinematicChain& chain, SixRGeometry& geometry);

// Up to eight solutions, best (closest to the reference) first.
struct SixRSolutions {
  std::array<Vector6d, 8> q;  // solutions [rad], within limits
  int count = 0;              // how many are valid
};

// The solver. Ownership: copies the geometry. Threading: immutable; const methods are
// thread-safe.
class SixRIk {
 public:
  explicit SixRIk(SixRGeometry geometry);

  // Every solution within limits for base_from_tip, ordered by distance to `reference`.
  void solveAll(const Eigen::Isometry3d& base_from_tip, const Vector6d& reference,
                SixRSolutions& solutions) const;
  // The solution closest to `reference`: kUnreachable when the wrist centre is outside the
  // workspace, kJointLimits when solutions exist only outside the limits.
  Status solve(const Eigen::Isometry3d& base_from_tip, const Vector6d& reference,
               Vector6d& q) const;

  // The geometry it solves for.
  const SixRGeometry& geometry() const { return geometry_; }

 private:
  // Raw solutions before limits (angles in (-pi, pi]); returns the count. reference_q1 is
  // used at the shoulder singularity, where any q1 works.
  int solveRaw(const Eigen::Isometry3d& base_from_tip, double reference_q1,
               std::array<Vector6d, 8>& raw) const;

  SixRGeometry geometry_;
  Eigen::Vector3d wrist_in_tip_;       // wrist centre in the tip frame
  Eigen::Vector3d plane_a_, plane_b_;  // basis of the plane normal to axis 2
  double c0_ = 0;                      // wrist centre's coordinate along axis 2 (from axis 1)
  Eigen::Vector2d v1_, v2_;            // axis 2 -> axis 3 and axis 3 -> wrist, in that plane
  double sign3_ = 1;                   // +1 when axis 3 points like axis 2
};

}  // namespace intent::planner
