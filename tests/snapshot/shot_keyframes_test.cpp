// Goldens of key frames of the shipped glasses and chess-box shots: the start, the middle
// (where the planned shot regrasps) and the end, rendered by app::renderShot at 640x360.
//
// Until the planner's timed motion is bound to the rigs (plan -> time -> bind), the shots are
// animated by the synthetic rehearsal motion (app/synthetic_animation.hpp, 2 s at 12 frames/s:
// frames 1, 13 and 24), so these goldens guard the render path - skinning, moving shadows,
// the turning chair, transparency - not a plan. When app::bind lands, the animation below is
// the one line to change (and the goldens to regenerate and review).
// Tolerance: the harness default (8 pixels beyond 3 levels in the frame).

#include <gtest/gtest.h>

#include <cmath>

#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "tests/snapshot/golden.hpp"

namespace intent::snapshot {
namespace {

namespace fs = std::filesystem;

class ShotKeyFrames : public ::testing::TestWithParam<std::string> {};

TEST_P(ShotKeyFrames, MatchGoldens) {
  const std::string name = GetParam();
  app::Shot shot =
      app::compileTaskScript(fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / (name + ".yaml"));
  shot.fps = 12;
  const app::ShotScene scene = app::loadShotScene(shot);
  const engine::Animation animation = app::syntheticAnimation(shot, scene, 2.0, shot.fps);
  ASSERT_EQ(animation.frame_count, 24);
  const fs::path out = fs::temp_directory_path() / ("intent_keyframes_" + name);
  fs::remove_all(out);
  const int mid = (animation.frame_count + 1) / 2 + 1;  // the peak of the cycle
  for (const auto& [frame, label] : std::vector<std::pair<int, std::string>>{
           {1, "start"}, {mid, "mid"}, {animation.frame_count, "end"}}) {
    app::RenderRequest request;
    request.output_dir = out;
    request.first_frame = request.last_frame = frame;
    request.width = 640;
    request.height = 360;
    app::renderShot(shot, scene, animation, request);
    char file[64];
    std::snprintf(file, sizeof file, "%s.%04d.png", shot.name.c_str(), frame);
    EXPECT_TRUE(matchesGolden(engine::readImage(out / file), "shots/" + name + "_" + label))
        << "frame " << frame;
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Shots, ShotKeyFrames, ::testing::Values("glasses_on_head", "chess_box"));

// The paper's Fig. 1 as planned (plan -> time -> bind, app::buildShotMotion, seed 1, 12 frames/s):
// the first frame, the middle of the regrasp (the second hand reaching for a temple while the
// first holds the glasses in front of the face) and the last frame (the glasses worn, the arms
// back at rest). chess_box does not plan yet (docs/manipulation.md "Status").
// Tolerance: the harness default (8 pixels beyond 3 levels in the frame).
TEST(PlannedShotKeyFrames, GlassesOnHeadMatchesGoldens) {
  app::ShotMotionRequest request;
  request.script = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "glasses_on_head.yaml";
  request.fps = 12;
  const app::ShotMotion motion = app::buildShotMotion(request);
  ASSERT_TRUE(motion.plan.status.ok()) << motion.plan.status.message;
  int regrasp = -1;
  for (size_t s = 0; s < motion.plan.segments.size() && regrasp < 0; ++s)
    if (motion.plan.segments[s].kind == planner::SegmentKind::kRegrasp)
      regrasp = static_cast<int>(s);
  ASSERT_GE(regrasp, 0);
  const planner::TimedSegment* timed = nullptr;
  for (const planner::TimedSegment& t : motion.motion.segments)
    if (t.segment == regrasp) timed = &t;
  ASSERT_NE(timed, nullptr);
  const int frames = motion.animation.frame_count;
  const int mid = 1 + static_cast<int>(std::lround((timed->start_s + timed->duration_s / 2) * 12.0));
  const fs::path out = fs::temp_directory_path() / "intent_planned_keyframes";
  fs::remove_all(out);
  for (const auto& [frame, label] : std::vector<std::pair<int, std::string>>{
           {1, "start"}, {mid, "regrasp"}, {frames, "end"}}) {
    app::RenderRequest render;
    render.output_dir = out;
    render.first_frame = render.last_frame = frame;
    render.width = 640;
    render.height = 360;
    app::renderShot(motion.loaded.shot, motion.scene, motion.animation, render);
    char file[64];
    std::snprintf(file, sizeof file, "%s.%04d.png", motion.loaded.shot.name.c_str(), frame);
    EXPECT_TRUE(matchesGolden(engine::readImage(out / file), "shots/glasses_on_head_planned_" + label))
        << "frame " << frame;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace intent::snapshot
