// The task script's `timing:` block (issue 11: the timing law's coefficients "documented,
// overridable in the task script"; docs/timing.md): place_glasses planned once, timed with
// docs/timing.md's defaults and with the script's overrides, and every segment's duration
// changes by exactly what the law predicts:
//  - a human reach whose Fitts time exceeds the floor: MT = a + b ID, with ID the same for
//    both (the same path, the same target), so MT' = a' + b' (MT - a) / b;
//  - fingers (on the synthetic plan of tests/planner/motion: place_glasses' plan moves no
//    finger): the time after the move of a segment that ends in a grasp is finger_close_s, the
//    time before the move of one that follows a release is finger_open_s.
// Tolerance 1e-9 s: both are the same arithmetic on the same travel, in double precision.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "app/plan_command.hpp"
#include "app/shot_motion.hpp"
#include "app/task_script.hpp"
#include "planner/motion/timed_plan.hpp"
#include "tests/planner/motion/synthetic_plan.hpp"

namespace intent::app {
namespace {

const std::string kTask = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/place_glasses.yaml";

const PlannedShot& placeGlasses() {
  static const PlannedShot planned = planShot(kTask, 1, 60.0);
  return planned;
}

// place_glasses with a `timing:` block appended.
Shot withTiming(const std::string& block) {
  std::ifstream in(kTask);
  std::ostringstream text;
  text << in.rdbuf() << "timing:\n" << block;
  return compileTaskScriptText(text.str(), kTask);
}

constexpr double kA = 0.1, kB = 0.2, kClose = 0.45, kOpen = 0.4;

TEST(TimingOverride, TheScriptsCoefficientsReachTheTimingSettings) {
  const Shot shot = withTiming(
      "  fitts_intercept_s: 0.1\n  fitts_slope_s_per_bit: 0.2\n  finger_close_s: 0.45\n"
      "  finger_open_s: 0.4\n");
  EXPECT_EQ(shot.timing.fitts_intercept_s, kA);
  EXPECT_EQ(shot.timing.fitts_slope_s_per_bit, kB);
  EXPECT_EQ(shot.timing.finger_close_s, kClose);
  EXPECT_EQ(shot.timing.finger_open_s, kOpen);
  // Keys not given keep docs/timing.md's defaults.
  const planner::TimingSettings defaults;
  EXPECT_EQ(shot.timing.min_human_duration_s, defaults.min_human_duration_s);
  EXPECT_EQ(shot.timing.stagger_s, defaults.stagger_s);
  EXPECT_EQ(shot.timing.joint_metric_m_per_rad, defaults.joint_metric_m_per_rad);
  EXPECT_EQ(compileTaskScript(kTask).timing.fitts_slope_s_per_bit, 0.12);
}

TEST(TimingOverride, SegmentDurationsChangeByTheLawsPrediction) {
  const PlannedShot& planned = placeGlasses();
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const Shot overridden = withTiming(
      "  fitts_intercept_s: 0.1\n  fitts_slope_s_per_bit: 0.2\n  finger_close_s: 0.45\n"
      "  finger_open_s: 0.4\n");
  const planner::TimingSettings before = timingSettingsFor(planned.loaded.shot, planned.problem);
  const planner::TimingSettings after = timingSettingsFor(overridden, planned.problem);
  EXPECT_EQ(after.fps, before.fps);
  EXPECT_EQ(after.object_width_m, before.object_width_m);
  const auto kinematics = planner::kinematicsOf(planned.problem);
  const planner::TimedPlan t0(planned.plan, kinematics, before);
  const planner::TimedPlan t1(planned.plan, kinematics, after);
  ASSERT_EQ(t0.segments().size(), t1.segments().size());

  int fitts_reaches = 0;
  for (size_t s = 0; s < planned.plan.segments.size(); ++s) {
    const planner::TimedSegment &a = t0.segments()[s], &b = t1.segments()[s];
    // The arms' move: Fitts above the floor in both timings.
    if (a.motion_duration_s > before.min_human_duration_s + 1e-6) {
      const double id = (a.motion_duration_s - before.fitts_intercept_s) /
                        before.fitts_slope_s_per_bit;
      const double predicted = std::max(after.min_human_duration_s, kA + kB * id);
      EXPECT_NEAR(b.motion_duration_s, predicted, 1e-9) << "segment " << s;
      EXPECT_GT(b.motion_duration_s - a.motion_duration_s, 0.05);  // a visible change
      ++fitts_reaches;
    }
  }
  std::printf("timing override: %d Fitts reaches; %.3f s -> %.3f s\n", fitts_reaches,
              t0.duration(), t1.duration());
  EXPECT_GE(fitts_reaches, 2);  // reach and carry at least
}

// The fingers of a plan whose fingers change only between a segment's first and last
// waypoint: the synthetic plan of tests/planner/motion, whose reach ends in a grasp (the
// fingers close after the hand arrives) and whose return follows a release (they open before
// the arm leaves), timed with the script's settings.
TEST(TimingOverride, FingerPhasesLastTheScriptsTimes) {
  const Shot overridden = withTiming("  finger_close_s: 0.45\n  finger_open_s: 0.4\n");
  const planner::testing::SyntheticScene scene;
  for (const planner::TimingSettings& settings :
       {compileTaskScript(kTask).timing, overridden.timing}) {
    const planner::TimedPlan timed(scene.plan, scene.kinematics(), settings);
    const planner::TimedSegment& reach = timed.segments()[0];
    const planner::TimedSegment& back = timed.segments()[2];
    EXPECT_NEAR(reach.duration_s - (reach.motion_start_s - reach.start_s) - reach.motion_duration_s,
                settings.finger_close_s, 1e-9);
    EXPECT_NEAR(back.motion_start_s - back.start_s, settings.finger_open_s, 1e-9);
  }
  EXPECT_EQ(overridden.timing.finger_close_s, kClose);
  EXPECT_EQ(overridden.timing.finger_open_s, kOpen);
  EXPECT_EQ(compileTaskScript(kTask).timing.finger_close_s, 0.3);  // docs/timing.md
}

}  // namespace
}  // namespace intent::app
