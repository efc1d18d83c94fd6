// The TIMED motion of the shipped task that plans end to end (place_glasses), re-checked
// (issue 11 "Tests that must exist"):
//  - the independent plan validator (tests/validation) accepts the timed motion itself: the
//    plan with every segment's path replaced by the timed plan sampled densely on the shot's
//    clock - collisions, holds, the held object fixed to its grasp (0.5 mm), joint limits,
//    continuity, the task's end state;
//  - every human reach (a segment in which only human arms move): the moving hand's speed
//    profile is the minimum-jerk bell, peak/mean = 1.875 +- 0.15 with the peak at 0.5 +- 0.1
//    of the move;
//  - segments join at rest: every joint's velocity is ~0 at each segment boundary.

#include <gtest/gtest.h>

#include <algorithm>

#include "app/plan_command.hpp"
#include "app/shot_motion.hpp"
#include "planner/motion/timed_plan.hpp"
#include "tests/validation/plan_validator.hpp"

namespace intent::app {
namespace {

const std::string kTask = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/place_glasses.yaml";

const PlannedShot& placeGlasses() {
  static const PlannedShot planned = planShot(kTask, 1, 60.0);
  return planned;
}

// The plan whose segments follow the timed motion: each path is at(t) every 1/rate s from the
// segment's start to its end (both included), so the validator checks what is animated.
planner::ManipulationPlan timedAsPlan(const planner::ManipulationPlan& plan,
                                      const planner::TimedPlan& timed, double rate) {
  planner::ManipulationPlan out = plan;
  for (size_t s = 0; s < out.segments.size(); ++s) {
    const planner::TimedSegment& seg = timed.segments()[s];
    const int steps = std::max(1, static_cast<int>(std::ceil(seg.duration_s * rate)));
    std::vector<planner::PlanWaypoint> path;
    for (int i = 0; i <= steps; ++i)
      path.push_back(timed.at(seg.start_s + seg.duration_s * i / steps));
    out.segments[s].path = std::move(path);
  }
  return out;
}

TEST(TimedMotion, ValidatorAcceptsTheTimedMotion) {
  const PlannedShot& planned = placeGlasses();
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const planner::TimedPlan timed(planned.plan, planner::kinematicsOf(planned.problem),
                                 timingSettingsFor(planned.loaded.shot, planned.problem));
  const validation::PlanValidator validator(planned.problem);
  // 240 samples/s: 10 per frame at 24 fps; the validator resamples further to 1 mm steps.
  const planner::ManipulationPlan as_plan = timedAsPlan(planned.plan, timed, 240.0);
  const validation::ValidationReport report = validator.validate(as_plan);
  std::printf("timed motion: %.3f s, %ld samples validated, %ld collision queries, held-object "
              "drift %.3g m\n",
              timed.duration(), report.samples, report.collision_queries, report.max_drift_m);
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_LT(report.max_drift_m, 1e-3);  // the holding hand stays on its grasp within 1 mm
  // The check can fail: the timed carry with the object lowered 5 cm mid-segment (into the
  // hand, off its grasp) is rejected.
  planner::ManipulationPlan broken = as_plan;
  for (planner::PlanSegment& seg : broken.segments)
    if (seg.kind == planner::SegmentKind::kTransfer) {
      seg.path[seg.path.size() / 2].world_from_object[0].translation().z() -= 0.05;
      break;
    }
  EXPECT_FALSE(validator.validate(broken).ok());
}

TEST(TimedMotion, HumanReachesHaveTheMinimumJerkSpeedProfile) {
  const PlannedShot& planned = placeGlasses();
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const planner::TimedPlan timed(planned.plan, planner::kinematicsOf(planned.problem),
                                 timingSettingsFor(planned.loaded.shot, planned.problem));
  int reaches = 0;
  for (size_t s = 0; s < planned.plan.segments.size(); ++s) {
    const planner::PlanSegment& segment = planned.plan.segments[s];
    bool human_only = !segment.moving_arms.empty();
    for (const planner::ArmGrasp& a : segment.moving_arms)
      human_only &= planned.problem.actors[static_cast<size_t>(a.mechanism)].human != nullptr;
    if (!human_only) continue;
    const planner::TimedSegment& seg = timed.segments()[s];
    for (const planner::ArmGrasp& a : segment.moving_arms) {
      const planner::ActorModel& actor = planned.problem.actors[static_cast<size_t>(a.mechanism)];
      const int link = actor.info.arms[static_cast<size_t>(a.arm)].effector_link;
      const auto hand = [&](double t) -> Eigen::Vector3d {
        return (actor.world_from_base *
                actor.human->tree().linkPose(
                    timed.at(t).mechanism_q[static_cast<size_t>(a.mechanism)], link))
            .translation();
      };
      // Speed on 1000 intervals of the move phase (fingers still).
      const int n = 1000;
      const double dt = seg.motion_duration_s / n;
      double peak = 0, sum = 0, peak_at = 0, travel = 0;
      for (int i = 0; i < n; ++i) {
        const double t = seg.motion_start_s + i * dt;
        const double d = (hand(t + dt) - hand(t)).norm();
        const double v = d / dt;
        travel += d;
        sum += v;
        if (v > peak) {
          peak = v;
          peak_at = (i + 0.5) / n;
        }
      }
      if (travel < 0.02) continue;  // an arm that barely moves its hand (a wrist turn)
      const double ratio = peak / (sum / n);
      std::printf("segment %zu (%s) arm %d: %.3f m in %.3f s, peak/mean %.3f, peak at %.3f\n", s,
                  planner::toString(segment.kind), a.arm, travel, seg.motion_duration_s, ratio,
                  peak_at);
      EXPECT_NEAR(ratio, 1.875, 0.15) << "segment " << s;
      EXPECT_NEAR(peak_at, 0.5, 0.1) << "segment " << s;
      ++reaches;
    }
  }
  EXPECT_GE(reaches, 2);  // at least the reach to the glasses and the carry
}

TEST(TimedMotion, SegmentsJoinAtRest) {
  const PlannedShot& planned = placeGlasses();
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const planner::TimedPlan timed(planned.plan, planner::kinematicsOf(planned.problem),
                                 timingSettingsFor(planned.loaded.shot, planned.problem));
  // Central differences over 1 ms around each boundary: a joint moving at rest-to-rest
  // minimum jerk near its end has speed ~ 30 x travel / T^3 x h^2, far below 1e-3 rad/s.
  const double h = 1e-3;
  double worst = 0;
  for (const planner::TimedSegment& seg : timed.segments()) {
    const double t = seg.start_s;
    if (t < h) continue;
    const planner::PlanWaypoint a = timed.at(t - h), b = timed.at(t + h), c = timed.at(t);
    for (size_t m = 0; m < c.mechanism_q.size(); ++m) {
      worst = std::max(worst, ((b.mechanism_q[m] - a.mechanism_q[m]) / (2 * h)).cwiseAbs().maxCoeff());
      // Positions are continuous across the boundary.
      EXPECT_LT((timed.at(t - 1e-9).mechanism_q[m] - timed.at(t + 1e-9).mechanism_q[m])
                    .cwiseAbs()
                    .maxCoeff(),
                1e-6);
    }
  }
  std::printf("largest joint speed at a segment boundary: %.3g rad/s\n", worst);
  EXPECT_LT(worst, 0.05);
}

// The robot's timed motion in a real plan (give_mug: the robot takes the mug from the human's
// hand): every robot joint within its URDF velocity and acceleration limits to 1% over the
// whole shot (central differences at 1 ms), the limits actually used (a time-optimal profile
// touches one), and the timed motion accepted by the independent validator - the mug held at
// every instant, the robot alone holding it at the end.
TEST(TimedMotion, RobotInAHandOverStaysWithinItsLimits) {
  const std::string task = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/give_mug.yaml";
  const PlannedShot planned = planShot(task, 1, 60.0);
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const std::vector<planner::MechanismKinematics> kinematics =
      planner::kinematicsOf(planned.problem);
  const planner::TimedPlan timed(planned.plan, kinematics,
                                 timingSettingsFor(planned.loaded.shot, planned.problem));
  int robot = -1;
  for (size_t m = 0; m < planned.plan.mechanisms.size(); ++m)
    if (planned.plan.mechanisms[m].name == "robot") robot = static_cast<int>(m);
  ASSERT_GE(robot, 0);
  const planner::KinematicTree& tree = *kinematics[static_cast<size_t>(robot)].tree;
  const Eigen::VectorXd v = tree.velocityLimits(), a = tree.accelerationLimits();
  const double h = 1e-3;
  double worst_v = 0, worst_a = 0;
  for (double t = h; t + h <= timed.duration(); t += h) {
    const Eigen::VectorXd q0 = timed.at(t - h).mechanism_q[static_cast<size_t>(robot)];
    const Eigen::VectorXd q1 = timed.at(t).mechanism_q[static_cast<size_t>(robot)];
    const Eigen::VectorXd q2 = timed.at(t + h).mechanism_q[static_cast<size_t>(robot)];
    worst_v = std::max(worst_v, ((q2 - q0) / (2 * h)).cwiseQuotient(v).cwiseAbs().maxCoeff());
    worst_a =
        std::max(worst_a, ((q2 - 2 * q1 + q0) / (h * h)).cwiseQuotient(a).cwiseAbs().maxCoeff());
  }
  std::printf("give_mug robot: peak velocity %.3f, peak acceleration %.3f of the limits\n",
              worst_v, worst_a);
  EXPECT_LE(worst_v, 1.01);
  EXPECT_LE(worst_a, 1.01);
  EXPECT_GT(std::max(worst_v, worst_a), 0.99);
  const validation::PlanValidator validator(planned.problem);
  const validation::ValidationReport report =
      validator.validate(timedAsPlan(planned.plan, timed, 240.0));
  EXPECT_TRUE(report.ok()) << report.summary();
  EXPECT_LT(report.max_drift_m, 1e-3);
}

}  // namespace
}  // namespace intent::app
