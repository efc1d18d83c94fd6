#pragma once
// RPP for the movable object's 6-D C-space (Koga et al. 1994 §3.2 and §6; Barraquand & Latombe
// 1991): a workspace grid over the object's reach, NF2 potentials for three non-collinear control
// points on the object, arbitrated as U = min_i V_i + eps max_i V_i. The C-space lattice moves the
// position by one grid cell and the rotation vector by dtheta = cell / r_max, so the farthest
// object point moves about one cell per orientation step (REFERENCE §4).

#include <array>
#include <chrono>
#include <optional>

#include "planner/collision/object_pose_space.hpp"
#include "planner/search/navigation_function.hpp"
#include "planner/search/rpp_planner.hpp"

namespace intent::planner {

// Parameters of the object planner.
struct ObjectRppSettings {
  double cell_m = 0.02;              // workspace grid cell and position lattice step (m)
  double rotation_step_rad = 0.0;    // orientation lattice step; 0: cell_m / object radius
  double arbitration_epsilon = 0.1;  // eps in min_i V_i + eps max_i V_i
  // Control points in the object frame; empty: the centre of the object's bounding box and two
  // points on its two longest half-axes.
  std::vector<Eigen::Vector3d> control_points;
  RppSettings rpp;  // K, T_max, backtrack limit (step and connect are derived)
};

// Object-path RPP. Builds the workspace grid and its obstacle-distance field (skeleton) once, at
// construction, from the space's base state; each solve computes the NF2 of every control point
// for its goal. Ownership: borrows the space. Immutable; solve() is thread-safe.
class ObjectRpp : public PathPlanner {
 public:
  ObjectRpp(const ObjectPoseSpace& space, ObjectRppSettings settings = {});

  // "rpp".
  std::string name() const override { return "rpp"; }
  // Plans the object path; problem.space must be the space given to the constructor.
  PlannerResult solve(const PlanningProblem& problem,
                      const TerminationCondition& termination) const override;
  // Same, with the manipulation planner's hook consulted before each inserted configuration.
  PlannerResult solve(const PlanningProblem& problem, const TerminationCondition& termination,
                      const RppAcceptHook& accept) const;

  // The workspace grid (obstacles: static bodies and arms at the base state).
  const WorkspaceGrid& grid() const { return grid_; }
  // Obstacle distance field and skeleton of the grid.
  const ObstacleDistanceField& field() const { return field_; }
  // Control points in the object frame.
  const std::vector<Eigen::Vector3d>& controlPoints() const { return control_points_; }
  // The lattice step (x, y, z, rx, ry, rz).
  const Eigen::VectorXd& step() const { return step_; }
  // Wall-clock seconds the constructor spent on the grid and its obstacle-distance field (a
  // solve's own NF2 time is PlannerStats::setup_time_s).
  double buildSeconds() const { return build_time_s_; }

 private:
  std::chrono::steady_clock::time_point started_;  // construction start (first member)
  const ObjectPoseSpace& space_;
  ObjectRppSettings settings_;
  std::vector<Eigen::Vector3d> control_points_;
  WorkspaceGrid grid_;
  ObstacleDistanceField field_;
  double build_time_s_ = 0.0;
  Eigen::VectorXd step_;
};

}  // namespace intent::planner
