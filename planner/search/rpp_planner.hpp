#pragma once
// RPP, the Randomized Path Planner (Barraquand & Latombe 1991; Latombe, Robot Motion Planning
// ch. 7; Koga et al. 1994 §3.2 and §6; REFERENCE §4). The C-space is a lattice anchored at the
// start, q(k) = start + k * step; the potential U is evaluated lazily, only at the lattice points
// the search visits. RPP alternates down motions (to the lowest-potential valid axis neighbour)
// with escapes from local minima: random walks of up to T_max steps followed by a new descent,
// kept when they reach a lower minimum; after K failed escapes it backtracks to a random earlier
// point of the path. The paper stops after three backtracks and reports failure.
// Lattice edges are validated lazily, when a path piece is kept (discarded escapes never pay for
// their edges); a failed edge is blocked and the path cut before it, so every returned segment
// has passed the problem's MotionValidator.
//
// JointSpaceRpp is the transit planner of the paper: potential = sum of the angular distances of
// the joints to the goal, joints discretised at 0.05 rad (§6).

#include <functional>

#include "planner/search/path_planner.hpp"

namespace intent::planner {

// Which kind of RPP move proposes the next configuration.
enum class RppMove { kDown, kRandomWalk, kGoal };

// "Accept this next configuration?" A caller hook consulted before every configuration is
// appended to the path (the manipulation planner prunes its grasp-assignment lists here, Koga et
// al. §3.2); returning false makes the move count as blocked.
using RppAcceptHook =
    std::function<bool(const Eigen::VectorXd& from, const Eigen::VectorXd& to, RppMove move)>;

// A C-space potential: finite where the guiding field is defined, +inf elsewhere. Collisions are
// handled by the planner (U is infinite on invalid configurations).
using RppPotential = std::function<double(const Eigen::VectorXd& q)>;

// RPP parameters (defaults: the paper's where it states them, REFERENCE §4 otherwise).
struct RppSettings {
  Eigen::VectorXd step;             // lattice step per coordinate; empty: 0.05 (rad) for all
  int escape_attempts = 50;         // K: random-walk escapes before a backtrack (bench-tuned)
  int max_random_walk_steps = 300;  // T_max: each walk lasts uniform 1..T_max steps (bench-tuned)
  int backtrack_limit = 3;          // backtracks allowed before reporting kNoSolution (paper: 3)
  double goal_connect_distance = 0.2;  // try the straight segment to the goal within this distance
};

// The RPP search on any ConfigurationSpace with a given potential (used by the planners below).
PlannerResult runRpp(const PlanningProblem& problem, const TerminationCondition& termination,
                     const RppSettings& settings, const RppPotential& potential,
                     const RppAcceptHook& accept);

// RPP over arm joint spaces with the paper's transit potential sum_i |q_i - goal_i|.
// Immutable; solve() is thread-safe.
class JointSpaceRpp : public PathPlanner {
 public:
  // Settings as above (step empty: 0.05 rad on every joint).
  explicit JointSpaceRpp(RppSettings settings = {}) : settings_(std::move(settings)) {}
  // "rpp".
  std::string name() const override { return "rpp"; }
  // Plans with the L1 joint-distance potential.
  PlannerResult solve(const PlanningProblem& problem,
                      const TerminationCondition& termination) const override;
  // Same, with a hook consulted before each inserted configuration.
  PlannerResult solve(const PlanningProblem& problem, const TerminationCondition& termination,
                      const RppAcceptHook& accept) const;

 private:
  RppSettings settings_;
};

}  // namespace intent::planner
