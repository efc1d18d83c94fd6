#include "planner/manipulation/manipulation_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "planner/collision/arm_joint_space.hpp"
#include "planner/kinematics/hand_model.hpp"
#include "planner/common/random.hpp"
#include "planner/manipulation/carry_continuity.hpp"
#include "planner/manipulation/joint_subset_space.hpp"
#include "planner/search/path_smoother.hpp"
#include "planner/search/rrt_connect_planner.hpp"

namespace intent::planner {
namespace {

using Clock = std::chrono::steady_clock;
using Config = std::vector<Eigen::VectorXd>;  // per mechanism, its full q

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// One arm's attachment during a regrasp: a grasp effector at a posture.
struct Attach {
  int grasp = -1;  // -1: free, at rest
  int effector = -1;
  Eigen::VectorXd arm_q;
};
using HoldState = std::vector<Attach>;  // per scene arm

// A planned piece before it becomes a PlanSegment.
struct Piece {
  SegmentKind kind = SegmentKind::kTransit;
  std::vector<int> moving;     // scene arms
  HoldState holding;           // who holds during the piece (object static or moving)
  GraspAssignment assignment;  // reached for / carried with
  std::vector<Config> path;    // waypoints
  std::vector<Eigen::Isometry3d> object_pose;  // per waypoint
  bool resting = false;                        // the object rests during the piece
  std::vector<int> grasp_after;                // scene arms that grasp at its end
  std::vector<int> release_before;             // scene arms that let go at its start
  bool after_goal = false;  // the release at the goal: a resting object is on its goal support
};

std::string assignmentName(const ManipulationScene& scene, const GraspAssignment& a) {
  std::string text = "grasp " + std::to_string(a.grasp_id) + " (";
  for (std::size_t i = 0; i < a.arms.size(); ++i)
    text +=
        (i ? ", " : "") + scene.problem().actors[a.arms[i].mechanism].info.arms[a.arms[i].arm].name;
  return text + ")";
}

// The planner of one task.
class TaskPlanner {
 public:
  TaskPlanner(const ManipulationProblem& problem, int task, SceneState& state,
              const ManipulationSettings& settings, Random& rng, PlanStats& stats,
              Clock::time_point deadline_start)
      : problem_(problem),
        goal_(problem.tasks[task]),
        task_(task),
        state_(state),
        settings_(settings),
        rng_(rng),
        stats_(stats),
        run_start_(deadline_start),
        scene_(problem, goal_.object, state, settings.swivel),
        assigner_(scene_),
        context_(scene_.world()),
        open_fingers_(openFingers(scene_)),
        finger_groups_(fingerGroups(scene_)) {}

  Status plan(std::vector<Piece>& pieces) {
    const ObjectModel& object = problem_.objects[goal_.object];
    const std::string who = object.name + ": ";
    X0_ = state_.world_from_object[goal_.object];
    for (const Eigen::Vector3d& v : object.mesh.vertices)
      object_radius_ = std::max(object_radius_, v.norm());
    support0_ = scene_.findBody(state_.support[goal_.object]);
    held_ = !state_.holders[goal_.object].empty();

    // The current holding (from earlier tasks), as an assignment.
    current_.assign(scene_.arms().size(), Attach{});
    std::vector<PosedAssignment> initial;
    if (held_) {
      PosedAssignment posed;
      const auto& holders = state_.holders[goal_.object];
      posed.assignment.grasp_id = state_.holder_grasps[goal_.object].front();
      for (std::size_t h = 0; h < holders.size(); ++h) {
        const int a = scene_.findArm(holders[h].mechanism, holders[h].arm);
        const SceneArm& arm = scene_.arms()[a];
        Eigen::VectorXd q(arm.arm_variables.size());
        for (std::size_t k = 0; k < arm.arm_variables.size(); ++k)
          q[k] = state_.mechanism_q[arm.mechanism][arm.arm_variables[k]];
        current_[a] = {state_.holder_grasps[goal_.object][h], holders[h].effector_index, q};
        posed.assignment.arms.push_back(holders[h]);
        posed.assignment.ik_branches.push_back(0);
        posed.scene_arms.push_back(a);
        posed.arm_q.push_back(q);
      }
      initial.push_back(posed);
    } else {
      AssignmentCounts counts;
      initial = assigner_.enumerate(context_, X0_, &counts, &stats_.ik_calls, support0_);
      if (initial.empty())
        return Status::failure(StatusCode::kNoSolution,
                               who + "no feasible grasp at its start (" + counts.describe() + ")");
    }

    // The goal pose, and whether the object is let go there.
    Eigen::Isometry3d goal = X0_;
    BodyId goal_support = -1;
    bool release = false;
    std::vector<bool> giver_arms, receiver_arms;
    const Status g = goalPose(goal, goal_support, release, giver_arms, receiver_arms, initial);
    if (!g.ok()) return Status::failure(g.code, who + g.message);
    if (!giver_arms.empty()) {
      std::vector<PosedAssignment> kept;
      for (PosedAssignment& p : initial) {
        bool ok = true;
        for (int a : p.scene_arms) ok = ok && giver_arms[a];
        if (ok) kept.push_back(std::move(p));
      }
      initial = std::move(kept);
      if (initial.empty())
        return Status::failure(StatusCode::kNoSolution,
                               who + "no feasible grasp for the giver at its start");
    }

    // Object path: lift, modified RPP, lower.
    const auto t_path = Clock::now();
    std::vector<std::vector<PathNode>> paths;
    const Status p = objectPath(initial, goal, goal_support, giver_arms, paths);
    stats_.object_path_s += seconds(t_path);
    if (!p.ok()) return Status::failure(p.code, who + p.message);
    goal_support_ = goal_support;

    // The end: let go, hand over, or keep holding.
    std::vector<PosedAssignment> receivers;
    if (!receiver_arms.empty()) {
      GraspAssigner receiver(scene_, receiver_arms);
      receivers = receiver.enumerate(context_, goal, nullptr, &stats_.ik_calls);
      if (receivers.empty())
        return Status::failure(StatusCode::kNoSolution,
                               who + "the receiver has no feasible grasp at the hand-over pose");
    }
    // The layer search on each object path in turn (fewest resets first): on one path the
    // lists a layer arrives with are often a single assignment, so when its regrasp cannot be
    // planned no other choice on that path remains, while another path regrasps elsewhere.
    Status failure;
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const std::vector<PathNode>& nodes = paths[k];
      // Layers: cut at the resets.
      std::vector<int> cuts{0};
      for (int i = 1; i < static_cast<int>(nodes.size()); ++i)
        if (nodes[i].reset) cuts.push_back(i);
      cuts.push_back(static_cast<int>(nodes.size()) - 1);
      const auto t_layers = Clock::now();
      const double transit_before = stats_.transit_s;
      std::vector<Piece> out;
      Status why;
      const bool ok = chooseLayer(nodes, cuts, 0, current_, release, receivers, out, why);
      stats_.layer_search_s += seconds(t_layers) - (stats_.transit_s - transit_before);
      if (k == 0) failure = why;  // the best path's reason
      if (ok) {
        stats_.layers += static_cast<int>(cuts.size()) - 1;
        pieces.insert(pieces.end(), out.begin(), out.end());
        return Status::success();
      }
      if (why.code == StatusCode::kTimeout) {
        failure = why;
        break;
      }
    }
    return Status::failure(failure.code, who + failure.message);
  }

  // The last configuration reached (for the state carried over).
  const Config& finalConfig() const { return final_config_; }
  const HoldState& finalHolding() const { return final_holding_; }
  const Eigen::Isometry3d& finalPose() const { return final_pose_; }
  BodyId finalSupport() const { return final_support_; }
  // What the object rests on after the task: a prop's name, the site it was put on when that
  // site is on an actor's body (worn), or "" when it is held.
  std::string finalSupportName() const {
    if (!final_holding_.empty() && !attached(final_holding_).empty()) return "";
    if (final_support_ >= 0) return scene_.world().body(final_support_).name;
    if (goal_.site >= 0 && problem_.sites[goal_.site].actor >= 0)
      return problem_.sites[goal_.site].name;
    return state_.support[goal_.object];
  }
  const ManipulationScene& scene() const { return scene_; }
  // Collision queries run on this task's context.
  std::int64_t collisionChecks() const { return context_.collisionChecks(); }

 private:
  // Postures per side tried for a hand-over pose, in enumeration order.
  static constexpr std::size_t kHandOverPostures = 24;

  // Whether a receiver can take one of its grasps at X while `giver` still holds (both arms at
  // their grasps at once, clear of each other).
  bool leavesRoomFor(const PosedAssignment& giver, const std::vector<PosedAssignment>& receivers,
                     const Eigen::Isometry3d& x) {
    for (const PosedAssignment& r : receivers) {
      HoldState both = fromPosed(giver);
      const HoldState rs = fromPosed(r);
      for (std::size_t a = 0; a < rs.size(); ++a)
        if (rs[a].grasp >= 0) both[a] = rs[a];
      WorldState state = scene_.worldState(configOf(both, x), x);
      state.allowed = scene_.allowedFor(attached(both), -1);
      if (!context_.inCollision(state)) return true;
    }
    return false;
  }

  // Goal pose per verb (docs/manipulation.md).
  Status goalPose(Eigen::Isometry3d& goal, BodyId& goal_support, bool& release,
                  std::vector<bool>& giver, std::vector<bool>& receiver,
                  const std::vector<PosedAssignment>& initial) {
    using Verb = TaskGoal::Verb;
    const TriangleMesh& mesh = problem_.objects[goal_.object].mesh;
    auto restingOn = [&](int obstacle, const Eigen::Vector2d& xy_world,
                         const Eigen::Matrix3d& rotation) {
      double min_z = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& v : mesh.vertices) min_z = std::min(min_z, (rotation * v).z());
      Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
      x.linear() = rotation;
      x.translation() << xy_world, *problem_.obstacles[obstacle].top_z_m - min_z;
      return x;
    };
    const Eigen::Matrix3d current = X0_.linear();
    if (goal_.verb == Verb::kHold) return Status::success();
    if (goal_.verb == Verb::kPickUp) {
      goal.translation().z() += settings_.pick_up_height_m;
      return Status::success();
    }
    if (goal_.verb == Verb::kGive) {
      if (goal_.receiver < 0) return Status::failure(StatusCode::kInvalidInput, "give to whom?");
      giver.assign(scene_.arms().size(), false);
      receiver.assign(scene_.arms().size(), false);
      int giver_mechanism = -1;
      if (held_) giver_mechanism = state_.holders[goal_.object].front().mechanism;
      for (std::size_t a = 0; a < scene_.arms().size(); ++a) {
        const int m = scene_.arms()[a].mechanism;
        receiver[a] = m == goal_.receiver;
        giver[a] = m != goal_.receiver && (giver_mechanism < 0 || m == giver_mechanism);
      }
      if (giver_mechanism < 0) {
        for (const PosedAssignment& p : initial)
          if (giver[p.scene_arms.front()]) {
            giver_mechanism = scene_.arms()[p.scene_arms.front()].mechanism;
            break;
          }
        if (giver_mechanism < 0)
          return Status::failure(StatusCode::kNoSolution, "no other actor can grasp it to give it");
        for (std::size_t a = 0; a < scene_.arms().size(); ++a)
          giver[a] = scene_.arms()[a].mechanism == giver_mechanism;
      }
      // Hand-over pose: between the two actors, where the giver and the receiver can grasp at
      // once with postures clear of each other (docs/manipulation.md "Hand-overs"): along the
      // line between their bases, the middle first, at heights from 0.9 m, the object turned
      // about the vertical by quarter turns.
      const Eigen::Vector3d from = problem_.actors[giver_mechanism].world_from_base.translation();
      const Eigen::Vector3d to = problem_.actors[goal_.receiver].world_from_base.translation();
      GraspAssigner g(scene_, giver), r(scene_, receiver);
      const double lowest = X0_.translation().z() + settings_.pick_up_height_m;
      for (double t : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8})
        for (double z : {0.9, 1.0, 0.8, 1.1})
          for (double turn : {0.0, 0.5, -0.5, 1.0}) {
            Eigen::Isometry3d x = X0_;
            x.translation().head<2>() = (1 - t) * from.head<2>() + t * to.head<2>();
            x.translation().z() = std::max(z, lowest);
            x.linear() =
                Eigen::AngleAxisd(turn * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                X0_.linear();
            if (!objectClear(x)) continue;
            const std::vector<PosedAssignment> gs = g.enumerate(context_, x, nullptr, &stats_.ik_calls);
            if (gs.empty()) continue;
            std::vector<PosedAssignment> rs = r.enumerate(context_, x, nullptr, &stats_.ik_calls);
            if (rs.size() > kHandOverPostures) rs.resize(kHandOverPostures);
            for (std::size_t i = 0; i < gs.size() && i < kHandOverPostures; ++i)
              if (leavesRoomFor(gs[i], rs, x)) {
                goal = x;
                return Status::success();
              }
          }
      return Status::failure(
          StatusCode::kNoSolution,
          "no hand-over pose between '" + problem_.actors[giver_mechanism].info.name + "' and '" +
              problem_.actors[goal_.receiver].info.name + "' where both can grasp");
    }
    if (goal_.site >= 0) {
      const SiteModel& site = problem_.sites[goal_.site];
      if (site.actor < 0) {
        goal = site.parent_from_site;
      } else {
        // The site moves with the swivel, which tracks the object: a fixed point.
        Eigen::VectorXd q = state_.mechanism_q[site.actor];
        const int v = problem_.actors[site.actor].info.swivel_variable;
        for (int i = 0; i < 20; ++i) {
          goal = scene_.linkPose(site.actor, q, site.link) * site.parent_from_site;
          if (v < 0) break;
          const double s = scene_.swivelFor(site.actor, goal);
          if (std::abs(s - q[v]) < 1e-9) break;
          q[v] = s;
        }
        // Worn (a site on an actor's body): the object slides on along a straight approach.
        const Status a = wornApproach(site, q, goal);
        if (!a.ok()) return a;
      }
      if (!objectClear(goal))
        return Status::failure(StatusCode::kNoSolution,
                               "the goal '" + site.name + "' puts it inside an obstacle");
      release = goal_.verb == Verb::kPut;
      return Status::success();
    }
    if (goal_.position_m) {
      goal.linear() = goal_.rotation ? *goal_.rotation : current;
      goal.translation() = *goal_.position_m;
      return Status::success();
    }
    if (goal_.support >= 0) {
      const ObstacleModel& prop = problem_.obstacles[goal_.support];
      if (!prop.top_z_m)
        return Status::failure(StatusCode::kInvalidInput, "'" + prop.name + "' has no top");
      goal_support = scene_.obstacleBody(goal_.support);
      release = true;
      const double yaw = goal_.yaw_rad ? *goal_.yaw_rad : std::atan2(current(1, 0), current(0, 0));
      const Eigen::Matrix3d rotation =
          goal_.yaw_rad ? Eigen::Matrix3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))
                        : current;
      std::vector<Eigen::Vector2d> candidates;
      if (goal_.at_xy_m) {
        candidates.push_back(
            (prop.world_from_prop * Eigen::Vector3d(goal_.at_xy_m->x(), goal_.at_xy_m->y(), 0))
                .head<2>());
      } else {
        // The planner's choice: points over the prop's top, nearest the object first.
        Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
        for (const Eigen::Vector3d& v : prop.mesh.vertices) {
          const Eigen::Vector3d w = prop.world_from_prop * v;
          lo = lo.cwiseMin(w.head<2>());
          hi = hi.cwiseMax(w.head<2>());
        }
        for (int i = 1; i < 6; ++i)
          for (int j = 1; j < 6; ++j)
            candidates.push_back(lo +
                                 Eigen::Vector2d((hi - lo).x() * i / 6, (hi - lo).y() * j / 6));
        const Eigen::Vector2d here = X0_.translation().head<2>();
        std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
          return (a - here).norm() < (b - here).norm();
        });
      }
      for (const Eigen::Vector2d& xy : candidates) {
        const Eigen::Isometry3d x = restingOn(goal_.support, xy, rotation);
        if ((x.translation() - X0_.translation()).norm() < 1e-6) continue;
        if (!assigner_.enumerate(context_, x, nullptr, &stats_.ik_calls, goal_support).empty()) {
          goal = x;
          return Status::success();
        }
      }
      return Status::failure(StatusCode::kNoSolution,
                             std::string("no feasible grasp at the goal on '") + prop.name + "'");
    }
    return Status::failure(StatusCode::kInvalidInput, "the task '" + goal_.text + "' has no goal");
  }

  // The object alone at x, clear of the static world and of every actor in its idle
  // configuration (what the object-path search requires of each of its cells).
  bool objectClear(const Eigen::Isometry3d& x) {
    WorldState& w = context_.scratchState();
    w.arm_q = scene_.idleConfiguration(x);
    w.world_from_object = x;
    w.allowed = AllowedContacts{};
    return !context_.inCollision(w);
  }

  // A site on an actor's body (glasses on the head): the object cannot be routed into the pose
  // by the lattice search (it straddles the body with millimetres to spare), so it comes to an
  // approach pose backed out along a straight line and slides on from there. The line: the
  // actor's facing (a human's torso forward, horizontal), else straight up; the distance: the
  // object's extent along it plus two cells, lengthened cell by cell (to its diameter) until
  // the approach pose and every cell-sized step of the slide are clear of the world.
  Status wornApproach(const SiteModel& site, const Eigen::VectorXd& q,
                      const Eigen::Isometry3d& goal) {
    const ActorModel& actor = problem_.actors[site.actor];
    std::vector<Eigen::Vector3d> directions;
    if (actor.human) {
      Eigen::Vector3d forward =
          scene_.linkPose(site.actor, q, actor.human->torsoLink()).linear().col(1);
      forward.z() = 0;
      if (forward.norm() > 1e-6) directions.push_back(forward.normalized());
    }
    directions.push_back(Eigen::Vector3d::UnitZ());
    const TriangleMesh& mesh = problem_.objects[goal_.object].mesh;
    double radius = 0;
    for (const Eigen::Vector3d& v : mesh.vertices) radius = std::max(radius, v.norm());
    const double cell = settings_.object_path.cell_m;
    for (const Eigen::Vector3d& dir : directions) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const Eigen::Vector3d& v : mesh.vertices) {
        const double t = (goal.linear() * v).dot(dir);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
      for (double d = hi - lo + 2 * cell; d <= 2 * radius + 4 * cell; d += cell) {
        bool clear = true;
        const int steps = static_cast<int>(std::ceil(d / cell));
        for (int s = steps; s >= 1 && clear; --s) {
          Eigen::Isometry3d x = goal;
          x.translation() += dir * (d * s / steps);
          clear = objectClear(x);
        }
        if (!clear) continue;
        approach_ = goal;
        approach_->translation() += dir * d;
        return Status::success();
      }
    }
    return Status::failure(StatusCode::kNoSolution,
                           "no straight approach onto the site '" + site.name +
                               "' is clear of the actor's body (tried its facing and from above)");
  }

  // The list pruned from one node to pose x (straight moves: lift and lower).
  std::vector<PathEntry> pruneStraight(const PathNode& from, const Eigen::Isometry3d& x,
                                       BodyId support) {
    std::vector<PathEntry> out;
    for (int i = 0; i < static_cast<int>(from.list.size()); ++i) {
      PathEntry next;
      if (assigner_.track(from.list[i].posed, x, settings_.object_path.continuity_rad, next.posed,
                          &stats_.ik_calls) != Infeasibility::kFeasible)
        continue;
      if (assigner_.checkCollision(context_, next.posed, x, nullptr, support) !=
          Infeasibility::kFeasible)
        continue;
      std::vector<CarryState> steps;  // the transfer's own continuity test (carry_continuity.hpp)
      if (!densifyCarry(assigner_, carryLimits(6),
                        carryState(assigner_, from.list[i].posed, from.world_from_object),
                        carryState(assigner_, next.posed, x), steps, &stats_.ik_calls))
        continue;
      next.parent = i;
      out.push_back(std::move(next));
    }
    return out;
  }

  // The assignments of `all` (every one feasible at x, in the air) that a regrasp can reach
  // from the arriving list: those another arm can take while an arriving one still holds (the
  // object-path search's reset rule, ObjectPathSettings::reset_needs_joint_hold). A grasp next
  // to the face that leaves the other hand no room cannot be taken there, and a layer starting
  // with it would fail its regrasp whatever else is chosen.
  std::vector<PosedAssignment> takeable(std::vector<PosedAssignment> all,
                                        const std::vector<PathEntry>& arriving,
                                        const Eigen::Isometry3d& x) {
    std::vector<PosedAssignment> out;
    for (PosedAssignment& p : all) {
      bool joins = !settings_.object_path.reset_needs_joint_hold;
      for (std::size_t e = 0; e < arriving.size() && !joins; ++e)
        joins = assigner_.holdTogether(context_, arriving[e].posed, p, x);
      if (joins) out.push_back(std::move(p));
    }
    return out;
  }

  // Straight vertical move in steps of at most one cell; the node at `touching` (0 or last)
  // may touch `support`.
  // With `regrasp_points`, a step whose list would vanish makes the node before it a regrasp
  // point instead (its list reset to every assignment feasible there, once per node).
  bool straight(std::vector<PathNode>& nodes, const Eigen::Isometry3d& to, BodyId support_at_end,
                bool regrasp_points = false) {
    const Eigen::Isometry3d from = nodes.back().world_from_object;
    const double d = (to.translation() - from.translation()).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(d / settings_.object_path.cell_m)));
    for (int s = 1; s <= steps; ++s) {
      Eigen::Isometry3d x = from;
      x.translation() = from.translation() + (to.translation() - from.translation()) * s / steps;
      PathNode node;
      node.world_from_object = x;
      node.list = pruneStraight(nodes.back(), x, s == steps ? support_at_end : -1);
      if (node.list.empty() && regrasp_points && nodes.size() > 1 && !nodes.back().reset) {
        PathNode& here = nodes.back();
        std::vector<PosedAssignment> all =
            assigner_.enumerate(context_, here.world_from_object, nullptr, &stats_.ik_calls);
        here.arriving = std::move(here.list);
        here.list.clear();
        for (PosedAssignment& p : takeable(std::move(all), here.arriving, here.world_from_object))
          here.list.push_back({std::move(p), -1, false});
        here.reset = true;
        node.list = pruneStraight(here, x, s == steps ? support_at_end : -1);
      }
      if (node.list.empty()) return false;
      nodes.push_back(std::move(node));
    }
    return true;
  }

  // The object paths found, fewest resets first (then fewest nodes); each starts at the start.
  Status objectPath(const std::vector<PosedAssignment>& initial, const Eigen::Isometry3d& goal,
                    BodyId goal_support, const std::vector<bool>& usable,
                    std::vector<std::vector<PathNode>>& paths) {
    std::vector<PathNode> nodes;
    PathNode first;
    first.world_from_object = X0_;
    for (const PosedAssignment& p : initial) first.list.push_back({p, -1, false});
    nodes.push_back(std::move(first));
    if ((goal.translation() - X0_.translation()).norm() < 1e-9 &&
        Eigen::AngleAxisd(goal.linear().transpose() * X0_.linear()).angle() < 1e-9) {
      paths.push_back(std::move(nodes));
      return Status::success();  // hold: no motion
    }
    const Eigen::Vector3d up(0, 0, settings_.lift_m);
    Eigen::Isometry3d start = X0_, end = goal;
    if (support0_ >= 0 && !held_) {
      start.translation() += up;
      if (!straight(nodes, start, -1))
        return Status::failure(StatusCode::kNoSolution,
                               "object path: no grasp can lift it off its support");
    }
    if (goal_support >= 0) end.translation() += up;
    if (approach_) end = *approach_;
    std::unique_ptr<GraspAssigner> restricted;
    const GraspAssigner* assigner = &assigner_;
    if (!usable.empty()) {
      restricted = std::make_unique<GraspAssigner>(scene_, usable);
      assigner = restricted.get();
    }
    // The search is randomised (its walks) and its resets are the plan's regrasps, each of
    // which costs transit paths far more than a search does. So it runs several times, with
    // successive seeds; the layer search takes the paths with the fewest resets first.
    const std::vector<PathNode> lifted = nodes;
    Status first_failure;
    auto resets = [](const std::vector<PathNode>& n) {
      return std::count_if(n.begin(), n.end(), [](const PathNode& p) { return p.reset; });
    };
    for (int attempt = 0; attempt < std::max(1, settings_.object_path_attempts); ++attempt) {
      const double remaining = settings_.time_limit_s - seconds(run_start_);
      if (remaining <= 0) break;
      std::vector<PathNode> candidate = lifted;
      const Status s = objectPathAttempt(*assigner, start, end, goal, goal_support, remaining,
                                         candidate);
      if (!s.ok()) {
        if (attempt == 0) first_failure = s;
        continue;
      }
      paths.push_back(std::move(candidate));
      if (resets(paths.back()) == 0) break;  // nothing to gain
    }
    if (paths.empty()) {
      if (first_failure.ok())
        return Status::failure(StatusCode::kTimeout, "object path: time limit");
      return first_failure;
    }
    std::stable_sort(paths.begin(), paths.end(), [&](const auto& p, const auto& q) {
      return resets(p) != resets(q) ? resets(p) < resets(q) : p.size() < q.size();
    });
    return Status::success();
  }

  // One search from the lifted start `start` to `end` (the raised goal or the worn approach),
  // then the lowering onto the goal's support or the slide onto a worn goal, appended to
  // `nodes` (which ends at the lifted start).
  Status objectPathAttempt(const GraspAssigner& assigner, const Eigen::Isometry3d& start,
                           const Eigen::Isometry3d& end, const Eigen::Isometry3d& goal,
                           BodyId goal_support, double remaining, std::vector<PathNode>& nodes) {
    std::vector<PosedAssignment> list;
    for (const PathEntry& e : nodes.back().list) list.push_back(e.posed);
    ObjectPathSettings path_settings = settings_.object_path;
    path_settings.max_grasp_drift_m = settings_.max_grasp_drift_m;  // the transfer's own
    ObjectPathResult result = searchObjectPath(assigner, context_, start, list, end, path_settings,
                                               TerminationCondition{remaining, 0}, rng_.next());
    stats_.ik_calls += result.stats.ik_calls;
    if (!result.status.ok()) return result.status;
    // Join: the search's first node is the lifted start (its list = the lift's last list,
    // unless the search reset it there).
    if (result.nodes.front().reset) {
      nodes.back().arriving = std::move(nodes.back().list);
      nodes.back().list = std::move(result.nodes.front().list);
      nodes.back().reset = true;
    }
    for (std::size_t i = 1; i < result.nodes.size(); ++i)
      nodes.push_back(std::move(result.nodes[i]));
    if (goal_support >= 0 && !straight(nodes, goal, goal_support))
      return Status::failure(StatusCode::kNoSolution,
                             "object path: no grasp can lower it onto the goal");
    if (approach_ && !slideOn(nodes, goal)) {
      AssignmentCounts at_goal;
      assigner_.enumerate(context_, goal, &at_goal, &stats_.ik_calls);
      return Status::failure(StatusCode::kNoSolution,
                             "object path: no grasp can slide it from its approach pose onto "
                             "the site (at the site: " + at_goal.describe() + ")");
    }
    return Status::success();
  }

  // The straight slide from the approach pose (nodes.back()) onto a worn goal. Where no grasp
  // carried so far survives the next step, that node becomes a regrasp point: a hand takes the
  // glasses by a temple near the hinge, as in Koga et al.'s Fig. 1.
  bool slideOn(std::vector<PathNode>& nodes, const Eigen::Isometry3d& goal) {
    const std::size_t at = nodes.size();
    const PathNode approach = nodes.back();
    if (straight(nodes, goal, -1, true)) return true;
    nodes.resize(at);
    nodes.back() = approach;
    return false;
  }

  // ---- Configurations of holding states ----
  HoldState fromPosed(const PosedAssignment& p) const {
    HoldState s(scene_.arms().size());
    for (std::size_t e = 0; e < p.scene_arms.size(); ++e)
      s[p.scene_arms[e]] = {p.assignment.grasp_id, static_cast<int>(e), p.arm_q[e]};
    return s;
  }
  Config configOf(const HoldState& s, const Eigen::Isometry3d& x) const {
    Config q = scene_.idleConfiguration(x);
    for (std::size_t a = 0; a < s.size(); ++a) {
      if (s[a].grasp < 0) continue;
      const SceneArm& arm = scene_.arms()[a];
      for (std::size_t k = 0; k < arm.arm_variables.size(); ++k)
        q[arm.mechanism][arm.arm_variables[k]] = s[a].arm_q[k];
      const Eigen::VectorXd& f = assigner_.fingers(s[a].grasp, s[a].effector, static_cast<int>(a));
      for (std::size_t k = 0; k < arm.finger_variables.size(); ++k)
        q[arm.mechanism][arm.finger_variables[k]] = f[k];
    }
    return q;
  }
  std::vector<int> attached(const HoldState& s) const {
    std::vector<int> out;
    for (std::size_t a = 0; a < s.size(); ++a)
      if (s[a].grasp >= 0) out.push_back(static_cast<int>(a));
    return out;
  }

  // ---- Transit paths ----
  // A collision-free path from qa to qb moving only `coordinates`, object fixed at x.
  std::optional<std::vector<Config>> transit(const Config& qa, const Config& qb,
                                             const Eigen::Isometry3d& x,
                                             const std::vector<JointRef>& coordinates,
                                             const AllowedContacts& allowed,
                                             std::int64_t iterations = 0) {
    const auto t0 = Clock::now();
    ++stats_.transit_plans;
    if (iterations <= 0) iterations = settings_.transit_iterations;
    WorldState base = scene_.worldState(qa, x);
    base.allowed = allowed;
    JointSubsetSpace space(scene_.world(), coordinates, base);
    MotionValidator validator(space, settings_.validator);
    WorldState goal_state = scene_.worldState(qb, x);
    PlanningProblem problem{&space, &validator, space.project(base), space.project(goal_state),
                            rng_.next()};
    std::vector<Eigen::VectorXd> path;
    if (validator.checkMotion(context_, problem.start, problem.goal)) {
      path = {problem.start, problem.goal};
    } else {
      RrtConnectPlanner rrt;
      // No transit outlasts the planner's time limit.
      const double left_s = settings_.time_limit_s - seconds(run_start_);
      if (left_s <= 0) {
        stats_.transit_s += seconds(t0);
        return std::nullopt;
      }
      const PlannerResult result =
          rrt.solve(problem, TerminationCondition{std::min(settings_.transit_time_s, left_s),
                                                  iterations});
      stats_.collision_checks += result.stats.collision_checks;
      if (!result.status.ok()) {
        stats_.transit_s += seconds(t0);
        return std::nullopt;
      }
      PathSmoother smoother(PathSmootherSettings{settings_.smoothing_shortcuts, 0.0});
      path = smoother.smooth(validator, context_, result.path, rng_.next());
      // Re-validate what was smoothed (ompl#746).
      for (std::size_t i = 1; i < path.size(); ++i)
        if (!validator.checkMotion(context_, path[i - 1], path[i])) {
          stats_.transit_s += seconds(t0);
          return std::nullopt;
        }
    }
    std::vector<Config> out;
    for (const Eigen::VectorXd& c : path) {
      WorldState s;
      space.toWorldState(c, s);
      out.push_back(s.arm_q);
    }
    stats_.transit_s += seconds(t0);
    return out;
  }

  std::vector<JointRef> armCoordinates(int a) const {
    const SceneArm& arm = scene_.arms()[a];
    std::vector<JointRef> c;
    for (int v : arm.arm_variables) c.push_back({arm.mechanism, v});
    for (int v : arm.finger_variables) c.push_back({arm.mechanism, v});
    return c;
  }

  // ---- Pre-grasps (docs/manipulation.md "Pre-grasps") ----
  // Per scene arm, the value each finger variable opens to (NaN: it keeps its grasp value). A
  // human finger opens by straightening (flexion 0; the relaxed rest hand is more flexed than
  // some pinches); its spread and the thumb's opposition
  // only swing it sideways, which can carry it through the object, so they keep theirs. A
  // robot finger opens to whichever joint limit takes its body farther from the tool's Z axis
  // (the grasp generator's rule, docs/grasp-sets.md).
  static std::vector<Eigen::VectorXd> openFingers(const ManipulationScene& scene) {
    std::vector<Eigen::VectorXd> out;
    for (const SceneArm& arm : scene.arms()) {
      const ActorModel& actor = scene.problem().actors[arm.mechanism];
      const KinematicTree& tree = actor.human ? actor.human->tree() : *actor.robot_tree;
      Eigen::VectorXd open(arm.finger_variables.size());
      for (std::size_t k = 0; k < arm.finger_variables.size(); ++k) {
        const int v = arm.finger_variables[k];
        open[k] = actor.rest_q[v];
        const JointSpec& joint = tree.joint(tree.jointOfVariable(v));
        if (actor.human) {
          const std::string& key = HandModel::postureKeys()[k % HandModel::kDof];
          open[k] = key == "thumbMetacarpal" || key.find("Spread") != std::string::npos
                        ? std::numeric_limits<double>::quiet_NaN()
                        : std::clamp(0.0, joint.lower, joint.upper);  // straight
          continue;
        }
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        int count = 0;
        for (const LinkGeometrySpec& g : actor.links)
          if (g.link == joint.child_link)
            for (const Eigen::Vector3d& p : g.mesh.vertices) {
              centroid += g.link_from_mesh * p;
              ++count;
            }
        if (count == 0) continue;  // nothing to move away: open = rest
        centroid /= count;
        auto offAxis = [&](double value) {
          Eigen::VectorXd q = actor.rest_q;
          q[v] = value;
          const Eigen::Vector3d p =
              scene.linkPose(arm.mechanism, q, arm.effector_link).inverse() *
              (scene.linkPose(arm.mechanism, q, joint.child_link) * centroid);
          return std::hypot(p.x(), p.y());
        };
        open[k] = offAxis(joint.lower) > offAxis(joint.upper) ? joint.lower : joint.upper;
      }
      out.push_back(open);
    }
    return out;
  }

  // Per scene arm, its fingers: the finger variables (indices into finger_variables) that
  // move one finger. A human hand's five by posture key ("index..." is the index), a robot's
  // one per joint.
  static std::vector<std::vector<std::vector<int>>> fingerGroups(const ManipulationScene& scene) {
    std::vector<std::vector<std::vector<int>>> out;
    for (const SceneArm& arm : scene.arms()) {
      const bool human = scene.problem().actors[arm.mechanism].human != nullptr;
      std::map<std::string, std::vector<int>> by_finger;
      std::vector<std::string> order;
      for (int k = 0; k < static_cast<int>(arm.finger_variables.size()); ++k) {
        std::string finger = std::to_string(k);
        if (human) {
          const std::string& key = HandModel::postureKeys()[k % HandModel::kDof];
          finger = key.substr(0, key.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"));
        }
        if (!by_finger.count(finger)) order.push_back(finger);
        by_finger[finger].push_back(k);
      }
      std::vector<std::vector<int>> groups;
      for (const std::string& f : order) groups.push_back(by_finger[f]);
      out.push_back(groups);
    }
    return out;
  }

  // The finger coordinates of arm a, and its arm coordinates.
  std::vector<JointRef> fingerCoordinates(int a) const {
    const SceneArm& arm = scene_.arms()[a];
    std::vector<JointRef> c;
    for (int v : arm.finger_variables) c.push_back({arm.mechanism, v});
    return c;
  }
  std::vector<JointRef> armOnlyCoordinates(int a) const {
    const SceneArm& arm = scene_.arms()[a];
    std::vector<JointRef> c;
    for (int v : arm.arm_variables) c.push_back({arm.mechanism, v});
    return c;
  }

  // Whether the straight motion qa -> qb of `coordinates` (nothing else moves) is valid.
  bool straightMotion(const Config& qa, const Config& qb, const Eigen::Isometry3d& x,
                      const std::vector<JointRef>& coordinates, const AllowedContacts& allowed) {
    WorldState base = scene_.worldState(qa, x);
    base.allowed = allowed;
    JointSubsetSpace space(scene_.world(), coordinates, base);
    MotionValidator validator(space, settings_.validator);
    const Eigen::VectorXd a = space.project(base), b = space.project(scene_.worldState(qb, x));
    return a == b || validator.checkMotion(context_, a, b);
  }

  // How arm a leaves the grasp it has in s (object at x), as waypoints from the grasp: the
  // fingers open where the hand is (each finger the widest of kOpenings whose finger-only
  // motion is valid), then the open hand backs straight away from the object along the first retreat that is
  // valid - up and towards the arm's base, up, towards the base, away from the object's origin,
  // kRetreats_m far (IK for the backed-off hand; its joints may not move more than
  // kRetreatJump_rad). Read backwards it is how a hand arrives at a grasp: a straight
  // approach with the hand pre-shaped, then the fingers close. Ends where it could get to: a
  // hand that cannot back away travels from its opened grasp posture.
  static constexpr double kOpenings[] = {1.0, 0.6, 0.3};
  static constexpr double kRetreats_m[] = {0.06, 0.03};
  static constexpr double kRetreatJump_rad = 0.6;
  std::vector<Config> leaveGrasp(int a, const HoldState& s, const Eigen::Isometry3d& x,
                                 const AllowedContacts& allowed) {
    const SceneArm& arm = scene_.arms()[a];
    const int m = arm.mechanism;
    std::vector<Config> out{configOf(s, x)};
    // Each finger opens as far as it can on its own (the fingers of a hand are not checked
    // against each other, so their motions are independent): where the object lies on a
    // table, the index that pinches it cannot straighten into the table top while the thumb
    // opens fully.
    Config open = out.front();
    for (const std::vector<int>& finger : finger_groups_[a]) {
      for (double opening : kOpenings) {
        Config trial = open;
        bool moves = false;
        for (int k : finger) {
          const double target = open_fingers_[a][k];
          if (std::isnan(target)) continue;
          double& value = trial[m][arm.finger_variables[k]];
          moves = moves || std::abs(target - value) > 1e-9;
          value += opening * (target - value);
        }
        if (!moves) break;
        if (straightMotion(open, trial, x, fingerCoordinates(a), allowed)) {
          open = trial;
          break;
        }
      }
    }
    if (straightMotion(out.front(), open, x, fingerCoordinates(a), allowed) &&
        !(open == out.front()))
      out.push_back(open);
    const Eigen::Isometry3d target = assigner_.effectorTarget(s[a].grasp, s[a].effector, x);
    const Eigen::Vector3d hand = target.translation();
    const ActorModel& actor = scene_.problem().actors[m];
    const KinematicTree& tree = actor.human ? actor.human->tree() : *actor.robot_tree;
    const int base_link = tree.joint(tree.jointOfVariable(arm.arm_variables.front())).parent_link;
    const Eigen::Vector3d base = scene_.linkPose(m, out.front()[m], base_link).translation();
    auto withinLimits = [&](const Eigen::VectorXd& q) {
      for (std::size_t k = 0; k < arm.arm_variables.size(); ++k) {
        const JointSpec& j = tree.joint(tree.jointOfVariable(arm.arm_variables[k]));
        if (q[k] < j.lower - 1e-9 || q[k] > j.upper + 1e-9) return false;
      }
      return true;
    };
    Eigen::Vector3d back = base - hand;
    back.z() = 0;
    back = back.norm() > 1e-9 ? back.normalized() : Eigen::Vector3d::Zero();
    Eigen::Vector3d away = hand - x.translation();
    away = away.norm() > 1e-9 ? away.normalized() : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d directions[] = {(up + back).normalized(), up, back, away};
    std::vector<Eigen::VectorXd> solutions;
    for (double distance : kRetreats_m)
      for (const Eigen::Vector3d& d : directions) {
        if (d.squaredNorm() < 0.5) continue;
        Eigen::Isometry3d backed = target;
        backed.translation() += distance * d;
        ++stats_.ik_calls;
        if (!assigner_.solveEffector(a, backed, x, s[a].arm_q, solutions).ok() ||
            solutions.empty())
          continue;
        const Eigen::VectorXd& q = solutions.front();
        if ((q - s[a].arm_q).cwiseAbs().maxCoeff() > kRetreatJump_rad) continue;
        if (!withinLimits(q)) continue;
        Config retreat = out.back();
        for (std::size_t k = 0; k < arm.arm_variables.size(); ++k)
          retreat[m][arm.arm_variables[k]] = q[k];
        if (straightMotion(out.back(), retreat, x, armOnlyCoordinates(a), allowed)) {
          out.push_back(retreat);
          return out;
        }
      }
    ++stats_.pregrasp_fallbacks;
    return out;
  }

  // Arm a's part of a regrasp: from holding sa to holding sb (they differ in arm a only), the
  // object at x. Leaving a grasp and arriving at one go through their pre-grasps (leaveGrasp),
  // and a transit joins the two.
  std::optional<std::vector<Config>> armChange(int a, const HoldState& sa, const HoldState& sb,
                                               const Eigen::Isometry3d& x,
                                               const AllowedContacts& allowed) {
    std::vector<Config> head{configOf(sa, x)}, tail{configOf(sb, x)};
    if (sa[a].grasp >= 0) head = leaveGrasp(a, sa, x, allowed);
    if (sb[a].grasp >= 0) {
      tail = leaveGrasp(a, sb, x, allowed);
      std::reverse(tail.begin(), tail.end());
    }
    // The arm's path is searched in its joints alone (7 for a human arm, not 7 + 19 with the
    // fingers), with the leaving hand shape. The fingers then change to the arriving shape
    // along that path (in step with the arm's joint travel), else where the arm arrives, else
    // where it leaves (the arm still: timing gives that its own time); each way re-validated.
    // Only where none is valid does the search run in arm and finger joints together.
    const Config& from = head.back();
    const Config& to = tail.front();
    const std::vector<JointRef> fingers = fingerCoordinates(a), coordinates = armCoordinates(a);
    std::vector<Config> out = head;
    auto push = [&](const Config& q) {
      bool same = true;
      for (std::size_t m = 0; m < q.size() && same; ++m) same = q[m] == out.back()[m];
      if (!same) out.push_back(q);
    };
    auto append = [&](const std::vector<Config>& path) {
      for (std::size_t i = 1; i < path.size(); ++i) push(path[i]);
    };
    auto valid = [&](const std::vector<Config>& path) {
      for (std::size_t i = 1; i < path.size(); ++i)
        if (!straightMotion(path[i - 1], path[i], x, coordinates, allowed)) return false;
      return true;
    };
    auto withShape = [&](Config q, const Config& shape, double f) {
      for (const JointRef& c : fingers)
        q[c.arm][c.variable] += f * (shape[c.arm][c.variable] - q[c.arm][c.variable]);
      return q;
    };
    Config goal = withShape(to, from, 1.0);  // the arriving arm posture, the leaving shape
    if (auto arm_path = transit(from, goal, x, armOnlyCoordinates(a), allowed)) {
      const SceneArm& arm = scene_.arms()[a];
      std::vector<double> travel{0.0};
      for (std::size_t i = 1; i < arm_path->size(); ++i) {
        double d = 0;
        for (int v : arm.arm_variables)
          d += std::abs((*arm_path)[i][arm.mechanism][v] - (*arm_path)[i - 1][arm.mechanism][v]);
        travel.push_back(travel.back() + d);
      }
      std::vector<Config> blended, arrive_shape;
      for (std::size_t i = 0; i < arm_path->size(); ++i) {
        const double f = travel.back() > 0 ? travel[i] / travel.back() : 1.0;
        blended.push_back(withShape((*arm_path)[i], to, f));
        arrive_shape.push_back(withShape((*arm_path)[i], to, 1.0));
      }
      std::vector<Config> candidates[3];
      candidates[0] = blended;
      candidates[1] = *arm_path;
      candidates[1].push_back(to);
      candidates[2] = {from};
      candidates[2].insert(candidates[2].end(), arrive_shape.begin(), arrive_shape.end());
      for (int c = 0; c < 3; ++c) {
        if (!valid(candidates[c])) continue;
        append(candidates[c]);
        append(tail);
        return out;
      }
    }
    // The leaving shape does not fit where the arm arrives (e.g. the arriving pre-grasp is the
    // opened grasp itself, next to the object): change the fingers to the arriving shape where
    // the arm leaves, then search the arm's joints with that shape.
    const Config start = withShape(from, to, 1.0);
    if (straightMotion(from, start, x, fingers, allowed))
      if (auto arm_path = transit(start, to, x, armOnlyCoordinates(a), allowed)) {
        push(start);
        append(*arm_path);
        append(tail);
        return out;
      }
    // Last, arm and fingers together (26 joints for a human arm): each iteration costs far
    // more, and where the shapes above fail it rarely succeeds late, so it gets fewer.
    auto middle = transit(from, to, x, coordinates, allowed, settings_.joint_transit_iterations);
    if (!middle) return std::nullopt;
    append(*middle);
    append(tail);
    return out;
  }

  // ---- Regrasp: breadth-first over single-arm changes ----
  struct StateKey {
    std::vector<int> option;  // per scene arm, pool index or -1
    bool operator<(const StateKey& o) const { return option < o.option; }
  };

  // Plans the pieces from holding `from` to holding `to` at pose x (the object rests on
  // `support` when >= 0: nobody needs to hold it). False with `why` when no sequence works.
  bool regrasp(const HoldState& from, const HoldState& to, const Eigen::Isometry3d& x,
               BodyId support, bool may_rest, const std::vector<PathEntry>& pool_source,
               std::vector<Piece>& out, std::string& why) {
    const int n = static_cast<int>(scene_.arms().size());
    // Option pools: the two end states' attachments first, then the nearest others.
    std::vector<std::vector<Attach>> pool(n);
    auto addOption = [&](int a, const Attach& at) {
      for (const Attach& o : pool[a])
        if (o.grasp == at.grasp && o.effector == at.effector && o.arm_q.isApprox(at.arm_q)) return;
      pool[a].push_back(at);
    };
    for (int a = 0; a < n; ++a) {
      if (from[a].grasp >= 0) addOption(a, from[a]);
      if (to[a].grasp >= 0) addOption(a, to[a]);
    }
    for (int a = 0; a < n; ++a) {
      std::vector<std::pair<double, Attach>> others;
      for (const PathEntry& e : pool_source)
        for (std::size_t k = 0; k < e.posed.scene_arms.size(); ++k)
          if (e.posed.scene_arms[k] == a) {
            const Eigen::VectorXd& ref = from[a].grasp >= 0 ? from[a].arm_q : e.posed.arm_q[k];
            others.push_back(
                {(e.posed.arm_q[k] - ref).norm(),
                 {e.posed.assignment.grasp_id, static_cast<int>(k), e.posed.arm_q[k]}});
          }
      std::stable_sort(others.begin(), others.end(),
                       [](const auto& p, const auto& q) { return p.first < q.first; });
      for (std::size_t i = 0; i < others.size() && static_cast<int>(pool[a].size()) <
                                                       settings_.regrasp_options_per_arm + 2;
           ++i)
        addOption(a, others[i].second);
    }
    auto keyOf = [&](const HoldState& s) {
      StateKey k{std::vector<int>(n, -1)};
      for (int a = 0; a < n; ++a)
        if (s[a].grasp >= 0)
          for (std::size_t i = 0; i < pool[a].size(); ++i)
            if (pool[a][i].grasp == s[a].grasp && pool[a][i].effector == s[a].effector &&
                pool[a][i].arm_q.isApprox(s[a].arm_q))
              k.option[a] = static_cast<int>(i);
      return k;
    };
    auto stateOf = [&](const StateKey& k) {
      HoldState s(n);
      for (int a = 0; a < n; ++a)
        if (k.option[a] >= 0) s[a] = pool[a][k.option[a]];
      return s;
    };
    std::map<StateKey, bool> valid;
    auto stateValid = [&](const StateKey& k) {
      auto it = valid.find(k);
      if (it != valid.end()) return it->second;
      bool ok = true;
      int holding = 0;
      for (int a = 0; a < n && ok; ++a) {
        if (k.option[a] < 0) continue;
        ++holding;
        for (int b = 0; b < a; ++b)
          if (k.option[b] >= 0 && pool[a][k.option[a]].grasp == pool[b][k.option[b]].grasp &&
              pool[a][k.option[a]].effector == pool[b][k.option[b]].effector)
            ok = false;  // no two arms on one grasp effector
      }
      if (!may_rest && holding == 0) ok = false;
      if (ok) {
        const HoldState s = stateOf(k);
        WorldState& w = context_.scratchState();
        w.arm_q = configOf(s, x);
        w.world_from_object = x;
        w.allowed = scene_.allowedFor(attached(s), support);
        ok = !context_.inCollision(w);
      }
      valid.emplace(k, ok);
      return ok;
    };
    const StateKey start = keyOf(from), goal = keyOf(to);
    std::set<std::pair<StateKey, StateKey>> failed;
    std::map<std::pair<StateKey, StateKey>, std::vector<Config>> planned;
    for (int attempt = 0; attempt < settings_.regrasp_attempts; ++attempt) {
      if (seconds(run_start_) > settings_.time_limit_s) {
        why = "time limit reached";
        return false;
      }
      // Breadth-first search for the fewest changes.
      std::map<StateKey, StateKey> parent;
      std::map<StateKey, int> depth;
      std::deque<StateKey> queue{start};
      depth[start] = 0;
      bool found = start.option == goal.option;
      while (!queue.empty() && !found) {
        const StateKey k = queue.front();
        queue.pop_front();
        if (depth[k] >= settings_.regrasp_depth) continue;
        for (int a = 0; a < n && !found; ++a) {
          if (!scene_.arms()[a].available) continue;
          // During arm a's move the others hold (or the object rests).
          int others = 0;
          for (int b = 0; b < n; ++b) others += (b != a && k.option[b] >= 0) ? 1 : 0;
          if (!may_rest && others == 0) continue;
          for (int o = -1; o < static_cast<int>(pool[a].size()) && !found; ++o) {
            if (o == k.option[a]) continue;
            StateKey next = k;
            next.option[a] = o;
            if (depth.count(next) || failed.count({k, next}) || !stateValid(next)) continue;
            depth[next] = depth[k] + 1;
            parent[next] = k;
            if (next.option == goal.option) found = true;
            queue.push_back(next);
          }
        }
      }
      if (!found) {
        why = "no sequence of at most " + std::to_string(settings_.regrasp_depth) +
              " single-arm changes" + (attempt > 0 ? " with transit paths" : "");
        return false;
      }
      std::vector<StateKey> chain{goal};
      while (chain.back().option != start.option) chain.push_back(parent[chain.back()]);
      std::reverse(chain.begin(), chain.end());
      // Transit for each change (cached); a failure marks the edge and searches again.
      std::vector<Piece> pieces;
      bool ok = true;
      for (std::size_t i = 1; i < chain.size() && ok; ++i) {
        if (seconds(run_start_) > settings_.time_limit_s) {
          why = "time limit reached";
          return false;
        }
        const auto edge = std::make_pair(chain[i - 1], chain[i]);
        int a = 0;
        while (chain[i - 1].option[a] == chain[i].option[a]) ++a;
        const HoldState sa = stateOf(chain[i - 1]), sb = stateOf(chain[i]);
        auto it = planned.find(edge);
        if (it == planned.end()) {
          std::vector<int> touching = attached(sa);
          for (int b : attached(sb)) touching.push_back(b);
          auto path = armChange(a, sa, sb, x, scene_.allowedFor(touching, support));
          if (!path) {
            failed.insert(edge);
            ok = false;
            break;
          }
          it = planned.emplace(edge, *path).first;
        }
        Piece piece;
        piece.moving = {a};
        piece.holding = sa;
        piece.holding[a] = Attach{};
        piece.resting = may_rest && attached(piece.holding).empty();
        bool other_actor = true;
        for (int b : attached(piece.holding))
          other_actor = other_actor && scene_.arms()[b].mechanism != scene_.arms()[a].mechanism;
        piece.kind = piece.resting                          ? SegmentKind::kTransit
                     : (other_actor && sb[a].grasp >= 0)    ? SegmentKind::kHandOver
                     : sb[a].grasp >= 0 || sa[a].grasp >= 0 ? SegmentKind::kRegrasp
                                                            : SegmentKind::kTransit;
        if (piece.resting && attached(sa).empty() && sb[a].grasp >= 0)
          piece.kind = SegmentKind::kTransit;
        if (sb[a].grasp >= 0) {
          piece.assignment.grasp_id = sb[a].grasp;
          piece.assignment.arms.push_back(
              {scene_.arms()[a].mechanism, scene_.arms()[a].arm, sb[a].effector});
          piece.assignment.ik_branches.push_back(0);
          piece.grasp_after = {a};
        }
        piece.path = it->second;
        piece.object_pose.assign(piece.path.size(), x);
        // Letting go happens at the start of the piece (the end of the previous segment).
        if (sa[a].grasp >= 0) piece.release_before.push_back(a);
        pieces.push_back(std::move(piece));
      }
      if (!ok) continue;
      out.insert(out.end(), pieces.begin(), pieces.end());
      return true;
    }
    why = "every sequence found needed a transit that could not be planned";
    return false;
  }

  // ---- Layers, depth-first ----
  // The postures of a layer's entry traced back from its last node to its first.
  std::vector<PosedAssignment> trace(const std::vector<PathNode>& nodes, int first, int last,
                                     int entry) const {
    std::vector<PosedAssignment> out;
    int e = entry;
    for (int i = last; i >= first; --i) {
      const std::vector<PathEntry>& list =
          (i == last && nodes[i].reset && i != first) ? nodes[i].arriving : nodes[i].list;
      out.push_back(list[e].posed);
      e = list[e].parent;
      if (i > first && e < 0) break;
    }
    std::reverse(out.begin(), out.end());
    return out;
  }

  // One configuration of a transfer: the object at x held by posture p (from node `node`).
  struct Carried {
    PosedAssignment posture;
    Eigen::Isometry3d x;
    Config q;
    int node;  // the path node it is, or the node ending the interval it was inserted in
  };

  CarryContinuity carryLimits(int depth) const {
    return {settings_.object_path.continuity_rad, settings_.max_grasp_drift_m, object_radius_,
            depth};
  }

  // Between two carried configurations, the waypoints of the shared carry-continuity test
  // (carry_continuity.hpp), the one the object-path search accepted the edge by.
  bool densify(const Carried& a, const Carried& b, int depth, std::vector<Carried>& out) {
    std::vector<CarryState> steps;
    if (!densifyCarry(assigner_, carryLimits(depth), {a.posture, a.x, a.q}, {b.posture, b.x, b.q},
                      steps, &stats_.ik_calls))
      return false;
    for (CarryState& s : steps) out.push_back({std::move(s.posture), s.x, std::move(s.q), b.node});
    return true;
  }

  // Validates a layer's transfer with the object held; returns its piece.
  std::optional<Piece> transfer(const std::vector<PathNode>& nodes, int first, int last,
                                const std::vector<PosedAssignment>& postures) {
    Piece piece;
    piece.kind = SegmentKind::kTransfer;
    piece.moving = postures.front().scene_arms;
    piece.holding = fromPosed(postures.front());
    piece.assignment = postures.front().assignment;
    const SceneArm& holder = scene_.arms()[postures.front().scene_arms.front()];
    std::vector<int> all_arms;
    for (int m = 0; m < scene_.world().armCount(); ++m) all_arms.push_back(m);
    std::vector<Carried> carried;
    for (int i = first; i <= last; ++i) {
      Carried c{postures[i - first], nodes[i].world_from_object,
                assigner_.configuration(postures[i - first], nodes[i].world_from_object), i};
      if (carried.empty()) {
        carried.push_back(std::move(c));
      } else if (c.posture.assignment.grasp_id != carried.back().posture.assignment.grasp_id) {
        carried.push_back(std::move(c));  // a slide to a neighbouring grasp: no interpolation
      } else {
        const Carried previous = carried.back();
        if (!densify(previous, c, 6, carried)) return std::nullopt;
      }
    }
    for (const Carried& c : carried) {
      piece.path.push_back(c.q);
      piece.object_pose.push_back(c.x);
    }
    const Eigen::Isometry3d link_from_object =
        scene_
            .linkPose(holder.mechanism, piece.path.front()[holder.mechanism], holder.effector_link)
            .inverse() *
        nodes[first].world_from_object;
    auto flat = [&](const Config& q) {
      int size = 0;
      for (const auto& v : q) size += static_cast<int>(v.size());
      Eigen::VectorXd out(size);
      int k = 0;
      for (const auto& v : q) {
        out.segment(k, v.size()) = v;
        k += static_cast<int>(v.size());
      }
      return out;
    };
    const int n_nodes = static_cast<int>(nodes.size());
    for (std::size_t k = 1; k < carried.size(); ++k) {
      // The grasp may slide between entries: validate each piece with its own holders. The
      // interval belongs to path nodes i-1 -> i (for the support rules).
      const int i = carried[k].node;
      const PosedAssignment& p = carried[k].posture;
      const bool touches_support =
          (i - 1 == 0 && support0_ >= 0 && !held_) || (i == n_nodes - 1 && goal_support_ >= 0);
      const BodyId support = i - 1 == 0 && support0_ >= 0 && !held_ ? support0_ : goal_support_;
      WorldState base = scene_.worldState(piece.path[k - 1], carried[k - 1].x);
      base.allowed = scene_.allowedFor(p.scene_arms, touches_support ? support : -1);
      const Eigen::Isometry3d held_from_object =
          p.assignment.grasp_id == postures.front().assignment.grasp_id
              ? link_from_object
              : scene_.linkPose(holder.mechanism, piece.path[k - 1][holder.mechanism],
                                holder.effector_link)
                        .inverse() *
                    carried[k - 1].x;
      ArmJointSpace space(scene_.world(), all_arms, base,
                          HeldObject{holder.mechanism, holder.effector_link, held_from_object});
      MotionValidator validator(space, settings_.validator);
      if (!validator.checkMotion(context_, flat(piece.path[k - 1]), flat(piece.path[k])))
        return std::nullopt;
    }
    return piece;
  }

  bool chooseLayer(const std::vector<PathNode>& nodes, const std::vector<int>& cuts, int layer,
                   const HoldState& holding, bool release,
                   const std::vector<PosedAssignment>& receivers, std::vector<Piece>& out,
                   Status& failure) {
    const int layers = static_cast<int>(cuts.size()) - 1;
    const int first = cuts[layer], last = cuts[layer + 1];
    const Eigen::Isometry3d x = nodes[first].world_from_object;
    const std::vector<PathEntry>& ends =
        (nodes[last].reset && last != first) ? nodes[last].arriving : nodes[last].list;
    // Candidate entries, each traced; distinct starting assignments first. Before a hand-over,
    // the entries whose grasp leaves room for some receiver's grasp come first.
    std::vector<int> order(ends.size());
    for (std::size_t e = 0; e < ends.size(); ++e) order[e] = static_cast<int>(e);
    if (layer + 1 == layers && !receivers.empty()) {
      std::vector<char> roomy(ends.size());
      for (std::size_t e = 0; e < ends.size(); ++e)
        roomy[e] = leavesRoomFor(ends[e].posed, receivers, nodes[last].world_from_object);
      std::stable_partition(order.begin(), order.end(), [&](int e) { return roomy[e] != 0; });
    }
    std::string last_why;
    int tried = 0;
    for (int k = 0; k < static_cast<int>(order.size()) && tried < settings_.layer_candidates; ++k) {
      const int e = order[k];
      if (seconds(run_start_) > settings_.time_limit_s) {
        failure = Status::failure(StatusCode::kTimeout,
                                  "layer " + std::to_string(layer + 1) + ": time limit reached");
        return false;
      }
      const std::vector<PosedAssignment> postures = trace(nodes, first, last, e);
      if (static_cast<int>(postures.size()) != last - first + 1) continue;
      ++tried;
      const HoldState start = fromPosed(postures.front());
      // Reach the layer's first grasp: from the initial configuration, or a regrasp.
      std::vector<Piece> pieces;
      std::string why;
      const BodyId support = (first == 0 && !held_) ? support0_ : -1;
      if (layer == 0 && first == 0) swivelFirst(x, pieces);
      if (!regrasp(holding, start, x, support, support >= 0, nodes[first].list, pieces, why)) {
        last_why = (layer == 0 ? "transit to assignment "
                               : "regrasp between layers " + std::to_string(layer) + " and " +
                                     std::to_string(layer + 1) + " to ") +
                   assignmentName(scene_, postures.front().assignment) + ": " + why;
        continue;
      }
      const std::optional<Piece> carried = transfer(nodes, first, last, postures);
      if (!carried) {
        last_why = "layer " + std::to_string(layer + 1) + ": transfer with " +
                   assignmentName(scene_, postures.front().assignment) + " fails motion validation";
        continue;
      }
      if (last > first) pieces.push_back(*carried);
      const HoldState end = fromPosed(postures.back());
      if (layer + 1 < layers) {
        if (chooseLayer(nodes, cuts, layer + 1, end, release, receivers, pieces, failure)) {
          out.insert(out.end(), pieces.begin(), pieces.end());
          return true;
        }
        last_why = failure.message;
        continue;
      }
      // The end of the task.
      const Eigen::Isometry3d xg = nodes[last].world_from_object;
      if (release) {
        const std::size_t before = pieces.size();
        if (!regrasp(end, HoldState(scene_.arms().size()), xg, goal_support_, true, {}, pieces,
                     why)) {
          last_why = "release at the goal: " + why;
          continue;
        }
        for (std::size_t i = before; i < pieces.size(); ++i) pieces[i].after_goal = true;
        final_holding_ = HoldState(scene_.arms().size());
        final_support_ = goal_support_;
      } else if (!receivers.empty()) {
        bool handed = false;
        // The options of the regrasp: every assignment feasible at the hand-over pose, so that
        // a giver whose grasp leaves no room can first change hands.
        std::vector<PathEntry> pool;
        for (PosedAssignment& p : assigner_.enumerate(context_, xg, nullptr, &stats_.ik_calls))
          pool.push_back({std::move(p), -1, false});
        for (const PosedAssignment& r : receivers) {
          // The receiver takes its grasp, then the giver lets go and rests.
          HoldState both = end;
          const HoldState rs = fromPosed(r);
          for (std::size_t a = 0; a < rs.size(); ++a)
            if (rs[a].grasp >= 0) both[a] = rs[a];
          std::vector<Piece> attempt;
          if (regrasp(end, rs, xg, -1, false, pool, attempt, why)) {
            pieces.insert(pieces.end(), attempt.begin(), attempt.end());
            final_holding_ = rs;
            handed = true;
            break;
          }
        }
        if (!handed) {
          last_why = "hand-over: " + why;
          continue;
        }
        final_support_ = -1;
      } else {
        final_holding_ = end;
        final_support_ = -1;
      }
      final_pose_ = xg;
      final_config_ = configOf(final_holding_, xg);
      out.insert(out.end(), pieces.begin(), pieces.end());
      return true;
    }
    failure = Status::failure(StatusCode::kNoSolution,
                              last_why.empty()
                                  ? "layer " + std::to_string(layer + 1) + ": no assignment to try"
                                  : last_why);
    return false;
  }

  // The chair turns to the object before the first grasp (arms at rest relative to it).
  void swivelFirst(const Eigen::Isometry3d& x, std::vector<Piece>& pieces) {
    if (swivel_piece_) {
      if (!swivel_piece_->path.empty()) pieces.push_back(*swivel_piece_);
      return;
    }
    swivel_piece_ = Piece{};
    const Config target = scene_.idleConfiguration(x);
    std::vector<JointRef> coordinates;
    for (int m = 0; m < static_cast<int>(target.size()); ++m) {
      const int v = problem_.actors[m].info.swivel_variable;
      if (v >= 0 && std::abs(target[m][v] - state_.mechanism_q[m][v]) > 1e-9)
        coordinates.push_back({m, v});
    }
    if (coordinates.empty()) return;
    Config from = target;
    for (const JointRef& c : coordinates)
      from[c.arm][c.variable] = state_.mechanism_q[c.arm][c.variable];
    auto path = transit(from, target, x, coordinates, scene_.allowedFor({}, support0_));
    if (!path) return;  // the regrasp's validity checks will fail instead
    Piece piece;
    piece.kind = SegmentKind::kTransit;
    piece.holding = HoldState(scene_.arms().size());
    piece.resting = true;
    piece.path = *path;
    piece.object_pose.assign(piece.path.size(), x);
    swivel_piece_ = piece;
    pieces.push_back(std::move(piece));
  }

  const ManipulationProblem& problem_;
  const TaskGoal& goal_;
  int task_;
  SceneState& state_;
  const ManipulationSettings& settings_;
  Random& rng_;
  PlanStats& stats_;
  Clock::time_point run_start_;
  ManipulationScene scene_;
  GraspAssigner assigner_;
  CollisionContext context_;
  std::vector<Eigen::VectorXd> open_fingers_;  // per scene arm (openFingers)
  std::vector<std::vector<std::vector<int>>> finger_groups_;  // per scene arm (fingerGroups)
  Eigen::Isometry3d X0_ = Eigen::Isometry3d::Identity();
  BodyId support0_ = -1, goal_support_ = -1;
  bool held_ = false;
  std::optional<Piece> swivel_piece_;
  std::optional<Eigen::Isometry3d> approach_;  // worn goals: where the slide on begins
  double object_radius_ = 0;                   // the object's farthest point from its origin
  HoldState current_;
  Config final_config_;
  HoldState final_holding_;
  Eigen::Isometry3d final_pose_ = Eigen::Isometry3d::Identity();
  BodyId final_support_ = -1;
};

}  // namespace

ManipulationPlan planManipulation(const ManipulationProblem& problem,
                                  const ManipulationSettings& settings) {
  const auto t0 = Clock::now();
  ManipulationPlan plan;
  plan.seed = settings.seed;
  for (const ActorModel& actor : problem.actors) plan.mechanisms.push_back(actor.info);
  for (const ObjectModel& object : problem.objects) plan.objects.push_back(object.name);
  Random rng(settings.seed);
  SceneState state = SceneState::initial(problem);
  for (int t = 0; t < static_cast<int>(problem.tasks.size()); ++t) {
    const TaskGoal& goal = problem.tasks[t];
    if (goal.object < 0 || goal.object >= static_cast<int>(problem.objects.size()))
      throw std::invalid_argument("task '" + goal.text + "': no object");
    TaskPlanner planner(problem, t, state, settings, rng, plan.stats, t0);
    std::vector<Piece> pieces;
    const Status status = planner.plan(pieces);
    plan.stats.collision_checks += planner.collisionChecks();
    if (!status.ok()) {
      plan.status = Status::failure(
          status.code, "task " + std::to_string(t + 1) + " '" + goal.text + "': " + status.message);
      plan.segments.clear();
      plan.events.clear();
      break;
    }
    // Pieces -> segments, with whole-scene waypoints and grasp/release events.
    const ManipulationScene& scene = planner.scene();
    // Objects worn on an actor (resting on a site of its body) ride on their link.
    std::vector<std::pair<int, const SiteModel*>> worn;
    for (int o = 0; o < static_cast<int>(problem.objects.size()); ++o)
      for (const SiteModel& site : problem.sites)
        if (o != goal.object && site.actor >= 0 && site.name == state.support[o])
          worn.push_back({o, &site});
    auto waypoint = [&](const Config& q, const Eigen::Isometry3d& x) {
      PlanWaypoint w;
      w.mechanism_q = q;
      w.world_from_object = state.world_from_object;
      w.world_from_object[goal.object] = x;
      for (const auto& [o, site] : worn)
        w.world_from_object[o] = scene.linkPose(site->actor, q[site->actor], site->link) *
                                 site->parent_from_site;
      return w;
    };
    auto event = [&](PlanEvent::Kind kind, int a, const Config& q, const Eigen::Isometry3d& x,
                     const HoldState& h) {
      const SceneArm& arm = scene.arms()[a];
      PlanEvent e;
      e.kind = kind;
      e.segment = static_cast<int>(plan.segments.size()) - 1;
      e.object = goal.object;
      e.arm = {arm.mechanism, arm.arm, h[a].effector};
      e.grasp_id = h[a].grasp;
      e.effector_from_object =
          scene.linkPose(arm.mechanism, q[arm.mechanism], arm.effector_link).inverse() * x;
      plan.events.push_back(e);
    };
    HoldState now(scene.arms().size());
    for (std::size_t a = 0; a < now.size(); ++a)
      for (std::size_t h = 0; h < state.holders[goal.object].size(); ++h)
        if (scene.findArm(state.holders[goal.object][h].mechanism,
                          state.holders[goal.object][h].arm) == static_cast<int>(a))
          now[a] = {state.holder_grasps[goal.object][h],
                    state.holders[goal.object][h].effector_index, Eigen::VectorXd()};
    for (const Piece& piece : pieces) {
      if (piece.path.size() < 2) continue;
      PlanSegment segment;
      segment.kind = piece.kind;
      segment.task = t;
      for (int a : piece.moving)
        segment.moving_arms.push_back({scene.arms()[a].mechanism, scene.arms()[a].arm, -1});
      segment.assignment = piece.assignment;
      for (int o = 0; o < static_cast<int>(problem.objects.size()); ++o) {
        ObjectHold hold;
        hold.object = o;
        if (o == goal.object) {
          for (std::size_t a = 0; a < piece.holding.size(); ++a)
            if (piece.holding[a].grasp >= 0) {
              hold.holders.push_back(
                  {scene.arms()[a].mechanism, scene.arms()[a].arm, piece.holding[a].effector});
              hold.grasp_ids.push_back(piece.holding[a].grasp);
            }
          if (hold.holders.empty())
            hold.support = piece.after_goal || state.support[o].empty()
                               ? planner.finalSupportName()
                               : state.support[o];
        } else {
          hold.holders = state.holders[o];
          hold.grasp_ids = state.holder_grasps[o];
          hold.support = state.support[o];
        }
        hold.grasp_id = hold.grasp_ids.empty() ? -1 : hold.grasp_ids.front();
        segment.holds.push_back(hold);
      }
      for (std::size_t i = 0; i < piece.path.size(); ++i)
        segment.path.push_back(waypoint(piece.path[i], piece.object_pose[i]));
      for (int a : piece.release_before) {
        event(PlanEvent::Kind::kRelease, a, piece.path.front(), piece.object_pose.front(), now);
        now[a] = Attach{};
      }
      plan.segments.push_back(std::move(segment));
      for (int a : piece.grasp_after) {
        now[a] = {piece.assignment.grasp_id, piece.assignment.arms.front().effector_index,
                  Eigen::VectorXd()};
        event(PlanEvent::Kind::kGrasp, a, piece.path.back(), piece.object_pose.back(), now);
      }
      if (piece.kind == SegmentKind::kRegrasp || piece.kind == SegmentKind::kHandOver) {
        if (!piece.grasp_after.empty()) ++plan.stats.regrasps;
      }
    }
    // Carry the world over.
    state.mechanism_q = planner.finalConfig();
    state.world_from_object[goal.object] = planner.finalPose();
    state.holders[goal.object].clear();
    state.holder_grasps[goal.object].clear();
    for (std::size_t a = 0; a < planner.finalHolding().size(); ++a)
      if (planner.finalHolding()[a].grasp >= 0) {
        state.holders[goal.object].push_back(
            {scene.arms()[a].mechanism, scene.arms()[a].arm, planner.finalHolding()[a].effector});
        state.holder_grasps[goal.object].push_back(planner.finalHolding()[a].grasp);
      }
    state.support[goal.object] = planner.finalSupportName();
  }
  plan.stats.total_s = seconds(t0);
  return plan;
}

}  // namespace intent::planner
