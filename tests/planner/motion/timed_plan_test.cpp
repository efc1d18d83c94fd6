#include "planner/motion/timed_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/motion/fitts_law.hpp"
#include "tests/planner/motion/synthetic_plan.hpp"

namespace intent::planner {
namespace {

using testing::SyntheticScene;

class TimedPlanTest : public ::testing::Test {
 protected:
  SyntheticScene scene;
  TimingSettings settings;
  Eigen::Vector3d rightHandAt(const TimedPlan& timed, double t) const {
    return scene.rightHand(timed.at(t).mechanism_q[0]).translation();
  }
};

// Frame f is at t = (f - 1) / fps and the last frame shows the end.
TEST_F(TimedPlanTest, SamplesAtTheFrameRate) {
  settings.fps = 30;
  const Motion motion = timePlan(scene.plan, scene.kinematics(), settings);
  ASSERT_GT(motion.frameCount(), 10);
  for (int f = 1; f <= motion.frameCount(); ++f)
    EXPECT_DOUBLE_EQ(motion.times_s[static_cast<size_t>(f - 1)], (f - 1) / 30.0);
  EXPECT_GE(motion.times_s.back(), motion.duration_s);
  EXPECT_LT(motion.times_s.back() - motion.duration_s, 1 / 30.0);
  ASSERT_EQ(motion.segments.size(), scene.plan.segments.size());
  EXPECT_NEAR(motion.segments.back().start_s + motion.segments.back().duration_s, motion.duration_s,
              1e-12);
}

// Human reaches and carries: the hand's speed (forward kinematics of the timed joints, at
// 1 kHz) is the minimum-jerk bell: peak / mean = 1.875 +- 0.15, peak at 0.5 +- 0.1.
TEST_F(TimedPlanTest, HumanHandSpeedIsBellShaped) {
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  for (int s : {0, 1, 2}) {
    const TimedSegment& segment = timed.segments()[static_cast<size_t>(s)];
    const double T = segment.motion_duration_s, h = 1e-3;
    ASSERT_GT(T, 0.2);
    double peak = 0, peak_at = 0, sum = 0;
    int n = 0;
    for (double t = h; t < T; t += h, ++n) {
      const double speed = (rightHandAt(timed, segment.motion_start_s + t + 0.5 * h) -
                            rightHandAt(timed, segment.motion_start_s + t - 0.5 * h))
                               .norm() /
                           h;
      sum += speed;
      if (speed > peak) {
        peak = speed;
        peak_at = t / T;
      }
    }
    const double mean = sum / n;
    EXPECT_NEAR(peak / mean, 1.875, 0.15) << "segment " << s;
    EXPECT_NEAR(peak_at, 0.5, 0.1) << "segment " << s;
  }
}

// The move lasts a + b log2(D / W + 1), D = the hand's path length measured here by dense
// forward kinematics along the waypoint polyline.
TEST_F(TimedPlanTest, DurationFollowsFittsLaw) {
  settings.object_width_m = {0.03};
  settings.fitts_slope_s_per_bit = 0.15;
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  for (int s : {0, 1}) {
    const auto& path = scene.plan.segments[static_cast<size_t>(s)].path;
    double travel = 0;
    for (size_t p = 0; p + 1 < path.size(); ++p)
      for (int k = 0; k < 2000; ++k) {
        auto q = [&](double f) {
          return KinematicTree::interpolate(path[p].mechanism_q[0], path[p + 1].mechanism_q[0], f);
        };
        travel += (scene.rightHand(q((k + 1) / 2000.0)).translation() -
                   scene.rightHand(q(k / 2000.0)).translation())
                      .norm();
      }
    EXPECT_NEAR(timed.segments()[static_cast<size_t>(s)].motion_duration_s,
                0.05 + 0.15 * std::log2(travel / 0.03 + 1), 2e-3)
        << "segment " << s;
  }
}

// The robot never exceeds its joint velocity or acceleration limits by more than 1% (finite
// differences at 1 kHz), and each straight piece saturates one of them (time-optimal).
TEST_F(TimedPlanTest, RobotRespectsItsLimitsAndUsesThem) {
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  const TimedSegment& segment = timed.segments()[3];
  const Eigen::VectorXd v = scene.robot->velocityLimits(), a = scene.robot->accelerationLimits();
  const double h = 1e-3;
  double worst_v = 0, worst_a = 0;
  for (double t = segment.start_s; t <= segment.start_s + segment.duration_s; t += h) {
    const Eigen::VectorXd q0 = timed.at(t - h).mechanism_q[1], q1 = timed.at(t).mechanism_q[1],
                          q2 = timed.at(t + h).mechanism_q[1];
    worst_v = std::max(worst_v, ((q2 - q0) / (2 * h)).cwiseQuotient(v).cwiseAbs().maxCoeff());
    worst_a =
        std::max(worst_a, ((q2 - 2 * q1 + q0) / (h * h)).cwiseQuotient(a).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst_v, 1.01);
  EXPECT_LE(worst_a, 1.01);
  EXPECT_GT(std::max(worst_v, worst_a), 0.99);
}

// Segments join at rest: no jump at any boundary, zero velocity at grasp and release.
TEST_F(TimedPlanTest, SegmentsJoinWithoutJumps) {
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  const double h = 1e-4;
  for (const TimedSegment& segment : timed.segments()) {
    const double t = segment.start_s + segment.duration_s;
    const PlanWaypoint before = timed.at(t - h), at = timed.at(t), after = timed.at(t + h);
    for (size_t m = 0; m < 2; ++m) {
      EXPECT_LT((at.mechanism_q[m] - before.mechanism_q[m]).cwiseAbs().maxCoeff() / h, 1e-3);
      EXPECT_LT((after.mechanism_q[m] - at.mechanism_q[m]).cwiseAbs().maxCoeff() / h, 1e-3);
    }
    EXPECT_LT((after.world_from_object[0].translation() - before.world_from_object[0].translation())
                  .norm(),
              1e-6);
  }
  // No jump anywhere: the largest step between samples halves when the step in time halves
  // (a jump would keep it the same).
  auto largestStep = [&](double dt) {
    double largest = 0;
    for (double t = 0; t + dt <= timed.duration(); t += dt)
      for (size_t m = 0; m < 2; ++m)
        largest = std::max(
            largest,
            (timed.at(t + dt).mechanism_q[m] - timed.at(t).mechanism_q[m]).cwiseAbs().maxCoeff());
    return largest;
  };
  EXPECT_GT(largestStep(2e-3) / largestStep(1e-3), 1.8);
}

// While carried, the object stays on the hand at the planner's grasp (the event's
// effector_from_object) within 1 mm and 0.1 degree at every frame.
TEST_F(TimedPlanTest, CarriedObjectStaysInTheHand) {
  const Motion motion = timePlan(scene.plan, scene.kinematics(), settings);
  const TimedSegment& carry = motion.segments[1];
  const Eigen::Isometry3d hand_from_object = motion.events.front().event.effector_from_object;
  int frames = 0;
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double t = motion.times_s[static_cast<size_t>(f)];
    if (t < carry.start_s || t > carry.start_s + carry.duration_s) continue;
    const PlanWaypoint& w = motion.samples[static_cast<size_t>(f)];
    const Eigen::Isometry3d expected = scene.rightHand(w.mechanism_q[0]) * hand_from_object;
    EXPECT_LT((expected.translation() - w.world_from_object[0].translation()).norm(), 1e-3) << f;
    EXPECT_LT(
        Eigen::AngleAxisd(expected.linear().transpose() * w.world_from_object[0].linear()).angle(),
        0.1 * M_PI / 180)
        << f;
    ++frames;
  }
  EXPECT_GT(frames, 10);
}

// The hand arrives open and closes on the object afterwards; it opens again after the release
// before the arm moves away. Events fall at the segments' ends.
TEST_F(TimedPlanTest, FingersCloseAfterArrivalAndOpenBeforeLeaving) {
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  const int finger = scene.body->handVariables(ArmSide::kRight)[3];
  const auto& reach = timed.segments()[0];
  const double open = scene.plan.segments[0].path.front().mechanism_q[0][finger];
  const double closed = scene.plan.segments[0].path.back().mechanism_q[0][finger];
  const double arrive = reach.motion_start_s + reach.motion_duration_s;
  EXPECT_DOUBLE_EQ(timed.at(arrive).mechanism_q[0][finger], open);
  EXPECT_NEAR(reach.duration_s - reach.motion_duration_s, settings.finger_close_s, 1e-12);
  EXPECT_NEAR(timed.at(reach.start_s + reach.duration_s).mechanism_q[0][finger], closed, 1e-12);
  // The arm is still while the fingers close.
  for (int v : scene.body->armVariables(ArmSide::kRight))
    EXPECT_EQ(timed.at(arrive).mechanism_q[0][v], timed.at(arrive + 0.2).mechanism_q[0][v]);

  const auto& back = timed.segments()[2];
  EXPECT_NEAR(back.motion_start_s - back.start_s, settings.finger_open_s, 1e-12);
  EXPECT_NEAR(timed.at(back.motion_start_s).mechanism_q[0][finger], open, 1e-12);
  const int shoulder = scene.body->armVariables(ArmSide::kRight)[1];
  EXPECT_EQ(timed.at(back.start_s).mechanism_q[0][shoulder],
            timed.at(back.motion_start_s).mechanism_q[0][shoulder]);

  const auto events = timed.events(24);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event.kind, PlanEvent::Kind::kGrasp);
  EXPECT_DOUBLE_EQ(events[0].time_s, reach.start_s + reach.duration_s);
  EXPECT_EQ(events[0].frame, static_cast<int>(std::ceil(events[0].time_s * 24 - 1e-9)) + 1);
  EXPECT_GE((events[0].frame - 1) / 24.0, events[0].time_s - 1e-9);
}

// Fingers on the path (the manipulation planner's pre-grasps, docs/timing.md): a reach whose
// path first opens the hand where it is (fingers only), then moves the arm while the fingers
// take a travel shape, then closes them at the grasp (fingers only). The opening takes
// finger_open_s with the arm still, the closing finger_close_s after the arm arrives, and in
// between every finger follows the polyline - not a straight first -> last change (which would
// sweep closed fingers along the approach the planner validated open).
TEST_F(TimedPlanTest, FingersFollowTheirOwnWaypoints) {
  ManipulationPlan plan = scene.plan;
  PlanSegment& reach = plan.segments[0];
  const std::vector<int> fingers = scene.body->handVariables(ArmSide::kRight);
  const int finger = fingers[3];
  const PlanWaypoint first = reach.path.front(), last = reach.path.back();
  const double start_value = first.mechanism_q[0][finger];
  const double open_value = start_value - 0.4;  // the hand opens wider than it starts
  PlanWaypoint opened = first;
  for (int v : fingers) opened.mechanism_q[0][v] -= 0.4;
  PlanWaypoint arrived = last;  // the arm at the grasp, the fingers still open
  for (int v : fingers) arrived.mechanism_q[0][v] = opened.mechanism_q[0][v];
  std::vector<PlanWaypoint> path{first, opened};
  for (std::size_t i = 1; i + 1 < reach.path.size(); ++i) {
    PlanWaypoint w = reach.path[i];
    for (int v : fingers) w.mechanism_q[0][v] = opened.mechanism_q[0][v];
    path.push_back(w);
  }
  path.push_back(arrived);
  path.push_back(last);
  reach.path = path;
  const TimedPlan timed(plan, scene.kinematics(), settings);
  const TimedSegment& s = timed.segments()[0];
  const double leave = s.motion_start_s, arrive = s.motion_start_s + s.motion_duration_s;
  EXPECT_NEAR(leave - s.start_s, settings.finger_open_s, 1e-12);
  EXPECT_NEAR(s.start_s + s.duration_s - arrive, settings.finger_close_s, 1e-12);
  // Opening: the arm still, the finger from its start to its open value.
  const int shoulder = scene.body->armVariables(ArmSide::kRight)[1];
  EXPECT_EQ(timed.at(s.start_s).mechanism_q[0][shoulder],
            timed.at(leave).mechanism_q[0][shoulder]);
  EXPECT_NEAR(timed.at(leave).mechanism_q[0][finger], open_value, 1e-12);
  const double mid_open = timed.at(s.start_s + 0.5 * settings.finger_open_s).mechanism_q[0][finger];
  EXPECT_LT(mid_open, start_value - 0.1);
  EXPECT_GT(mid_open, open_value + 0.1);
  // The arm moves with the hand open all the way.
  for (double f : {0.1, 0.5, 0.9})
    EXPECT_NEAR(timed.at(leave + f * (arrive - leave)).mechanism_q[0][finger], open_value, 1e-12);
  EXPECT_NE(timed.at(leave + 0.5 * (arrive - leave)).mechanism_q[0][shoulder],
            timed.at(leave).mechanism_q[0][shoulder]);
  // Closing after arrival: the arm still, the finger reaches the grasp's value at the end.
  EXPECT_NEAR(timed.at(arrive).mechanism_q[0][finger], open_value, 1e-12);
  EXPECT_EQ(timed.at(arrive).mechanism_q[0][shoulder],
            timed.at(s.start_s + s.duration_s).mechanism_q[0][shoulder]);
  EXPECT_NEAR(timed.at(s.start_s + s.duration_s).mechanism_q[0][finger],
              last.mechanism_q[0][finger], 1e-12);
}

// The chair turns smoothly with the carried object: monotone, at rest at both ends.
TEST_F(TimedPlanTest, ChairTurnsWithTheObject) {
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  const auto& carry = timed.segments()[1];
  const int swivel = scene.body->swivelVariable();
  double previous = timed.at(carry.start_s).mechanism_q[0][swivel];
  for (double t = carry.start_s; t <= carry.start_s + carry.duration_s; t += 0.01) {
    const double now = timed.at(t).mechanism_q[0][swivel];
    EXPECT_GE(now, previous - 1e-12);
    previous = now;
  }
  EXPECT_NEAR(timed.at(carry.start_s + carry.duration_s).mechanism_q[0][swivel], 0.4, 1e-12);
}

TEST_F(TimedPlanTest, Deterministic) {
  const Motion a = timePlan(scene.plan, scene.kinematics(), settings);
  const Motion b = timePlan(scene.plan, scene.kinematics(), settings);
  ASSERT_EQ(a.frameCount(), b.frameCount());
  for (int f = 0; f < a.frameCount(); ++f) {
    for (size_t m = 0; m < 2; ++m)
      EXPECT_EQ(a.samples[static_cast<size_t>(f)].mechanism_q[m],
                b.samples[static_cast<size_t>(f)].mechanism_q[m]);
    EXPECT_EQ(a.samples[static_cast<size_t>(f)].world_from_object[0].matrix(),
              b.samples[static_cast<size_t>(f)].world_from_object[0].matrix());
  }
}

// Staggered joints (Hollerbach & Atkeson): the wrist starts later than the shoulder, every
// joint still ends on the path's end within the same duration.
TEST_F(TimedPlanTest, StaggeredJointsStartInTurn) {
  settings.stagger_s = 0.1;
  const TimedPlan timed(scene.plan, scene.kinematics(), settings);
  const auto& reach = timed.segments()[0];
  const auto& arm = scene.body->armVariables(ArmSide::kRight);
  const auto& path = scene.plan.segments[0].path;
  auto fraction = [&](int v, double t) {
    const double q0 = path.front().mechanism_q[0][v], q1 = path.back().mechanism_q[0][v];
    return (timed.at(t).mechanism_q[0][v] - q0) / (q1 - q0);
  };
  const double early = reach.motion_start_s + 0.08;
  EXPECT_GT(fraction(arm[0], early), 0.0);
  EXPECT_EQ(fraction(arm[6], early), 0.0);  // its turn comes at 0.1 s
  const double end = reach.motion_start_s + reach.motion_duration_s;
  for (int v : arm) EXPECT_NEAR(fraction(v, end), 1.0, 1e-12);
}

TEST_F(TimedPlanTest, RejectsMismatchedKinematics) {
  auto kinematics = scene.kinematics();
  kinematics.pop_back();
  EXPECT_THROW(TimedPlan(scene.plan, kinematics, settings), std::invalid_argument);
}

}  // namespace
}  // namespace intent::planner
