#pragma once
// The interface every path planner implements (OMPL's problem / checker / planner / result split):
// a PlanningProblem over a ConfigurationSpace with its MotionValidator, solved under one
// TerminationCondition into a PlannerResult carrying planner::Status and the path.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/collision/motion_validator.hpp"
#include "planner/common/status.hpp"
#include "planner/search/termination.hpp"

namespace intent::planner {

// A single-query problem. Borrows the space and validator (they must outlive the solve).
struct PlanningProblem {
  const ConfigurationSpace* space = nullptr;   // coordinates, bounds, state validity
  const MotionValidator* validator = nullptr;  // segment validity (same for every planner)
  Eigen::VectorXd start;                       // exact first configuration of the path
  Eigen::VectorXd goal;                        // exact last configuration of the path
  std::uint64_t seed = 1;                      // same seed, same path
};

// What a solve cost.
struct PlannerStats {
  std::int64_t iterations = 0;        // planner iterations (see TerminationCondition)
  std::int64_t collision_checks = 0;  // state collision queries
  std::int64_t distance_queries = 0;  // clearance queries (clearance-certified validation)
  std::int64_t backtracks = 0;        // RPP backtracks
  double time_s = 0.0;                // wall-clock time of the solve (setup_time_s included)
  double setup_time_s = 0.0;          // part of time_s spent building potentials (RPP's NF2)
};

// Outcome of a solve: on success `path` runs from start to goal exactly and every consecutive
// pair passed the problem's MotionValidator.
struct PlannerResult {
  Status status;                      // kSuccess, kTimeout, kNoSolution, k*InCollision, ...
  std::vector<Eigen::VectorXd> path;  // waypoints, empty on failure
  PlannerStats stats;                 // costs
};

// A path planner. Implementations are immutable after construction: solve() is const and may run
// concurrently on different problems (each solve owns its CollisionContext).
class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  // Short name for reports ("rpp", "rrt_connect").
  virtual std::string name() const = 0;
  // Plans from problem.start to problem.goal.
  virtual PlannerResult solve(const PlanningProblem& problem,
                              const TerminationCondition& termination) const = 0;
};

// Checks the problem's shape and that start and goal are valid; on failure the status names the
// violated bounds or the bodies in contact (kStartInCollision / kGoalInCollision).
Status checkEndpoints(const PlanningProblem& problem, CollisionContext& context);

// Sum of space.distance over consecutive waypoints.
double pathLength(const ConfigurationSpace& space, const std::vector<Eigen::VectorXd>& path);

}  // namespace intent::planner
