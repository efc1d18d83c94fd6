#include "planner/manipulation/object_path_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <unordered_map>

#include "planner/collision/object_pose_space.hpp"
#include "planner/common/random.hpp"
#include "planner/search/navigation_function.hpp"
#include "planner/search/object_rpp_planner.hpp"

namespace intent::planner {
namespace {

using Key = std::vector<int>;

struct KeyHash {
  std::size_t operator()(const Key& key) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    for (int v : key) {
      h ^= static_cast<std::uint32_t>(v);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// IK answers of one arm for one grasp effector at one cell.
struct IkEntry {
  bool ok = false;
  std::vector<Eigen::VectorXd> solutions;
};

class Search {
 public:
  Search(const GraspAssigner& assigner, CollisionContext& context, const Eigen::Isometry3d& start,
         const Eigen::Isometry3d& goal, const ObjectPathSettings& settings,
         const TerminationCondition& termination, std::uint64_t seed)
      : assigner_(assigner),
        scene_(assigner.scene()),
        context_(context),
        start_(start),
        goal_(goal),
        settings_(settings),
        clock_(termination),
        rng_(seed) {
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(settings.workspace_margin_m);
    lower_ = start.translation().cwiseMin(goal.translation()) - margin;
    upper_ = start.translation().cwiseMax(goal.translation()) + margin;
    WorldState base = scene_.worldState(scene_.idleConfiguration(start), start);
    space_ = std::make_unique<ObjectPoseSpace>(scene_.world(), base, lower_, upper_);
    ObjectRppSettings rpp;
    rpp.cell_m = settings.cell_m;
    rpp.rotation_step_rad = settings.rotation_step_rad;
    rpp.arbitration_epsilon = settings.arbitration_epsilon;
    rpp_ = std::make_unique<ObjectRpp>(*space_, rpp);
    step_ = rpp_->step();
    for (const Eigen::Vector3d& point : rpp_->controlPoints())
      fields_.push_back(
          computeNf2(rpp_->grid(), rpp_->field(), nearestFreeCell(rpp_->grid(), goal * point)));
    start_q_ = ObjectPoseSpace::configuration(start);
    for (const SceneArm& arm : scene_.arms()) (void)arm;
  }

  ObjectPathResult run(std::vector<PosedAssignment> initial) {
    const auto t0 = std::chrono::steady_clock::now();
    ObjectPathResult result;
    PathNode first;
    first.world_from_object = start_;
    for (PosedAssignment& p : initial) first.list.push_back({std::move(p), -1, false});
    path_.push_back(Key(6, 0));
    nodes_.push_back(std::move(first));
    if (nodes_.front().list.empty()) {
      result.status = Status::failure(StatusCode::kNoSolution, "no feasible grasp at the start");
    } else {
      result.status = search();
    }
    if (result.status.ok()) {
      result.nodes = nodes_;
      for (const PathNode& n : result.nodes) result.stats.resets += n.reset ? 1 : 0;
    }
    result.stats.iterations = clock_.iterations();
    result.stats.backtracks = backtracks_;
    result.stats.ik_calls = ik_calls_;
    result.stats.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  }

 private:
  enum class Outcome { kMinimum, kGoal, kTimeout };

  Eigen::Isometry3d pose(const Key& k) const {
    Eigen::VectorXd q = start_q_;
    for (int i = 0; i < 6; ++i) q[i] += k[i] * step_[i];
    return ObjectPoseSpace::pose(q);
  }

  double potential(const Key& k) {
    auto it = potential_.find(k);
    if (it != potential_.end()) return it->second;
    const Eigen::Isometry3d x = pose(k);
    double low = kInfinity, high = 0.0;
    const auto& points = rpp_->controlPoints();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double v = fields_[i].interpolate(rpp_->grid(), x * points[i]);
      low = std::min(low, v);
      high = std::max(high, v);
    }
    const double u = low + settings_.arbitration_epsilon * high;
    potential_.emplace(k, u);
    return u;
  }

  // The object clear of the static obstacles and the idle arms at rest, inside the box.
  bool poseValid(const Eigen::Isometry3d& x) {
    const Eigen::Vector3d p = x.translation();
    if ((p.array() < lower_.array()).any() || (p.array() > upper_.array()).any()) return false;
    WorldState& state = context_.scratchState();
    state.arm_q = scene_.idleConfiguration(x);
    state.world_from_object = x;
    state.allowed = AllowedContacts{};
    return !context_.inCollision(state);
  }
  bool cellValid(const Key& k) {
    auto it = valid_.find(k);
    if (it != valid_.end()) return it->second;
    const bool ok = poseValid(pose(k));
    valid_.emplace(k, ok);
    return ok;
  }

  // IK answers at a cell (cached when `key` is a lattice key).
  const IkEntry& ik(const Key* key, const Eigen::Isometry3d& x, int grasp, int effector, int arm,
                    const Eigen::VectorXd& reference, IkEntry& scratch) {
    if (key) {
      Key k = *key;
      k.push_back(grasp);
      k.push_back(effector);
      k.push_back(arm);
      auto it = ik_.find(k);
      if (it != ik_.end()) return it->second;
      IkEntry entry;
      ++ik_calls_;
      entry.ok = assigner_.solveArm(arm, grasp, effector, x, reference, entry.solutions).ok();
      return ik_.emplace(std::move(k), std::move(entry)).first->second;
    }
    ++ik_calls_;
    scratch.ok = assigner_.solveArm(arm, grasp, effector, x, reference, scratch.solutions).ok();
    return scratch;
  }

  // The assignment `grasp` with `arms` continued from postures `from` to pose x: nearest answers,
  // continuity, then collision (cached per cell and chosen answers).
  bool continueAt(const Key* key, const Eigen::Isometry3d& x, int grasp,
                  const std::vector<int>& arms, const std::vector<Eigen::VectorXd>& from,
                  const GraspAssignment& identity, PosedAssignment& out) {
    out.assignment = identity;
    out.assignment.grasp_id = grasp;
    out.scene_arms = arms;
    out.arm_q.resize(arms.size());
    Key collision_key;
    if (key) {
      collision_key = *key;
      collision_key.push_back(grasp);
    }
    IkEntry scratch;
    for (std::size_t e = 0; e < arms.size(); ++e) {
      const IkEntry& answers = ik(key, x, grasp, static_cast<int>(e), arms[e], from[e], scratch);
      if (!answers.ok || answers.solutions.empty()) return false;
      std::size_t best = 0;
      double best_jump = kInfinity;
      for (std::size_t s = 0; s < answers.solutions.size(); ++s) {
        const double jump = (answers.solutions[s] - from[e]).cwiseAbs().maxCoeff();
        if (jump < best_jump) {
          best_jump = jump;
          best = s;
        }
      }
      if (best_jump > settings_.continuity_rad) return false;
      out.arm_q[e] = answers.solutions[best];
      if (key) {
        collision_key.push_back(arms[e]);
        collision_key.push_back(static_cast<int>(best));
      }
    }
    if (key) {
      auto it = free_.find(collision_key);
      if (it != free_.end()) return it->second;
    }
    const bool ok = assigner_.checkCollision(context_, out, x) == Infeasibility::kFeasible;
    if (key) free_.emplace(std::move(collision_key), ok);
    return ok;
  }

  // The previous node's list pruned (and slid) to pose x.
  std::vector<PathEntry> prune(const PathNode& from, const Key* key, const Eigen::Isometry3d& x) {
    std::vector<PathEntry> out;
    std::set<std::vector<int>> seen;  // grasp, arms: one entry each
    auto add = [&](int parent, int grasp, bool slid) {
      const PathEntry& entry = from.list[parent];
      std::vector<int> id{grasp};
      id.insert(id.end(), entry.posed.scene_arms.begin(), entry.posed.scene_arms.end());
      if (seen.count(id)) return;
      PathEntry next;
      if (!continueAt(key, x, grasp, entry.posed.scene_arms, entry.posed.arm_q,
                      entry.posed.assignment, next.posed))
        return;
      seen.insert(id);
      next.parent = parent;
      next.slid = slid;
      out.push_back(std::move(next));
    };
    for (int i = 0; i < static_cast<int>(from.list.size()); ++i)
      add(i, from.list[i].posed.assignment.grasp_id, false);
    if (settings_.slide_distance_m > 0) {
      for (int i = 0; i < static_cast<int>(from.list.size()); ++i)
        for (int h : neighbours(from.list[i].posed.assignment.grasp_id)) add(i, h, true);
    }
    return out;
  }

  const std::vector<int>& neighbours(int grasp) {
    auto it = neighbours_.find(grasp);
    if (it != neighbours_.end()) return it->second;
    return neighbours_
        .emplace(grasp, assigner_.slidingNeighbours(grasp, settings_.slide_distance_m,
                                                    settings_.slide_angle_rad))
        .first->second;
  }

  bool swivelContinuous(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
    for (int m = 0; m < static_cast<int>(scene_.problem().actors.size()); ++m)
      if (std::abs(scene_.swivelFor(m, a) - scene_.swivelFor(m, b)) > settings_.continuity_rad)
        return false;
    return true;
  }

  // kMoved, kBlocked (invalid cell), or kVanished (valid, but no assignment survives).
  enum class Move { kMoved, kBlocked, kVanished };
  Move tryMove(const Key& to) {
    if (!cellValid(to)) return Move::kBlocked;
    const Eigen::Isometry3d x = pose(to);
    if (!swivelContinuous(nodes_.back().world_from_object, x)) return Move::kBlocked;
    std::vector<PathEntry> list = prune(nodes_.back(), &to, x);
    if (list.empty()) return Move::kVanished;
    PathNode node;
    node.world_from_object = x;
    node.list = std::move(list);
    path_.push_back(to);
    nodes_.push_back(std::move(node));
    return Move::kMoved;
  }

  void truncate(std::size_t size) {
    path_.resize(size);
    nodes_.resize(size);
  }

  // Every assignment feasible at the current node: a regrasp point (Koga et al. §3.2).
  bool resetHere() {
    PathNode& node = nodes_.back();
    if (node.reset || !settings_.reset_lists) return false;
    auto it = full_.find(path_.back());
    if (it == full_.end())
      it = full_
               .emplace(path_.back(),
                        assigner_.enumerate(context_, node.world_from_object, nullptr, &ik_calls_))
               .first;
    const std::vector<PosedAssignment>& all = it->second;
    if (all.size() <= node.list.size()) return false;  // nothing new to switch to
    node.arriving = std::move(node.list);
    node.list.clear();
    for (const PosedAssignment& p : all) node.list.push_back({p, -1, false});
    node.reset = true;
    return true;
  }

  // Straight to the exact goal in steps of at most one cell, every step pruned.
  bool tryGoal() {
    const Key& here = path_.back();
    if (goal_tried_.count(here)) return false;
    const Eigen::Isometry3d from = nodes_.back().world_from_object;
    const Eigen::VectorXd a = ObjectPoseSpace::configuration(from);
    const Eigen::VectorXd b = ObjectPoseSpace::configuration(goal_);
    const double d = space_->distance(a, b);
    if (d > 3.0 * settings_.cell_m) return false;
    goal_tried_.insert(here);
    const int steps = std::max(1, static_cast<int>(std::ceil(d / settings_.cell_m)));
    const Eigen::Quaterniond qa(from.linear()), qb(goal_.linear());
    const std::size_t saved = nodes_.size();
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.linear() = qa.slerp(t, qb).toRotationMatrix();
      x.translation() = (1 - t) * from.translation() + t * goal_.translation();
      if (s == steps) x = goal_;
      if (!poseValid(x) || !swivelContinuous(nodes_.back().world_from_object, x)) break;
      std::vector<PathEntry> list = prune(nodes_.back(), nullptr, x);
      if (list.empty()) break;
      PathNode node;
      node.world_from_object = x;
      node.list = std::move(list);
      nodes_.push_back(std::move(node));
      path_.push_back(Key(6, std::numeric_limits<int>::min() + s));  // off the lattice
      if (s == steps) return true;
    }
    truncate(saved);
    return false;
  }

  Outcome descend() {
    std::vector<std::pair<double, int>> candidates(12);
    while (true) {
      if (clock_.tick()) return Outcome::kTimeout;
      if (tryGoal()) return Outcome::kGoal;
      const Key here = path_.back();
      const double u = potential(here);
      for (int j = 0; j < 12; ++j) {
        Key k = here;
        k[j / 2] += (j % 2) ? -1 : 1;
        candidates[j] = {potential(k), j};
      }
      std::sort(candidates.begin(), candidates.end());
      bool moved = false, vanished = false;
      for (const auto& [value, j] : candidates) {
        if (!(value < u)) break;
        Key k = here;
        k[j / 2] += (j % 2) ? -1 : 1;
        const Move m = tryMove(k);
        if (m == Move::kMoved) {
          moved = true;
          break;
        }
        vanished = vanished || m == Move::kVanished;
      }
      if (moved) continue;
      if (vanished && resetHere()) continue;  // a regrasp point: try the lower cells again
      return Outcome::kMinimum;
    }
  }

  Outcome randomWalk(int steps) {
    for (int s = 0; s < steps; ++s) {
      if (clock_.tick()) return Outcome::kTimeout;
      Key k = path_.back();
      bool moves = false;
      for (int i = 0; i < 6; ++i) {
        const int d = static_cast<int>(rng_.uniformInt(-1, 1));
        k[i] += d;
        moves = moves || d != 0;
      }
      if (moves && tryMove(k) == Move::kMoved && tryGoal()) return Outcome::kGoal;
    }
    return Outcome::kMinimum;
  }

  Status timeout() const {
    return Status::failure(
        StatusCode::kTimeout,
        "object path: time limit reached after " + std::to_string(clock_.iterations()) + " moves");
  }

  Status search() {
    if (!std::isfinite(potential(path_.back())))
      return Status::failure(StatusCode::kNoSolution,
                             "object path: the start lies outside the goal's potential field (no "
                             "free workspace path for the object)");
    Outcome outcome = descend();
    if (outcome == Outcome::kTimeout) return timeout();
    if (outcome == Outcome::kGoal) return Status::success();
    double best = potential(path_.back());
    int failures = 0;
    while (true) {
      const std::size_t saved = path_.size();
      const int steps = static_cast<int>(rng_.uniformInt(1, settings_.max_random_walk_steps));
      outcome = randomWalk(steps);
      if (outcome == Outcome::kMinimum) outcome = descend();
      if (outcome == Outcome::kTimeout) return timeout();
      if (outcome == Outcome::kGoal) return Status::success();
      const double reached = potential(path_.back());
      if (reached < best) {
        best = reached;
        failures = 0;
        continue;
      }
      truncate(saved);
      if (++failures < settings_.escape_attempts) continue;
      if (++backtracks_ > settings_.backtrack_limit)
        return Status::failure(StatusCode::kNoSolution,
                               "object path: backtrack limit (" +
                                   std::to_string(settings_.backtrack_limit) +
                                   ") reached without reaching the goal");
      const auto back =
          static_cast<std::size_t>(rng_.uniformInt(0, static_cast<std::int64_t>(path_.size()) - 1));
      truncate(back + 1);
      outcome = randomWalk(settings_.max_random_walk_steps);
      if (outcome == Outcome::kMinimum) outcome = descend();
      if (outcome == Outcome::kTimeout) return timeout();
      if (outcome == Outcome::kGoal) return Status::success();
      best = potential(path_.back());
      failures = 0;
    }
  }

  const GraspAssigner& assigner_;
  const ManipulationScene& scene_;
  CollisionContext& context_;
  Eigen::Isometry3d start_, goal_;
  const ObjectPathSettings& settings_;
  TerminationClock clock_;
  Random rng_;
  Eigen::Vector3d lower_, upper_;
  std::unique_ptr<ObjectPoseSpace> space_;
  std::unique_ptr<ObjectRpp> rpp_;
  std::vector<NavigationFunction> fields_;
  Eigen::VectorXd step_, start_q_;
  std::vector<Key> path_;
  std::vector<PathNode> nodes_;
  std::unordered_map<Key, double, KeyHash> potential_;
  std::unordered_map<Key, bool, KeyHash> valid_;
  std::unordered_map<Key, IkEntry, KeyHash> ik_;
  std::unordered_map<Key, bool, KeyHash> free_;
  std::unordered_map<Key, std::vector<PosedAssignment>, KeyHash> full_;
  std::unordered_map<int, std::vector<int>> neighbours_;
  std::set<Key> goal_tried_;
  std::int64_t backtracks_ = 0;
  std::int64_t ik_calls_ = 0;
};

}  // namespace

ObjectPathResult searchObjectPath(const GraspAssigner& assigner, CollisionContext& context,
                                  const Eigen::Isometry3d& start,
                                  std::vector<PosedAssignment> initial,
                                  const Eigen::Isometry3d& goal, const ObjectPathSettings& settings,
                                  const TerminationCondition& termination, std::uint64_t seed) {
  const std::int64_t checks0 = context.collisionChecks();
  Search search(assigner, context, start, goal, settings, termination, seed);
  ObjectPathResult result = search.run(std::move(initial));
  result.stats.collision_checks = context.collisionChecks() - checks0;
  return result;
}

}  // namespace intent::planner
