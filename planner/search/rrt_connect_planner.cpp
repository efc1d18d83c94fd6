#include "planner/search/rrt_connect_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "planner/collision/object_pose_space.hpp"
#include "planner/common/random.hpp"

namespace intent::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using RealState = ob::RealVectorStateSpace::StateType;

Eigen::VectorXd toVector(const ob::State* state, int n) {
  const double* v = state->as<RealState>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, n);
}

void fromVector(const Eigen::VectorXd& q, ob::State* state) {
  double* v = state->as<RealState>()->values;
  for (int i = 0; i < q.size(); ++i) v[i] = q[i];
}

// The ConfigurationSpace's coordinates with its own metric.
class IntentStateSpace : public ob::RealVectorStateSpace {
 public:
  explicit IntentStateSpace(const ConfigurationSpace& space)
      : ob::RealVectorStateSpace(space.dimension()), space_(space) {
    ob::RealVectorBounds bounds(space.dimension());
    for (int i = 0; i < space.dimension(); ++i) {
      bounds.setLow(i, space.lowerBounds()[i]);
      bounds.setHigh(i, space.upperBounds()[i]);
    }
    setBounds(bounds);
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return space_.distance(toVector(a, space_.dimension()), toVector(b, space_.dimension()));
  }
  double getMaximumExtent() const override {
    return space_.distance(space_.lowerBounds(), space_.upperBounds());
  }

 private:
  const ConfigurationSpace& space_;
};

// Uniform sampling from the project's portable, seeded generator.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const ConfigurationSpace& cspace, std::uint64_t seed)
      : ob::StateSampler(space),
        cspace_(cspace),
        object_space_(dynamic_cast<const ObjectPoseSpace*>(&cspace) != nullptr),
        random_(seed) {}
  void sampleUniform(ob::State* state) override {
    double* v = state->as<RealState>()->values;
    const int n = object_space_ ? 3 : cspace_.dimension();
    for (int i = 0; i < n; ++i) {
      v[i] = random_.uniform(cspace_.lowerBounds()[i], cspace_.upperBounds()[i]);
    }
    // The object's orientation uniformly over SO(3), not over the rotation-vector box (which
    // crowds samples at large angles).
    if (object_space_) {
      const Eigen::Vector3d r = ObjectPoseSpace::uniformRotationVector(random_);
      for (int i = 0; i < 3; ++i) v[3 + i] = r[i];
    }
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    double* v = state->as<RealState>()->values;
    const double* c = near->as<RealState>()->values;
    for (int i = 0; i < cspace_.dimension(); ++i) {
      v[i] = std::clamp(random_.uniform(c[i] - distance, c[i] + distance), cspace_.lowerBounds()[i],
                        cspace_.upperBounds()[i]);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    double* v = state->as<RealState>()->values;
    const double* c = mean->as<RealState>()->values;
    for (int i = 0; i < cspace_.dimension(); ++i) {
      v[i] = std::clamp(c[i] + std_dev * random_.normal(), cspace_.lowerBounds()[i],
                        cspace_.upperBounds()[i]);
    }
  }

 private:
  const ConfigurationSpace& cspace_;
  bool object_space_;  // coordinates 3..5 are a rotation vector
  Random random_;
};

class Checker : public ob::StateValidityChecker {
 public:
  Checker(const ob::SpaceInformationPtr& si, const ConfigurationSpace& space,
          CollisionContext& context)
      : ob::StateValidityChecker(si), space_(space), context_(context) {}
  bool isValid(const ob::State* state) const override {
    return space_.isValid(context_, toVector(state, space_.dimension()));
  }

 private:
  const ConfigurationSpace& space_;
  CollisionContext& context_;
};

class Validator : public ob::MotionValidator {
 public:
  Validator(const ob::SpaceInformationPtr& si, const planner::MotionValidator& validator,
            CollisionContext& context)
      : ob::MotionValidator(si), validator_(validator), context_(context) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const int n = validator_.space().dimension();
    return validator_.checkMotion(context_, toVector(a, n), toVector(b, n));
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const planner::MotionValidator& validator_;
  CollisionContext& context_;
};

// RRTConnect with its private generator seeded from the problem.
class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint64_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(static_cast<std::uint32_t>(seed ^ (seed >> 32)));
  }
};

}  // namespace

PlannerResult RrtConnectPlanner::solve(const PlanningProblem& problem,
                                       const TerminationCondition& termination) const {
  TerminationClock clock(termination);
  PlannerResult result;
  if (problem.space == nullptr) {
    result.status = Status::failure(StatusCode::kInvalidInput, "RRTConnect: no space");
    return result;
  }
  const ConfigurationSpace& cspace = *problem.space;
  CollisionContext context(cspace.world());
  result.status = checkEndpoints(problem, context);
  if (result.status.ok()) {
    auto space = std::make_shared<IntentStateSpace>(cspace);
    const std::uint64_t seed = problem.seed;
    space->setStateSamplerAllocator([&cspace, seed](const ob::StateSpace* s) {
      return std::make_shared<SeededSampler>(s, cspace, seed);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<Checker>(si, cspace, context));
    si->setMotionValidator(std::make_shared<Validator>(si, *problem.validator, context));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    fromVector(problem.start, start.get());
    fromVector(problem.goal, goal.get());
    pdef->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<SeededRrtConnect>(si, seed);
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    if (settings_.range > 0) planner->setRange(settings_.range);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status =
        planner->solve(ob::PlannerTerminationCondition([&clock] { return clock.tick(); }));
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        result.path.push_back(toVector(path.getState(i), cspace.dimension()));
      }
      result.path.front() = problem.start;
      result.path.back() = problem.goal;
      result.status = Status::success();
    } else {
      result.status = Status::failure(StatusCode::kTimeout,
                                      "RRTConnect: termination condition reached after " +
                                          std::to_string(clock.iterations()) + " iterations");
    }
  }
  result.stats.iterations = clock.iterations();
  result.stats.collision_checks = context.collisionChecks();
  result.stats.distance_queries = context.distanceQueries();
  result.stats.time_s = clock.elapsedSeconds();
  return result;
}

}  // namespace intent::planner
