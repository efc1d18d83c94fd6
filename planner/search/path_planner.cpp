#include "planner/search/path_planner.hpp"

namespace intent::planner {

Status checkEndpoints(const PlanningProblem& problem, CollisionContext& context) {
  if (problem.space == nullptr || problem.validator == nullptr) {
    return Status::failure(StatusCode::kInvalidInput, "planning problem without space/validator");
  }
  if (&problem.validator->space() != problem.space) {
    return Status::failure(StatusCode::kInvalidInput,
                           "planning problem: the validator checks a different space");
  }
  Status start = problem.space->explain(context, problem.start, StatusCode::kStartInCollision,
                                        "start configuration");
  if (!start.ok()) return start;
  return problem.space->explain(context, problem.goal, StatusCode::kGoalInCollision,
                                "goal configuration");
}

double pathLength(const ConfigurationSpace& space, const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += space.distance(path[i - 1], path[i]);
  return length;
}

}  // namespace intent::planner
