#pragma once
// The planners the manipulation planner uses by default, chosen by bench_planner's numbers
// (docs/planning.md): transit paths of the arms with OMPL's RRT-Connect (as reliable as RPP on
// every transit problem, 5-15x faster on the harder ones), the object's path with RPP over NF2
// (the only one of the two that solves the narrow slot, and the paper's choice, §3.2).

#include <memory>

#include "planner/search/object_rpp_planner.hpp"
#include "planner/search/rrt_connect_planner.hpp"

namespace intent::planner {

// The default planner for transit (and transfer) motions in arm joint spaces.
inline std::unique_ptr<PathPlanner> makeTransitPlanner() {
  return std::make_unique<RrtConnectPlanner>();
}

// The default planner for the object path over its 6-D C-space (borrows the space).
inline std::unique_ptr<ObjectRpp> makeObjectPathPlanner(const ObjectPoseSpace& space,
                                                        ObjectRppSettings settings = {}) {
  return std::make_unique<ObjectRpp>(space, std::move(settings));
}

}  // namespace intent::planner
