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
#include "planner/manipulation/carry_continuity.hpp"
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
constexpr double kPi = 3.14159265358979323846;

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
    start_q_ = ObjectPoseSpace::configuration(start);
    carry_.continuity_rad = settings.continuity_rad;
    carry_.max_grasp_drift_m = settings.max_grasp_drift_m;
    carry_.object_radius_m = scene_.world().body(scene_.world().objectBody()).bounding_radius_m;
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
      // The transfer interpolates an unslid entry from its parent: accept only what it passes.
      if (!slid && !carries(entry.posed, from.world_from_object, next.posed, x)) return;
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

  // The transfer's continuity test between two postures of one grasp (carry_continuity.hpp).
  bool carries(const PosedAssignment& a, const Eigen::Isometry3d& xa, const PosedAssignment& b,
               const Eigen::Isometry3d& xb) {
    scratch_.clear();
    return densifyCarry(assigner_, carry_, carryState(assigner_, a, xa),
                        carryState(assigner_, b, xb), scratch_, &ik_calls_);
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

  // Every assignment feasible at the current node (with reset_needs_joint_hold, those another
  // arm can take while an arriving assignment still holds): a regrasp point (Koga et al. §3.2).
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
    std::vector<PathEntry> list;
    for (const PosedAssignment& p : all) {
      bool joins = !settings_.reset_needs_joint_hold;
      for (std::size_t e = 0; e < node.list.size() && !joins; ++e)
        joins = assigner_.holdTogether(context_, node.list[e].posed, p, node.world_from_object);
      if (joins) list.push_back({p, -1, false});
    }
    if (list.empty()) return false;  // no regrasp could reach any of them here
    node.arriving = std::move(node.list);
    node.list = std::move(list);
    node.reset = true;
    return true;
  }

  // The distance between two object poses as ObjectPoseSpace measures it, the rotation by its
  // angle (rotation vectors of one rotation differ across the angle-pi boundary).
  double poseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
    return (a.translation() - b.translation()).norm() +
           space_->objectRadius() * Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  }

  // Straight to the current target in steps of at most one cell, every step pruned. The node at
  // an intermediate target gets its lattice key, so that the search goes on from it.
  bool tryGoal() {
    const Key& here = path_.back();
    if (goal_tried_.count(here)) return false;
    const Eigen::Isometry3d& target = targets_[target_];
    const Eigen::Isometry3d from = nodes_.back().world_from_object;
    // Rotation vectors' distance where it is short (as before targets), else the angle's.
    double d = space_->distance(ObjectPoseSpace::configuration(from),
                                ObjectPoseSpace::configuration(target));
    if (d > 3.0 * settings_.cell_m) d = poseDistance(from, target);
    if (d > 3.0 * settings_.cell_m) return false;
    goal_tried_.insert(here);
    const int steps = std::max(1, static_cast<int>(std::ceil(d / settings_.cell_m)));
    const Eigen::Quaterniond qa(from.linear()), qb(target.linear());
    const std::size_t saved = nodes_.size();
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.linear() = qa.slerp(t, qb).toRotationMatrix();
      x.translation() = (1 - t) * from.translation() + t * target.translation();
      if (s == steps) x = target;
      if (!poseValid(x) || !swivelContinuous(nodes_.back().world_from_object, x)) break;
      std::vector<PathEntry> list = prune(nodes_.back(), nullptr, x);
      if (list.empty()) break;
      PathNode node;
      node.world_from_object = x;
      node.list = std::move(list);
      nodes_.push_back(std::move(node));
      const bool last = s == steps;
      if (last && target_ + 1 < targets_.size())
        path_.push_back(target_keys_[target_]);
      else
        path_.push_back(Key(6, std::numeric_limits<int>::min() + s));  // off the lattice
      if (last) return true;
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

  // The potentials of target i (NF2 of each control point to its place there).
  void setTarget(std::size_t i) {
    target_ = i;
    fields_.clear();
    for (const Eigen::Vector3d& point : rpp_->controlPoints())
      fields_.push_back(computeNf2(rpp_->grid(), rpp_->field(),
                                   nearestFreeCell(rpp_->grid(), targets_[i] * point)));
    potential_.clear();
    goal_tried_.clear();
  }

  // The lattice key nearest pose x, its rotation vector the one of x's two nearest `near`.
  Key keyNear(const Eigen::Isometry3d& x, const Eigen::VectorXd& near) const {
    Eigen::VectorXd q = ObjectPoseSpace::configuration(x);
    const double angle = q.tail<3>().norm();
    if (angle > 1e-9) {
      const Eigen::Vector3d other = q.tail<3>() * ((angle - 2 * kPi) / angle);
      if ((other - near.tail<3>()).norm() < (q.tail<3>() - near.tail<3>()).norm())
        q.tail<3>() = other;
    }
    Key k(6);
    for (int i = 0; i < 6; ++i)
      k[i] = static_cast<int>(std::lround((q[i] - start_q_[i]) / step_[i]));
    return k;
  }
  Eigen::VectorXd lattice(const Key& k) const {
    Eigen::VectorXd q = start_q_;
    for (int i = 0; i < 6; ++i) q[i] += k[i] * step_[i];
    return q;
  }

  // Intermediate targets of a turn larger than settings_.max_turn_rad (the potentials of three
  // control points have deep minima with the object's centre at the goal and the object not yet
  // turned: a half turn makes the end point's grid distance grow before it shrinks): equal
  // turns about the axis of start -> goal, `way` -1 the other way round, each on the lattice
  // and moved to the nearest lattice position where the object is clear and some assignment is
  // feasible. False where some intermediate pose has no such position within the margin.
  bool turnTargets(int way, std::vector<Eigen::Isometry3d>& targets, std::vector<Key>& keys) {
    targets.clear();
    keys.clear();
    const Eigen::AngleAxisd turn(goal_.linear() * start_.linear().transpose());
    double angle = turn.angle();
    Eigen::Vector3d axis = turn.axis();
    if (way < 0) {
      angle = 2 * kPi - angle;
      axis = -axis;
    }
    const int pieces = settings_.max_turn_rad > 0
                           ? static_cast<int>(std::ceil(angle / settings_.max_turn_rad - 1e-9))
                           : 1;
    Eigen::VectorXd near = start_q_;
    const int reach = static_cast<int>(std::ceil(settings_.workspace_margin_m / settings_.cell_m));
    for (int i = 1; i < pieces; ++i) {
      const double t = static_cast<double>(i) / pieces;
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.linear() = Eigen::AngleAxisd(t * angle, axis).toRotationMatrix() * start_.linear();
      x.translation() = (1 - t) * start_.translation() + t * goal_.translation();
      const Key centre = keyNear(x, near);
      // Lattice positions within the margin of the interpolated one, nearest first.
      std::vector<std::pair<int, Key>> around;
      for (int dx = -reach; dx <= reach; ++dx)
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dz = -reach; dz <= reach; ++dz) {
            const int d2 = dx * dx + dy * dy + dz * dz;
            if (d2 > reach * reach) continue;
            Key k = centre;
            k[0] += dx;
            k[1] += dy;
            k[2] += dz;
            around.push_back({d2, k});
          }
      std::stable_sort(around.begin(), around.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      bool found = false;
      for (const auto& [d2, k] : around) {
        if (clock_.tick()) return false;
        if (!cellValid(k) || !clearOfGrid(pose(k))) continue;
        if (fullList(k).empty()) continue;
        targets.push_back(pose(k));
        keys.push_back(k);
        near = lattice(k);
        found = true;
        break;
      }
      if (!found) return false;
    }
    targets.push_back(goal_);
    return true;
  }

  // Every control point at least two cells from the grid's obstacles: each potential then has
  // its minimum at the point's own place (a goal cell in an obstacle moves to the nearest free
  // cell, which may lie on the obstacle's far side).
  bool clearOfGrid(const Eigen::Isometry3d& x) const {
    for (const Eigen::Vector3d& point : rpp_->controlPoints()) {
      const Cell c = rpp_->grid().cellAt(x * point);
      if (!rpp_->grid().inside(c) || rpp_->field().distance[rpp_->grid().index(c)] < 2)
        return false;
    }
    return true;
  }

  // Every assignment feasible at a lattice cell (cached).
  const std::vector<PosedAssignment>& fullList(const Key& k) {
    auto it = full_.find(k);
    if (it == full_.end())
      it = full_.emplace(k, assigner_.enumerate(context_, pose(k), nullptr, &ik_calls_)).first;
    return it->second;
  }

  // The search through each turn's targets in order; the other way round where the first fails.
  Status search() {
    const PathNode first = nodes_.front();
    Status status;
    for (int way : {1, -1}) {
      const Eigen::AngleAxisd turn(goal_.linear() * start_.linear().transpose());
      if (way < 0 && !(settings_.max_turn_rad > 0 && turn.angle() > kPi - settings_.max_turn_rad))
        break;  // only a near half turn is tried both ways
      path_.assign(1, Key(6, 0));
      nodes_.assign(1, first);
      if (!turnTargets(way, targets_, target_keys_)) {
        if (clock_.expired()) return timeout();
        status = Status::failure(StatusCode::kNoSolution,
                                 "object path: no clear, graspable pose for the object part way "
                                 "through its turn");
        continue;
      }
      status = Status::success();
      for (std::size_t i = 0; i < targets_.size() && status.ok(); ++i) {
        setTarget(i);
        status = searchTarget(path_.size());
      }
      if (status.ok() || status.code == StatusCode::kTimeout) return status;
    }
    return status;
  }

  // RPP from the path's end to the current target; backtracks keep the first `floor` nodes.
  Status searchTarget(std::size_t floor) {
    int backtracks = 0;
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
      ++backtracks_;
      if (++backtracks > settings_.backtrack_limit)
        return Status::failure(StatusCode::kNoSolution,
                               "object path: backtrack limit (" +
                                   std::to_string(settings_.backtrack_limit) +
                                   ") reached without reaching the goal");
      const auto back = static_cast<std::size_t>(rng_.uniformInt(
          static_cast<std::int64_t>(floor) - 1, static_cast<std::int64_t>(path_.size()) - 1));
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
  std::vector<NavigationFunction> fields_;  // the current target's
  std::vector<Eigen::Isometry3d> targets_;  // intermediate targets of a turn, then the goal
  std::vector<Key> target_keys_;            // the intermediate targets' lattice keys
  std::size_t target_ = 0;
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
  CarryContinuity carry_;
  std::vector<CarryState> scratch_;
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
