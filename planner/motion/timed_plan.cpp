#include "planner/motion/timed_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/motion/fitts_law.hpp"
#include "planner/motion/minimum_jerk.hpp"
#include "planner/motion/trapezoid_profile.hpp"

namespace intent::planner {
namespace {

constexpr double kStill = 1e-9;           // a variable that changes less than this is still
constexpr double kMetricStepRad = 0.005;  // joint step of the hand-travel table
constexpr int kMaxStepsPerPiece = 400;    // cap on that table's steps per polyline piece
constexpr double kMovingHandM = 1e-4;     // an arm whose hand travels less is not reaching

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1 - t) * a.translation() + t * b.translation();
  out.linear() = Eigen::Quaterniond(a.linear())
                     .slerp(t, Eigen::Quaterniond(b.linear()))
                     .normalized()
                     .toRotationMatrix();
  return out;
}

bool sameArm(const ArmGrasp& a, int mechanism, int arm) {
  return a.mechanism == mechanism && a.arm == arm;
}

// First frame (1-based) at or after time t.
int frameAtOrAfter(double t, double fps) {
  return static_cast<int>(std::ceil(t * fps - 1e-9)) + 1;
}

}  // namespace

std::vector<MechanismKinematics> kinematicsOf(const ManipulationProblem& problem) {
  std::vector<MechanismKinematics> out;
  for (const ActorModel& actor : problem.actors) {
    MechanismKinematics k;
    k.tree = actor.human ? &actor.human->tree() : actor.robot_tree.get();
    k.world_from_base = actor.world_from_base;
    out.push_back(k);
  }
  return out;
}

std::vector<double> objectWidths(const ManipulationProblem& problem) {
  std::vector<double> out;
  for (const ObjectModel& object : problem.objects) {
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : object.mesh.vertices) box.extend(v);
    out.push_back(box.isEmpty() ? 0.0 : box.sizes().minCoeff());
  }
  return out;
}

TimedPlan::TimedPlan(const ManipulationPlan& plan, std::vector<MechanismKinematics> kinematics,
                     const TimingSettings& settings)
    : plan_(plan), kinematics_(std::move(kinematics)), stagger_s_(settings.stagger_s) {
  if (kinematics_.size() != plan_.mechanisms.size())
    throw std::invalid_argument("timePlan: " + std::to_string(kinematics_.size()) +
                                " kinematic trees for " + std::to_string(plan_.mechanisms.size()) +
                                " mechanisms");
  for (size_t m = 0; m < kinematics_.size(); ++m) {
    const KinematicTree* tree = kinematics_[m].tree;
    if (!tree)
      throw std::invalid_argument("timePlan: mechanism " + std::to_string(m) + " has no tree");
    std::vector<bool> finger(static_cast<size_t>(tree->dof()), false);
    for (const PlanArm& arm : plan_.mechanisms[m].arms) {
      if (arm.effector_link < 0 || arm.effector_link >= tree->linkCount())
        throw std::invalid_argument("timePlan: arm '" + arm.name + "' has no effector link");
      for (int v : arm.finger_variables) {
        if (v < 0 || v >= tree->dof())
          throw std::invalid_argument("timePlan: arm '" + arm.name + "' finger variable " +
                                      std::to_string(v) + " is out of range");
        finger[static_cast<size_t>(v)] = true;
      }
    }
    finger_variable_.push_back(std::move(finger));
  }
  for (size_t s = 0; s < plan_.segments.size(); ++s) {
    const PlanSegment& segment = plan_.segments[s];
    if (segment.path.size() < 2)
      throw std::invalid_argument("timePlan: segment " + std::to_string(s) +
                                  " has fewer than 2 waypoints");
    for (const PlanWaypoint& w : segment.path) {
      if (w.mechanism_q.size() != plan_.mechanisms.size() ||
          w.world_from_object.size() != plan_.objects.size())
        throw std::invalid_argument("timePlan: a waypoint of segment " + std::to_string(s) +
                                    " does not cover every mechanism and object");
      for (size_t m = 0; m < w.mechanism_q.size(); ++m)
        if (w.mechanism_q[m].size() != kinematics_[m].tree->dof())
          throw std::invalid_argument("timePlan: a waypoint of segment " + std::to_string(s) +
                                      " has the wrong number of joints for mechanism " +
                                      plan_.mechanisms[m].name);
    }
  }

  double clock = 0;
  timing_.resize(plan_.segments.size());
  for (size_t s = 0; s < plan_.segments.size(); ++s) {
    SegmentTiming& timing = timing_[s];
    timing.start_s = clock;
    timeSegment(static_cast<int>(s), settings, timing);
    const double duration = timing.pre_s + timing.move_s + timing.post_s;
    TimedSegment timed;
    timed.segment = static_cast<int>(s);
    timed.start_s = clock;
    timed.duration_s = duration;
    timed.motion_start_s = clock + timing.pre_s;
    timed.motion_duration_s = timing.move_s;
    timed_segments_.push_back(timed);
    clock += duration;
  }
  duration_s_ = clock;
}

Eigen::Isometry3d TimedPlan::effectorPose(int mechanism, int arm, const Eigen::VectorXd& q) const {
  const MechanismKinematics& k = kinematics_[static_cast<size_t>(mechanism)];
  return k.tree->linkPose(
      q,
      plan_.mechanisms[static_cast<size_t>(mechanism)].arms[static_cast<size_t>(arm)].effector_link,
      k.world_from_base);
}

void TimedPlan::timeSegment(int index, const TimingSettings& settings,
                            SegmentTiming& timing) const {
  const PlanSegment& segment = plan_.segments[static_cast<size_t>(index)];
  const std::vector<PlanWaypoint>& path = segment.path;
  const int pieces = static_cast<int>(path.size()) - 1;
  const size_t mechanisms = plan_.mechanisms.size();

  // Which mechanisms move their non-finger variables; which arms' fingers change.
  std::vector<bool> moves(mechanisms, false);
  for (size_t m = 0; m < mechanisms; ++m)
    for (int p = 0; p < pieces && !moves[m]; ++p) {
      const Eigen::VectorXd dq = path[static_cast<size_t>(p) + 1].mechanism_q[m] -
                                 path[static_cast<size_t>(p)].mechanism_q[m];
      for (Eigen::Index v = 0; v < dq.size(); ++v)
        if (!finger_variable_[m][static_cast<size_t>(v)] && std::abs(dq[v]) > kStill)
          moves[m] = true;
    }
  bool robot_moves = false;
  for (size_t m = 0; m < mechanisms; ++m)
    if (moves[m] && plan_.mechanisms[m].kind == MechanismKind::kRobot) robot_moves = true;

  // Pieces in which only fingers move (fingers on the path, SegmentTiming::fingers_on_path).
  std::vector<char> finger_only(static_cast<size_t>(std::max(pieces, 0)), 0);
  for (int p = 0; p < pieces; ++p) {
    const PlanWaypoint& w0 = path[static_cast<size_t>(p)];
    const PlanWaypoint& w1 = path[static_cast<size_t>(p) + 1];
    bool fingers = false, other = false;
    for (size_t m = 0; m < mechanisms; ++m) {
      const Eigen::VectorXd dq = w1.mechanism_q[m] - w0.mechanism_q[m];
      for (Eigen::Index v = 0; v < dq.size(); ++v)
        if (std::abs(dq[v]) > kStill)
          (finger_variable_[m][static_cast<size_t>(v)] ? fingers : other) = true;
    }
    for (size_t o = 0; o < w0.world_from_object.size() && !other; ++o)
      other = !w0.world_from_object[o].isApprox(w1.world_from_object[o], 1e-12);
    finger_only[static_cast<size_t>(p)] = fingers && !other;
    timing.fingers_on_path = timing.fingers_on_path || (fingers && !other);
  }
  if (timing.fingers_on_path) {
    while (timing.lead < pieces && finger_only[static_cast<size_t>(timing.lead)]) ++timing.lead;
    while (timing.trail < pieces - timing.lead &&
           finger_only[static_cast<size_t>(pieces - 1 - timing.trail)])
      ++timing.trail;
  }
  // Whether variable v of mechanism m counts in piece p's metric and robot profile: the
  // non-finger ones, and the fingers of a finger-only piece between arm motions.
  auto counts = [&](size_t m, Eigen::Index v, int p) {
    return !finger_variable_[m][static_cast<size_t>(v)] ||
           (timing.fingers_on_path && finger_only[static_cast<size_t>(p)] && p >= timing.lead &&
            p < pieces - timing.trail);
  };

  // The hand-travel table along the polyline: per step, the travel of every human hand.
  std::vector<std::pair<int, int>> human_arms;  // (mechanism, arm)
  for (size_t m = 0; m < mechanisms; ++m)
    if (moves[m] && plan_.mechanisms[m].kind == MechanismKind::kHuman)
      for (size_t a = 0; a < plan_.mechanisms[m].arms.size(); ++a)
        human_arms.emplace_back(static_cast<int>(m), static_cast<int>(a));
  std::vector<double> hand_travel(human_arms.size(), 0.0);
  std::vector<std::vector<double>> step_hand;  // per table step, per human arm
  std::vector<double> step_joint;              // per table step, joint travel [rad]
  timing.table_u = {0.0};
  auto handPositions = [&](double u) {
    const PlanWaypoint w = onPolyline(index, u);
    std::vector<Eigen::Vector3d> out;
    for (const auto& [m, a] : human_arms)
      out.push_back(effectorPose(m, a, w.mechanism_q[static_cast<size_t>(m)]).translation());
    return out;
  };
  std::vector<Eigen::Vector3d> previous = handPositions(0.0);
  for (int p = 0; p < pieces; ++p) {
    double joint_span = 0;  // largest non-finger change over the piece
    for (size_t m = 0; m < mechanisms; ++m) {
      const Eigen::VectorXd dq = path[static_cast<size_t>(p) + 1].mechanism_q[m] -
                                 path[static_cast<size_t>(p)].mechanism_q[m];
      for (Eigen::Index v = 0; v < dq.size(); ++v)
        if (!finger_variable_[m][static_cast<size_t>(v)])
          joint_span = std::max(joint_span, std::abs(dq[v]));
    }
    const int steps =
        std::clamp(static_cast<int>(std::ceil(joint_span / kMetricStepRad)), 1, kMaxStepsPerPiece);
    for (int k = 1; k <= steps; ++k) {
      const double u = p + static_cast<double>(k) / steps;
      const std::vector<Eigen::Vector3d> now = handPositions(u);
      std::vector<double> travel(human_arms.size());
      for (size_t a = 0; a < human_arms.size(); ++a) {
        travel[a] = (now[a] - previous[a]).norm();
        hand_travel[a] += travel[a];
      }
      double joint = 0;
      for (size_t m = 0; m < mechanisms; ++m) {
        const Eigen::VectorXd dq = (path[static_cast<size_t>(p) + 1].mechanism_q[m] -
                                    path[static_cast<size_t>(p)].mechanism_q[m]) /
                                   steps;
        for (Eigen::Index v = 0; v < dq.size(); ++v)
          if (counts(m, v, p)) joint += dq[v] * dq[v];
      }
      step_hand.push_back(std::move(travel));
      step_joint.push_back(std::sqrt(joint));
      timing.table_u.push_back(u);
      previous = now;
    }
  }

  // The human movement time: Fitts' law on each reaching hand's travel and the target's width.
  double human_s = 0;
  std::vector<bool> reaching(human_arms.size(), false);
  int target_object = -1;
  for (const ObjectHold& hold : segment.holds)
    if (!hold.holders.empty()) target_object = hold.object;
  for (const PlanEvent& event : plan_.events)
    if (event.segment == index && event.kind == PlanEvent::Kind::kGrasp && target_object < 0)
      target_object = event.object;
  double width = settings.default_target_width_m;
  if (target_object >= 0 && static_cast<size_t>(target_object) < settings.object_width_m.size() &&
      settings.object_width_m[static_cast<size_t>(target_object)] > 0)
    width = settings.object_width_m[static_cast<size_t>(target_object)];
  for (size_t a = 0; a < human_arms.size(); ++a) {
    if (hand_travel[a] < kMovingHandM) continue;
    // Only the arms the segment moves reach: a still arm's hand carried along by the swivel
    // is not timed (its travel would skew the moving hand's bell).
    bool moving_arm = false;
    for (const ArmGrasp& arm : segment.moving_arms)
      moving_arm |= arm.mechanism == human_arms[a].first && arm.arm == human_arms[a].second;
    if (!moving_arm && !segment.moving_arms.empty()) continue;
    reaching[a] = true;
    human_s = std::max(human_s, fittsMovementTime(hand_travel[a], width, settings.fitts_intercept_s,
                                                  settings.fitts_slope_s_per_bit));
  }
  bool human_moves = false;
  for (size_t m = 0; m < mechanisms; ++m)
    if (moves[m] && plan_.mechanisms[m].kind == MechanismKind::kHuman) human_moves = true;
  if (human_moves) human_s = std::max(human_s, settings.min_human_duration_s);

  // The progress metric: reaching hands' travel plus a little joint travel.
  timing.table_metric.assign(timing.table_u.size(), 0.0);
  for (size_t k = 0; k < step_joint.size(); ++k) {
    double increment = settings.joint_metric_m_per_rad * step_joint[k];
    for (size_t a = 0; a < human_arms.size(); ++a)
      if (reaching[a]) increment += step_hand[k][a];
    timing.table_metric[k + 1] = timing.table_metric[k] + increment;
  }

  if (robot_moves) {
    // Time-optimal rest-to-rest trapezoids per piece under every moving variable's limits.
    timing.trapezoids = true;
    double clock = 0;
    for (int p = 0; p < pieces; ++p) {
      std::vector<double> dq, vmax, amax;
      for (size_t m = 0; m < mechanisms; ++m) {
        const KinematicTree& tree = *kinematics_[m].tree;
        const Eigen::VectorXd d = path[static_cast<size_t>(p) + 1].mechanism_q[m] -
                                  path[static_cast<size_t>(p)].mechanism_q[m];
        const bool phase = timing.fingers_on_path && (p < timing.lead || p >= pieces - timing.trail);
        for (Eigen::Index v = 0; v < d.size(); ++v) {
          if (phase || !counts(m, v, p)) continue;  // lead and trail pieces: pre_s, post_s
          dq.push_back(d[v]);
          vmax.push_back(tree.velocityLimits()[v]);
          amax.push_back(tree.accelerationLimits()[v]);
        }
      }
      const TrapezoidProfile profile = TrapezoidProfile::fastest(
          Eigen::Map<Eigen::VectorXd>(dq.data(), static_cast<Eigen::Index>(dq.size())),
          Eigen::Map<Eigen::VectorXd>(vmax.data(), static_cast<Eigen::Index>(vmax.size())),
          Eigen::Map<Eigen::VectorXd>(amax.data(), static_cast<Eigen::Index>(amax.size())));
      timing.piece_start_s.push_back(clock);
      timing.piece_duration_s.push_back(profile.duration_s);
      timing.piece_rate.push_back(profile.max_rate);
      timing.piece_rate_change.push_back(profile.max_rate_change);
      timing.piece_accelerate_s.push_back(profile.accelerate_s);
      clock += profile.duration_s;
    }
    timing.move_s = std::max(clock, human_s);
    timing.time_scale = clock > 0 ? timing.move_s / clock : 1.0;
  } else {
    timing.move_s = timing.table_metric.back() > 0 ? human_s : 0.0;
  }

  // Fingers on the path: the leading finger pieces take pre_s (at least finger_open_s), the
  // trailing ones post_s (at least finger_close_s), a gripper no faster than its limits.
  if (timing.fingers_on_path) {
    auto phase_s = [&](int first, int count, double at_least) {
      double fastest = 0;
      for (size_t m = 0; m < mechanisms; ++m) {
        const KinematicTree& tree = *kinematics_[m].tree;
        for (const PlanArm& arm : plan_.mechanisms[m].arms)
          for (int v : arm.finger_variables) {
            const double d = std::abs(path[static_cast<size_t>(first + count)].mechanism_q[m][v] -
                                      path[static_cast<size_t>(first)].mechanism_q[m][v]);
            if (d <= kStill) continue;
            if (plan_.mechanisms[m].kind == MechanismKind::kRobot)
              fastest = std::max(fastest, minimumJerkDuration(d, tree.velocityLimits()[v],
                                                              tree.accelerationLimits()[v]));
          }
      }
      return std::max(at_least, fastest);
    };
    if (timing.lead > 0) timing.pre_s = phase_s(0, timing.lead, settings.finger_open_s);
    if (timing.trail > 0)
      timing.post_s = phase_s(pieces - timing.trail, timing.trail, settings.finger_close_s);
  }
  // Fingers: close after arriving (grasp at this segment's end), open before leaving (release
  // at the previous segment's end), else change during the first part of the move.
  for (size_t m = 0; m < mechanisms && !timing.fingers_on_path; ++m) {
    const KinematicTree& tree = *kinematics_[m].tree;
    for (size_t a = 0; a < plan_.mechanisms[m].arms.size(); ++a) {
      const PlanArm& arm = plan_.mechanisms[m].arms[a];
      double fastest = 0;  // a gripper's own limits bound how fast it may close
      bool changes = false;
      for (int v : arm.finger_variables) {
        const double d = std::abs(path.back().mechanism_q[m][v] - path.front().mechanism_q[m][v]);
        if (d <= kStill) continue;
        changes = true;
        if (plan_.mechanisms[m].kind != MechanismKind::kRobot) continue;  // people: settings' time
        fastest = std::max(fastest, minimumJerkDuration(d, tree.velocityLimits()[v],
                                                        tree.accelerationLimits()[v]));
      }
      if (!changes) continue;
      bool grasps_at_end = false, released_before = false;
      for (const PlanEvent& event : plan_.events) {
        if (!sameArm(event.arm, static_cast<int>(m), static_cast<int>(a))) continue;
        if (event.segment == index && event.kind == PlanEvent::Kind::kGrasp) grasps_at_end = true;
        if (event.segment == index - 1 && event.kind == PlanEvent::Kind::kRelease)
          released_before = true;
      }
      FingerSchedule schedule{static_cast<int>(m), static_cast<int>(a), 0, 0};
      if (grasps_at_end) {
        schedule.duration_s = std::max(settings.finger_close_s, fastest);
        timing.post_s = std::max(timing.post_s, schedule.duration_s);
        schedule.start_s = -1;  // placed after the move once pre_s and move_s are known
      } else if (released_before) {
        schedule.duration_s = std::max(settings.finger_open_s, fastest);
        timing.pre_s = std::max(timing.pre_s, schedule.duration_s);
      } else {
        const double during = timing.move_s > 0 ? std::min(settings.finger_open_s, timing.move_s)
                                                : settings.finger_open_s;
        schedule.duration_s = std::max(during, fastest);
        schedule.start_s = -2;  // at the start of the move
        if (schedule.duration_s > timing.move_s)
          timing.post_s = std::max(timing.post_s, schedule.duration_s - timing.move_s);
      }
      timing.fingers.push_back(schedule);
    }
  }
  for (FingerSchedule& schedule : timing.fingers) {
    if (schedule.start_s == -1) schedule.start_s = timing.pre_s + timing.move_s;
    if (schedule.start_s == -2) schedule.start_s = timing.pre_s;
  }

  // Held objects follow their first holder's effector with the grasp of the segment's start.
  for (const ObjectHold& hold : segment.holds) {
    if (hold.holders.empty() || hold.object < 0) continue;
    const ArmGrasp& holder = hold.holders.front();
    HeldObject held;
    held.object = hold.object;
    held.mechanism = holder.mechanism;
    held.arm = holder.arm;
    const PlanWaypoint& first = path.front();
    held.effector_from_object =
        effectorPose(holder.mechanism, holder.arm,
                     first.mechanism_q[static_cast<size_t>(holder.mechanism)])
            .inverse() *
        first.world_from_object[static_cast<size_t>(hold.object)];
    timing.held.push_back(held);
  }
  if (settings.stagger_s > 0 && !timing.trapezoids)
    for (size_t m = 0; m < mechanisms; ++m)
      if (moves[m] && plan_.mechanisms[m].kind == MechanismKind::kHuman)
        timing.staggered_mechanisms.push_back(static_cast<int>(m));
}

double TimedPlan::progressAt(const SegmentTiming& timing, int segment, double move_t) const {
  const double pieces =
      static_cast<double>(plan_.segments[static_cast<size_t>(segment)].path.size() - 1);
  if (timing.move_s <= 0) return move_t > 0 ? pieces : 0.0;
  if (move_t <= 0) return 0.0;
  if (move_t >= timing.move_s) return pieces;
  if (timing.trapezoids) {
    const double t = move_t / timing.time_scale;
    size_t p = static_cast<size_t>(
        std::upper_bound(timing.piece_start_s.begin(), timing.piece_start_s.end(), t) -
        timing.piece_start_s.begin());
    p = p == 0 ? 0 : p - 1;
    TrapezoidProfile profile;
    profile.max_rate = timing.piece_rate[p];
    profile.max_rate_change = timing.piece_rate_change[p];
    profile.accelerate_s = timing.piece_accelerate_s[p];
    profile.duration_s = timing.piece_duration_s[p];
    return static_cast<double>(p) + profile.progress(t - timing.piece_start_s[p]);
  }
  // Minimum jerk in the metric, mapped back to the polyline parameter through the table.
  const double metric = timing.table_metric.back() * minimumJerk(move_t / timing.move_s);
  const auto it = std::lower_bound(timing.table_metric.begin(), timing.table_metric.end(), metric);
  if (it == timing.table_metric.begin()) return 0.0;
  if (it == timing.table_metric.end()) return pieces;
  const size_t k = static_cast<size_t>(it - timing.table_metric.begin());
  const double m0 = timing.table_metric[k - 1], m1 = timing.table_metric[k];
  const double f = m1 > m0 ? (metric - m0) / (m1 - m0) : 1.0;
  return timing.table_u[k - 1] + f * (timing.table_u[k] - timing.table_u[k - 1]);
}

PlanWaypoint TimedPlan::onPolyline(int segment, double u) const {
  const std::vector<PlanWaypoint>& path = plan_.segments[static_cast<size_t>(segment)].path;
  const double last = static_cast<double>(path.size() - 1);
  u = std::clamp(u, 0.0, last);
  size_t p = static_cast<size_t>(std::floor(u));
  if (p >= path.size() - 1) p = path.size() - 2;
  const double f = u - static_cast<double>(p);
  PlanWaypoint out;
  for (size_t m = 0; m < path[p].mechanism_q.size(); ++m)
    out.mechanism_q.push_back(
        KinematicTree::interpolate(path[p].mechanism_q[m], path[p + 1].mechanism_q[m], f));
  for (size_t o = 0; o < path[p].world_from_object.size(); ++o)
    out.world_from_object.push_back(
        interpolatePose(path[p].world_from_object[o], path[p + 1].world_from_object[o], f));
  return out;
}

PlanWaypoint TimedPlan::at(double t) const {
  if (plan_.segments.empty()) return {};
  t = std::clamp(t, 0.0, duration_s_);
  size_t s = 0;
  while (s + 1 < timing_.size() && t >= timing_[s + 1].start_s) ++s;
  const SegmentTiming& timing = timing_[s];
  const std::vector<PlanWaypoint>& path = plan_.segments[s].path;
  const double local = t - timing.start_s;
  const double move_t = local - timing.pre_s;
  PlanWaypoint out;
  if (timing.fingers_on_path) {
    // Fingers on the path: lead pieces in pre_s, the move, trail pieces in post_s; every
    // variable (fingers too) on the polyline.
    const int pieces = static_cast<int>(path.size()) - 1;
    double u;
    if (local < timing.pre_s)
      u = timing.lead * minimumJerk(local / timing.pre_s);
    else if (move_t < timing.move_s)
      u = std::clamp(progressAt(timing, static_cast<int>(s), move_t),
                     static_cast<double>(timing.lead),
                     static_cast<double>(pieces - timing.trail));
    else if (timing.post_s > 0)
      u = (pieces - timing.trail) +
          timing.trail * minimumJerk((move_t - timing.move_s) / timing.post_s);
    else
      u = pieces;
    out = onPolyline(static_cast<int>(s), u);
  } else {
    out = onPolyline(static_cast<int>(s), progressAt(timing, static_cast<int>(s), move_t));
    // Fingers: every arm's fingers hold the path's first value until their schedule starts, so
    // the hand arrives as it left; scheduled ones change on a minimum-jerk clock of their own.
    for (size_t m = 0; m < out.mechanism_q.size(); ++m)
      for (size_t a = 0; a < plan_.mechanisms[m].arms.size(); ++a) {
        double f = 0;
        for (const FingerSchedule& schedule : timing.fingers)
          if (schedule.mechanism == static_cast<int>(m) && schedule.arm == static_cast<int>(a))
            f = schedule.duration_s > 0
                    ? minimumJerk((local - schedule.start_s) / schedule.duration_s)
                    : (local >= schedule.start_s ? 1.0 : 0.0);
        for (int v : plan_.mechanisms[m].arms[a].finger_variables)
          out.mechanism_q[m][v] =
              (1 - f) * path.front().mechanism_q[m][v] + f * path.back().mechanism_q[m][v];
      }
  }

  // Staggered joints (Hollerbach & Atkeson): joint j of an arm runs late by j/(n-1) stagger.
  if (!timing.staggered_mechanisms.empty() && timing.move_s > 0) {
    const double stagger = std::min(stagger_s_, 0.5 * timing.move_s);
    for (int m : timing.staggered_mechanisms)
      for (const PlanArm& arm : plan_.mechanisms[static_cast<size_t>(m)].arms) {
        const size_t n = arm.arm_variables.size();
        for (size_t j = 0; j < n; ++j) {
          const double offset =
              n > 1 ? stagger * static_cast<double>(j) / static_cast<double>(n - 1) : 0.0;
          // Each joint covers the whole path in move_s - stagger, starting `offset` late.
          const double own_t = (move_t - offset) * timing.move_s / (timing.move_s - stagger);
          const PlanWaypoint own =
              onPolyline(static_cast<int>(s), progressAt(timing, static_cast<int>(s), own_t));
          const int v = arm.arm_variables[j];
          out.mechanism_q[static_cast<size_t>(m)][v] = own.mechanism_q[static_cast<size_t>(m)][v];
        }
      }
  }

  // Held objects ride on their holder's effector.
  for (const HeldObject& held : timing.held)
    out.world_from_object[static_cast<size_t>(held.object)] =
        effectorPose(held.mechanism, held.arm,
                     out.mechanism_q[static_cast<size_t>(held.mechanism)]) *
        held.effector_from_object;
  return out;
}

std::vector<TimedEvent> TimedPlan::events(double fps) const {
  std::vector<TimedEvent> out;
  for (const PlanEvent& event : plan_.events) {
    if (event.segment < 0 || static_cast<size_t>(event.segment) >= timed_segments_.size()) continue;
    const TimedSegment& segment = timed_segments_[static_cast<size_t>(event.segment)];
    TimedEvent timed;
    timed.event = event;
    timed.time_s = segment.start_s + segment.duration_s;
    timed.frame = frameAtOrAfter(timed.time_s, fps);
    out.push_back(timed);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TimedEvent& a, const TimedEvent& b) { return a.time_s < b.time_s; });
  return out;
}

Motion TimedPlan::sample(double fps) const {
  if (!(fps > 0)) throw std::invalid_argument("timePlan: fps must be > 0");
  Motion motion;
  motion.fps = fps;
  motion.duration_s = duration_s_;
  motion.segments = timed_segments_;
  motion.events = events(fps);
  const int frames = frameAtOrAfter(duration_s_, fps);
  for (int i = 0; i < frames; ++i) {
    const double t = i / fps;
    motion.times_s.push_back(t);
    motion.samples.push_back(at(t));
  }
  return motion;
}

Motion timePlan(const ManipulationPlan& plan, const std::vector<MechanismKinematics>& kinematics,
                const TimingSettings& settings) {
  return TimedPlan(plan, kinematics, settings).sample(settings.fps);
}

Motion timePlan(const ManipulationPlan& plan, const ManipulationProblem& problem,
                TimingSettings settings) {
  const std::vector<double> widths = objectWidths(problem);
  settings.object_width_m.resize(std::max(settings.object_width_m.size(), widths.size()), 0.0);
  for (size_t o = 0; o < widths.size(); ++o)
    if (settings.object_width_m[o] <= 0) settings.object_width_m[o] = widths[o];
  return timePlan(plan, kinematicsOf(problem), settings);
}

}  // namespace intent::planner
