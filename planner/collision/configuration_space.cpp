#include "planner/collision/configuration_space.hpp"

#include <sstream>
#include <stdexcept>

namespace intent::planner {

ConfigurationSpace::ConfigurationSpace(const CollisionWorld& world, Eigen::VectorXd lower,
                                       Eigen::VectorXd upper)
    : world_(world), lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_.size() != upper_.size() || (lower_.array() > upper_.array()).any()) {
    throw std::invalid_argument("configuration space bounds: need lower <= upper, same size");
  }
}

bool ConfigurationSpace::withinBounds(const Eigen::VectorXd& q) const {
  return q.size() == lower_.size() && (q.array() >= lower_.array()).all() &&
         (q.array() <= upper_.array()).all();
}

bool ConfigurationSpace::movesRelatively(BodyId, BodyId) const {
  return true;
}

WorldState ConfigurationSpace::worldState(const Eigen::VectorXd& q) const {
  WorldState state;
  toWorldState(q, state);
  return state;
}

bool ConfigurationSpace::isValid(CollisionContext& context, const Eigen::VectorXd& q) const {
  if (!withinBounds(q)) return false;
  WorldState& state = context.scratchState();
  toWorldState(q, state);
  return !context.inCollision(state);
}

Status ConfigurationSpace::explain(CollisionContext& context, const Eigen::VectorXd& q,
                                   StatusCode code, const std::string& what) const {
  if (q.size() != dimension()) {
    return Status::failure(StatusCode::kInvalidInput, what + " has " + std::to_string(q.size()) +
                                                          " coordinates, the space " +
                                                          std::to_string(dimension()));
  }
  for (int i = 0; i < dimension(); ++i) {
    if (q[i] < lower_[i] || q[i] > upper_[i]) {
      std::ostringstream text;
      text << what << " outside its bounds: " << coordinateName(i) << " = " << q[i] << " not in ["
           << lower_[i] << ", " << upper_[i] << "]";
      return Status::failure(code, text.str());
    }
  }
  const CollisionReport report = context.collisionReport(worldState(q));
  if (report.inCollision()) {
    return Status::failure(code, what + " in collision: " + report.describe(world_));
  }
  return Status::success();
}

}  // namespace intent::planner
