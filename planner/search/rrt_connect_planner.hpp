#pragma once
// RRT-Connect (Kuffner & LaValle 2000: designed for human-arm transit motions; REFERENCE §4) from
// OMPL 1.5 behind the PathPlanner interface, on the same ConfigurationSpace metric, state validity
// and MotionValidator as RPP. Determinism: OMPL's samplers are replaced by one seeded from the
// problem, the planner's own generator is seeded locally, and nearest neighbours are searched
// linearly (OMPL's default GNAT draws from the global seed).
// OMPL logs through its global output handler; the application decides whether to silence it
// (ompl::msg::setLogLevel), planner/ never touches that global.

#include "planner/search/path_planner.hpp"

namespace intent::planner {

// Parameters of RRT-Connect.
struct RrtConnectSettings {
  double range = 0.0;  // maximum extension per step in the space's metric; 0: OMPL's 0.2 x extent
};

// OMPL RRT-Connect. Immutable; solve() is thread-safe (each call builds its own OMPL objects).
class RrtConnectPlanner : public PathPlanner {
 public:
  // Settings as above.
  explicit RrtConnectPlanner(RrtConnectSettings settings = {}) : settings_(settings) {}
  // "rrt_connect".
  std::string name() const override { return "rrt_connect"; }
  // Plans with OMPL's RRTConnect; each PTC evaluation counts as one iteration.
  PlannerResult solve(const PlanningProblem& problem,
                      const TerminationCondition& termination) const override;

 private:
  RrtConnectSettings settings_;
};

}  // namespace intent::planner
