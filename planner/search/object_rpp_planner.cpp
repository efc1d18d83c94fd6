#include "planner/search/object_rpp_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>

namespace intent::planner {
namespace {

std::vector<Eigen::Vector3d> defaultControlPoints(const TriangleMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return half[a] > half[b]; });
  Eigen::Vector3d first = centre, second = centre;
  first[order[0]] += half[order[0]];
  second[order[1]] += std::max(half[order[1]], 1e-3);
  return {centre, first, second};
}

WorkspaceGrid gridFor(const ObjectPoseSpace& space, const ObjectRppSettings& settings) {
  // Control points reach up to the object radius beyond the origin's box.
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(space.objectRadius() + settings.cell_m);
  return WorkspaceGrid::fromWorld(space.world(), space.baseState(),
                                  space.lowerBounds().head<3>() - margin,
                                  space.upperBounds().head<3>() + margin, settings.cell_m);
}

}  // namespace

ObjectRpp::ObjectRpp(const ObjectPoseSpace& space, ObjectRppSettings settings)
    : started_(std::chrono::steady_clock::now()),
      space_(space),
      settings_(std::move(settings)),
      control_points_(settings_.control_points.empty()
                          ? defaultControlPoints(space.world().mesh(space.world().objectBody()))
                          : settings_.control_points),
      grid_(gridFor(space, settings_)),
      field_(computeObstacleDistance(grid_)),
      build_time_s_(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count()) {
  if (control_points_.size() < 3) {
    throw std::invalid_argument("ObjectRpp: need at least 3 control points");
  }
  const double rotation_step =
      settings_.rotation_step_rad > 0
          ? settings_.rotation_step_rad
          : settings_.cell_m / std::max(space.objectRadius(), settings_.cell_m);
  step_.resize(6);
  step_ << Eigen::Vector3d::Constant(settings_.cell_m), Eigen::Vector3d::Constant(rotation_step);
}

PlannerResult ObjectRpp::solve(const PlanningProblem& problem,
                               const TerminationCondition& termination) const {
  return solve(problem, termination, RppAcceptHook{});
}

PlannerResult ObjectRpp::solve(const PlanningProblem& problem,
                               const TerminationCondition& termination,
                               const RppAcceptHook& accept) const {
  if (problem.space != &space_) {
    PlannerResult result;
    result.status = Status::failure(StatusCode::kInvalidInput,
                                    "ObjectRpp: the problem's space is not the planner's");
    return result;
  }
  // One NF2 per control point, its goal the point's position at the goal pose. Their time
  // counts against the limit and in the reported time.
  const TerminationClock clock(termination);
  const Eigen::Isometry3d goal_pose = ObjectPoseSpace::pose(problem.goal);
  auto fields = std::make_shared<std::vector<NavigationFunction>>();
  for (const Eigen::Vector3d& point : control_points_) {
    fields->push_back(computeNf2(grid_, field_, nearestFreeCell(grid_, goal_pose * point)));
  }
  const double eps = settings_.arbitration_epsilon;
  const RppPotential potential = [this, fields, eps](const Eigen::VectorXd& q) {
    const Eigen::Isometry3d pose = ObjectPoseSpace::pose(q);
    double low = std::numeric_limits<double>::infinity(), high = 0.0;
    for (std::size_t i = 0; i < control_points_.size(); ++i) {
      const double v = (*fields)[i].interpolate(grid_, pose * control_points_[i]);
      low = std::min(low, v);
      high = std::max(high, v);
    }
    return low + eps * high;
  };
  RppSettings rpp = settings_.rpp;
  rpp.step = step_;
  rpp.goal_connect_distance = 3.0 * settings_.cell_m;
  const double setup_s = clock.elapsedSeconds();
  TerminationCondition remaining = termination;
  if (remaining.time_limit_s > 0) {
    remaining.time_limit_s = std::max(1e-9, remaining.time_limit_s - setup_s);
  }
  PlannerResult result = runRpp(problem, remaining, rpp, potential, accept);
  result.stats.setup_time_s = setup_s;
  result.stats.time_s += setup_s;
  return result;
}

}  // namespace intent::planner
