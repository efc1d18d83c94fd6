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

#include "app/render_shot.hpp"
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

}  // namespace
}  // namespace intent::snapshot
