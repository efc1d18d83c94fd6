#include "planner/search/rpp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "planner/common/random.hpp"

namespace intent::planner {
namespace {

using Key = std::vector<int>;

struct KeyHash {
  std::size_t operator()(const Key& key) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the coordinates
    for (int v : key) {
      h ^= static_cast<std::uint32_t>(v);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

// What the search knows about a visited lattice point.
struct CellInfo {
  double potential = std::numeric_limits<double>::quiet_NaN();
  signed char valid = -1;         // -1 unknown, 0 invalid, 1 valid
  signed char goal_segment = -1;  // -1 untried, 0 blocked, 1 valid
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One RPP run: the lattice, the lazily filled cell cache and the path built so far.
class RppSearch {
 public:
  RppSearch(const PlanningProblem& problem, const TerminationCondition& termination,
            const RppSettings& settings, const RppPotential& potential, const RppAcceptHook& accept,
            CollisionContext& context)
      : problem_(problem),
        space_(*problem.space),
        settings_(settings),
        potential_(potential),
        accept_(accept),
        context_(context),
        clock_(termination),
        rng_(problem.seed),
        step_(settings.step.size() == 0 ? Eigen::VectorXd::Constant(space_.dimension(), 0.05)
                                        : settings.step) {}

  PlannerResult run() {
    PlannerResult result;
    if (step_.size() != space_.dimension() || (step_.array() <= 0).any()) {
      result.status = Status::failure(StatusCode::kInvalidInput, "RPP: bad lattice step");
      return result;
    }
    path_.push_back(Key(space_.dimension(), 0));
    result.status = search();
    result.stats.iterations = clock_.iterations();
    result.stats.backtracks = backtracks_;
    if (result.status.ok()) {
      for (const Key& k : path_) result.path.push_back(config(k));
      result.path.front() = problem_.start;
      result.path.push_back(problem_.goal);
    }
    return result;
  }

 private:
  enum class Outcome { kMinimum, kGoal, kTimeout };

  Status search() {
    Outcome outcome = descend();
    if (outcome == Outcome::kTimeout) return finish(outcome);
    if (!keep()) outcome = Outcome::kMinimum;
    if (outcome == Outcome::kGoal) return finish(outcome);
    double best = info(path_.back()).potential;
    int failures = 0;
    while (true) {
      // Escape: a random walk, then a new descent; kept only when it ends lower.
      const std::size_t saved = path_.size();
      const int steps = static_cast<int>(rng_.uniformInt(1, settings_.max_random_walk_steps));
      outcome = randomWalk(steps);
      if (outcome == Outcome::kMinimum) outcome = descend();
      if (outcome == Outcome::kTimeout) return finish(outcome);
      const double reached = info(path_.back()).potential;
      if (outcome == Outcome::kGoal || reached < best) {
        if (!keep()) continue;  // an edge failed: the path now ends before it
        if (outcome == Outcome::kGoal) return finish(outcome);
        best = reached;
        failures = 0;
        continue;
      }
      path_.resize(saved);
      if (++failures < settings_.escape_attempts) continue;
      // Backtrack to a random earlier point and restart from whatever minimum follows.
      if (++backtracks_ > settings_.backtrack_limit) {
        return Status::failure(StatusCode::kNoSolution,
                               "RPP: backtrack limit (" +
                                   std::to_string(settings_.backtrack_limit) +
                                   ") reached without reaching the goal");
      }
      const auto back =
          static_cast<std::size_t>(rng_.uniformInt(0, static_cast<std::int64_t>(path_.size()) - 1));
      path_.resize(back + 1);
      validated_ = std::min(validated_, path_.size());
      outcome = randomWalk(settings_.max_random_walk_steps);
      if (outcome == Outcome::kMinimum) outcome = descend();
      if (outcome == Outcome::kTimeout) return finish(outcome);
      if (keep() && outcome == Outcome::kGoal) return finish(outcome);
      best = info(path_.back()).potential;
      failures = 0;
    }
  }

  // Validates the not yet validated edges of the path (lazily: escapes that are thrown away
  // never pay for their edges). On a failed edge the edge is blocked for the rest of the search,
  // the path is cut before it and false is returned.
  bool keep() {
    validated_ = std::min(validated_, path_.size());
    for (std::size_t i = std::max<std::size_t>(validated_, 1); i < path_.size(); ++i) {
      if (!problem_.validator->checkMotion(context_, config(path_[i - 1]), config(path_[i]))) {
        blocked_[path_[i - 1]].push_back(path_[i]);
        blocked_[path_[i]].push_back(path_[i - 1]);
        path_.resize(i);
        validated_ = i;
        return false;
      }
    }
    validated_ = path_.size();
    return true;
  }

  bool isBlocked(const Key& from, const Key& to) const {
    const auto it = blocked_.find(from);
    return it != blocked_.end() &&
           std::find(it->second.begin(), it->second.end(), to) != it->second.end();
  }

  Status finish(Outcome outcome) const {
    if (outcome == Outcome::kGoal) return Status::success();
    return Status::failure(StatusCode::kTimeout, "RPP: termination condition reached after " +
                                                     std::to_string(clock_.iterations()) +
                                                     " iterations");
  }

  Eigen::VectorXd config(const Key& k) const {
    Eigen::VectorXd q = problem_.start;
    for (int i = 0; i < space_.dimension(); ++i) q[i] += k[i] * step_[i];
    return q;
  }

  CellInfo& info(const Key& k) {
    CellInfo& cell = cells_[k];
    if (std::isnan(cell.potential)) cell.potential = potential_(config(k));
    return cell;
  }

  bool cellValid(const Key& k) {
    CellInfo& cell = info(k);
    if (cell.valid < 0) cell.valid = space_.isValid(context_, config(k)) ? 1 : 0;
    return cell.valid == 1;
  }

  // Appends `to` when it is valid, its edge not known to be blocked, and the hook accepts it
  // (the edge itself is validated when the path piece is kept, see keep()).
  bool tryMove(const Key& to, RppMove move) {
    if (!cellValid(to) || isBlocked(path_.back(), to)) return false;
    if (accept_ && !accept_(config(path_.back()), config(to), move)) return false;
    path_.push_back(to);
    return true;
  }

  // Tries the straight segment from the current point to the exact goal once per cell.
  bool tryGoal() {
    CellInfo& cell = info(path_.back());
    if (cell.goal_segment >= 0) return cell.goal_segment == 1;
    const Eigen::VectorXd q = config(path_.back());
    if (space_.distance(q, problem_.goal) > settings_.goal_connect_distance) return false;
    const bool ok = (!accept_ || accept_(q, problem_.goal, RppMove::kGoal)) &&
                    problem_.validator->checkMotion(context_, q, problem_.goal);
    cell.goal_segment = ok ? 1 : 0;
    return ok;
  }

  // Down motion: repeatedly move to the lowest-potential valid axis neighbour that is lower.
  Outcome descend() {
    const int n = space_.dimension();
    std::vector<std::pair<double, int>> candidates(2 * n);
    while (true) {
      if (clock_.tick()) return Outcome::kTimeout;
      if (tryGoal()) return Outcome::kGoal;
      const Key here = path_.back();
      const double u = info(here).potential;
      for (int j = 0; j < 2 * n; ++j) {
        Key k = here;
        k[j / 2] += (j % 2) ? -1 : 1;
        candidates[j] = {info(k).potential, j};
      }
      std::sort(candidates.begin(), candidates.end());
      bool moved = false;
      for (const auto& [value, j] : candidates) {
        if (!(value < u)) break;
        Key k = here;
        k[j / 2] += (j % 2) ? -1 : 1;
        if (tryMove(k, RppMove::kDown)) {
          moved = true;
          break;
        }
      }
      if (!moved) return Outcome::kMinimum;
    }
  }

  // Random walk: each step changes every coordinate by -1, 0 or +1 cell (blocked steps count).
  Outcome randomWalk(int steps) {
    const int n = space_.dimension();
    for (int s = 0; s < steps; ++s) {
      if (clock_.tick()) return Outcome::kTimeout;
      Key k = path_.back();
      bool moves = false;
      for (int i = 0; i < n; ++i) {
        const int d = static_cast<int>(rng_.uniformInt(-1, 1));
        k[i] += d;
        moves = moves || d != 0;
      }
      if (moves && tryMove(k, RppMove::kRandomWalk) && tryGoal()) return Outcome::kGoal;
    }
    return Outcome::kMinimum;
  }

  const PlanningProblem& problem_;
  const ConfigurationSpace& space_;
  const RppSettings& settings_;
  const RppPotential& potential_;
  const RppAcceptHook& accept_;
  CollisionContext& context_;
  TerminationClock clock_;
  Random rng_;
  Eigen::VectorXd step_;
  std::unordered_map<Key, CellInfo, KeyHash> cells_;
  std::vector<Key> path_;
  std::size_t validated_ = 1;  // path_[0 .. validated_) is joined by validated edges
  std::unordered_map<Key, std::vector<Key>, KeyHash> blocked_;
  std::int64_t backtracks_ = 0;
};

}  // namespace

PlannerResult runRpp(const PlanningProblem& problem, const TerminationCondition& termination,
                     const RppSettings& settings, const RppPotential& potential,
                     const RppAcceptHook& accept) {
  const TerminationClock timer(termination);
  PlannerResult result;
  if (problem.space == nullptr) {
    result.status = Status::failure(StatusCode::kInvalidInput, "RPP: problem without a space");
    return result;
  }
  CollisionContext context(problem.space->world());
  result.status = checkEndpoints(problem, context);
  if (result.status.ok()) {
    if (!accept || accept(problem.start, problem.start, RppMove::kDown)) {
      RppSearch search(problem, termination, settings, potential, accept, context);
      result = search.run();
    } else {
      result.status = Status::failure(StatusCode::kStartInCollision,
                                      "RPP: the accept hook rejects the start configuration");
    }
  }
  result.stats.collision_checks = context.collisionChecks();
  result.stats.distance_queries = context.distanceQueries();
  result.stats.time_s = timer.elapsedSeconds();
  return result;
}

PlannerResult JointSpaceRpp::solve(const PlanningProblem& problem,
                                   const TerminationCondition& termination) const {
  return solve(problem, termination, RppAcceptHook{});
}

PlannerResult JointSpaceRpp::solve(const PlanningProblem& problem,
                                   const TerminationCondition& termination,
                                   const RppAcceptHook& accept) const {
  const Eigen::VectorXd goal = problem.goal;
  const RppPotential potential = [goal](const Eigen::VectorXd& q) {
    return (q - goal).cwiseAbs().sum();
  };
  return runRpp(problem, termination, settings_, potential, accept);
}

}  // namespace intent::planner
