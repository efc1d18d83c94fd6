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

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "engine/media/image.hpp"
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
// back at rest). chess_box does not plan yet (docs/manipulation.md "Status"): its key frames
// above stay on the synthetic motion.
//
// These are PLANNED-SHOT goldens (shots/glasses_on_head_planned_*.png): any change of the plan
// (planner, grasps, timing, binding) changes them. Regenerate and review with
//   INTENT_UPDATE_GOLDENS=1 ctest --test-dir build -R PlannedShotKeyFrames
//
// Tolerance (plannedKeyFrameTolerance): the harness default over the frame (8 pixels beyond 3
// levels: a few edge pixels may round differently on another CPU) and, inside the screen box
// of the glasses and of each hand at that frame, at most 2 (a couple of silhouette pixels: a
// hand or the glasses drawn 1 px elsewhere changes dozens).
struct PlannedShot {
  app::ShotMotion motion;
  int regrasp_frame = -1;
};

const PlannedShot& plannedGlassesOnHead() {
  static const PlannedShot shot = [] {
    PlannedShot s;
    app::ShotMotionRequest request;
    request.script = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "glasses_on_head.yaml";
    request.fps = 12;
    // Out of reach: the plan does not depend on the clock (transits are iteration-capped), and
    // this test also runs in the sanitizer build, where planning glasses_on_head with its
    // regrasps takes several times the 15 s of CPU it takes in a release build.
    request.time_limit_s = 600;
    s.motion = app::buildShotMotion(request);
    if (!s.motion.plan.status.ok()) return s;
    int regrasp = -1;
    for (size_t i = 0; i < s.motion.plan.segments.size() && regrasp < 0; ++i)
      if (s.motion.plan.segments[i].kind == planner::SegmentKind::kRegrasp)
        regrasp = static_cast<int>(i);
    for (const planner::TimedSegment& t : s.motion.motion.segments)
      if (t.segment == regrasp && regrasp >= 0)
        s.regrasp_frame = 1 + static_cast<int>(std::lround((t.start_s + t.duration_s / 2) * 12.0));
    return s;
  }();
  return shot;
}

std::vector<std::pair<int, std::string>> plannedKeyFrames() {
  return {{1, "start"},
          {plannedGlassesOnHead().regrasp_frame, "regrasp"},
          {plannedGlassesOnHead().motion.animation.frame_count, "end"}};
}

// Renders one frame of `animation` over `scene` at 640x360 the way `intent render --frames F-F`
// does; also returns the report (camera, shot bounds).
std::pair<engine::Image, app::RenderReport> renderFrame(const app::Shot& shot,
                                                        const app::ShotScene& scene,
                                                        const engine::Animation& animation,
                                                        int frame) {
  const fs::path out =
      fs::temp_directory_path() / ("intent_planned_keyframes_" + std::to_string(::getpid()));
  fs::remove_all(out);
  app::RenderRequest render;
  render.output_dir = out;
  render.first_frame = render.last_frame = frame;
  render.width = 640;
  render.height = 360;
  const app::RenderReport report = app::renderShot(shot, scene, animation, render);
  char file[64];
  std::snprintf(file, sizeof file, "%s.%04d.png", shot.name.c_str(), frame);
  engine::Image image = engine::readImage(out / file);
  fs::remove_all(out);
  return {std::move(image), report};
}

// Model-from-node transforms and placement of instance `i` at `frame` (1-based).
std::pair<Eigen::Affine3f, std::vector<Eigen::Affine3f>> posedAt(const app::ShotScene& scene,
                                                                 const engine::Animation& animation,
                                                                 int i, int frame) {
  const engine::Model& model =
      scene.models[static_cast<size_t>(scene.instances[static_cast<size_t>(i)].model)];
  Eigen::Affine3f world_from_model = scene.instances[static_cast<size_t>(i)].world_from_model;
  engine::Pose pose(model);
  for (const engine::AnimationTrack& track : animation.tracks) {
    if (track.instance != i) continue;
    const Eigen::Affine3f value = track.samples[static_cast<size_t>(frame - 1)].matrix();
    if (track.node < 0)
      world_from_model = value;
    else
      pose.setLocal(track.node, value);
  }
  return {world_from_model, pose.worldTransforms()};
}

// The screen box (pixels, top-left origin, clipped to the image) of a world box.
Region screenBox(const std::string& name, const Eigen::AlignedBox3f& world,
                 const engine::Camera& camera, int width, int height, size_t cap) {
  const Eigen::Matrix4f clip_from_world =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
  Eigen::AlignedBox2f screen;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector4f p =
        clip_from_world *
        world.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).homogeneous();
    screen.extend(Eigen::Vector2f((p.x() / p.w() + 1) / 2 * static_cast<float>(width),
                                  (1 - p.y() / p.w()) / 2 * static_cast<float>(height)));
  }
  const int x0 = std::clamp(static_cast<int>(std::floor(screen.min().x())) - 2, 0, width);
  const int y0 = std::clamp(static_cast<int>(std::floor(screen.min().y())) - 2, 0, height);
  const int x1 = std::clamp(static_cast<int>(std::ceil(screen.max().x())) + 2, 0, width);
  const int y1 = std::clamp(static_cast<int>(std::ceil(screen.max().y())) + 2, 0, height);
  return {name, x0, y0, x1 - x0, y1 - y0, cap};
}

// The tolerance of a planned key frame: the default over the frame, and the glasses' and each
// hand's screen box at that frame with a cap of 2 pixels each. A hand's box holds the hand bone
// and every bone below it (the fingers), grown by 2 cm (a finger's half-width plus the tip
// beyond its last joint).
Tolerance plannedKeyFrameTolerance(const app::ShotScene& scene, const engine::Animation& animation,
                                   int frame, const engine::Camera& camera) {
  Tolerance t;
  const int glasses = scene.find("glasses");
  const int human = scene.find("human");
  EXPECT_GE(glasses, 0);
  EXPECT_GE(human, 0);
  if (glasses < 0 || human < 0) return t;
  {
    const auto [world_from_model, nodes] = posedAt(scene, animation, glasses, frame);
    const engine::Model& model =
        scene.models[static_cast<size_t>(scene.instances[static_cast<size_t>(glasses)].model)];
    const Eigen::AlignedBox3f local = engine::modelBounds(model, nodes);
    Eigen::AlignedBox3f world;
    for (int c = 0; c < 8; ++c)
      world.extend(world_from_model *
                   local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
    t.regions.push_back(screenBox("glasses", world, camera, 640, 360, 2));
  }
  const engine::Model& body =
      scene.models[static_cast<size_t>(scene.instances[static_cast<size_t>(human)].model)];
  const auto [world_from_model, nodes] = posedAt(scene, animation, human, frame);
  for (const std::string side : {"left", "right"}) {
    const auto hand = body.findNode(side + "Hand");
    EXPECT_TRUE(hand.has_value()) << side << "Hand";
    if (!hand) continue;
    Eigen::AlignedBox3f world;
    for (size_t n = 0; n < body.nodes.size(); ++n) {
      bool below = false;  // the hand itself or one of its descendants
      for (int k = static_cast<int>(n); k >= 0 && !below;
           k = body.nodes[static_cast<size_t>(k)].parent)
        below = k == *hand;
      if (below) world.extend(world_from_model * nodes[n].translation());
    }
    world.min().array() -= 0.02f;
    world.max().array() += 0.02f;
    t.regions.push_back(screenBox(side + " hand", world, camera, 640, 360, 2));
  }
  return t;
}

// The key frames match their goldens under plannedKeyFrameTolerance.
void expectGoldens(const PlannedShot& planned) {
  const app::ShotMotion& motion = planned.motion;
  for (const auto& [frame, label] : plannedKeyFrames()) {
    const auto [image, report] =
        renderFrame(motion.loaded.shot, motion.scene, motion.animation, frame);
    const Tolerance t =
        plannedKeyFrameTolerance(motion.scene, motion.animation, frame, report.camera);
    EXPECT_TRUE(matchesGolden(image, "shots/glasses_on_head_planned_" + label, t))
        << "frame " << frame;
  }
}

// The planned key frames' tolerance catches small things: with the glasses' model emptied, or
// one index finger bent at its base so its next joint moves 5 mm (each hand in turn), the key
// frame rendered again fails plannedKeyFrameTolerance against the unchanged render - in the
// whole frame and inside the region of the thing changed. The comparison is with a render made
// here, not with the golden file, so it holds whatever the plan is (goldens regenerated or not).
// The shot's bounds (the key light's frustum) must not change with the edit, or every shadow
// would move and the test would prove nothing.
void expectSmallChangesFail(const PlannedShot& planned) {
  const app::ShotMotion& motion = planned.motion;
  const app::Shot& shot = motion.loaded.shot;
  const int glasses = motion.scene.find("glasses");
  const int human = motion.scene.find("human");
  ASSERT_GE(glasses, 0);
  ASSERT_GE(human, 0);
  const auto expectFails = [&](const engine::Image& changed, const engine::Image& reference,
                               const Tolerance& t, const std::string& region,
                               const std::string& what) {
    const Comparison c = compareImages(changed, reference, t.max_channel_difference, t.regions);
    EXPECT_FALSE(passes(c, t)) << what;
    EXPECT_GT(c.differing_pixels, t.max_differing_pixels) << what;
    bool found = false;
    for (size_t r = 0; r < t.regions.size(); ++r) {
      if (t.regions[r].name != region) continue;
      found = true;
      EXPECT_GT(c.region_differing_pixels[r], t.regions[r].max_differing_pixels)
          << what << ": " << c.region_differing_pixels[r] << " pixels differ in the " << region
          << " box";
    }
    EXPECT_TRUE(found) << region;
    std::printf("%s: %zu pixels differ in the frame (allowed %zu)", what.c_str(),
                c.differing_pixels, t.max_differing_pixels);
    for (size_t r = 0; r < t.regions.size(); ++r)
      std::printf(", %s box (%d,%d %dx%d) %zu (allowed %zu)", t.regions[r].name.c_str(),
                  t.regions[r].x, t.regions[r].y, t.regions[r].width, t.regions[r].height,
                  c.region_differing_pixels[r], t.regions[r].max_differing_pixels);
    std::printf("\n");
  };

  // The glasses removed, at every key frame.
  app::ShotScene without = motion.scene;
  without.models[static_cast<size_t>(without.instances[static_cast<size_t>(glasses)].model)]
      .meshes.clear();
  engine::Image reference;  // the regrasp frame, unchanged
  app::RenderReport report;
  for (const auto& [frame, label] : plannedKeyFrames()) {
    auto [unchanged, unchanged_report] = renderFrame(shot, motion.scene, motion.animation, frame);
    const Tolerance t =
        plannedKeyFrameTolerance(motion.scene, motion.animation, frame, unchanged_report.camera);
    EXPECT_TRUE(
        passes(compareImages(unchanged, unchanged, t.max_channel_difference, t.regions), t));
    const auto [changed, changed_report] = renderFrame(shot, without, motion.animation, frame);
    ASSERT_TRUE(changed_report.shot_bounds.isApprox(unchanged_report.shot_bounds))
        << "the light moved";
    expectFails(changed, unchanged, t, "glasses", "glasses removed, " + label + " frame");
    if (frame == planned.regrasp_frame) {
      reference = std::move(unchanged);
      report = unchanged_report;
    }
  }

  // One index finger moved 5 mm at the regrasp frame.
  const int frame = planned.regrasp_frame;
  const Tolerance t =
      plannedKeyFrameTolerance(motion.scene, motion.animation, frame, report.camera);
  const engine::Model& body =
      motion.scene
          .models[static_cast<size_t>(motion.scene.instances[static_cast<size_t>(human)].model)];
  for (const std::string side : {"left", "right"}) {
    const auto proximal = body.findNode(side + "IndexProximal");
    const auto intermediate = body.findNode(side + "IndexIntermediate");
    ASSERT_TRUE(proximal && intermediate) << side;
    // The animation's local transform of the proximal phalanx at this frame (rest when it has
    // no track), bent about its local x axis until the intermediate joint moves 5 mm in the world
    // (the displacement is smooth and nearly linear in the angle: a few refinements).
    engine::Animation bent = motion.animation;
    engine::AnimationTrack* track = nullptr;
    for (engine::AnimationTrack& k : bent.tracks)
      if (k.instance == human && k.node == *proximal) track = &k;
    if (track == nullptr) {
      engine::AnimationTrack k;
      k.instance = human;
      k.node = *proximal;
      const Eigen::Affine3f rest = body.nodes[static_cast<size_t>(*proximal)].rest;
      engine::TransformSample sample;
      sample.translation = rest.translation();
      sample.rotation = Eigen::Quaternionf(rest.linear());
      k.samples.assign(static_cast<size_t>(bent.frame_count), sample);
      bent.tracks.push_back(std::move(k));
      track = &bent.tracks.back();
    }
    engine::TransformSample& sample = track->samples[static_cast<size_t>(frame - 1)];
    const engine::TransformSample original = sample;
    const auto jointAt = [&] {
      const auto [world_from_model, nodes] = posedAt(motion.scene, bent, human, frame);
      return Eigen::Vector3f(world_from_model *
                             nodes[static_cast<size_t>(*intermediate)].translation());
    };
    const Eigen::Vector3f before = jointAt();
    const float length = body.nodes[static_cast<size_t>(*intermediate)].rest.translation().norm();
    ASSERT_GT(length, 0.02f);
    float angle = 2 * std::asin(0.005f / (2 * length));
    const auto displacement = [&](float a) {
      sample.rotation =
          original.rotation * Eigen::Quaternionf(Eigen::AngleAxisf(a, Eigen::Vector3f::UnitX()));
      return (jointAt() - before).norm();
    };
    for (int i = 0; i < 4; ++i) angle *= 0.005f / displacement(angle);
    ASSERT_NEAR(displacement(angle), 0.005f, 1e-6f) << side;
    const auto [changed, changed_report] = renderFrame(shot, motion.scene, bent, frame);
    ASSERT_TRUE(changed_report.shot_bounds.isApprox(report.shot_bounds)) << "the light moved";
    expectFails(changed, reference, t, side + " hand", side + " index finger moved 5 mm");
  }
}

// One test, so the shot is planned once (glasses_on_head plans in ~15 s of CPU since the hands
// close on their grasps; each test is its own process).
TEST(PlannedShotKeyFrames, GlassesOnHeadMatchesGoldensAndCatchesSmallChanges) {
  const PlannedShot& planned = plannedGlassesOnHead();
  ASSERT_TRUE(planned.motion.plan.status.ok()) << planned.motion.plan.status.message;
  ASSERT_GT(planned.regrasp_frame, 1) << "the plan has no regrasp";
  {
    SCOPED_TRACE("the goldens");
    expectGoldens(planned);
  }
  {
    SCOPED_TRACE("small changes must fail");
    expectSmallChangesFail(planned);
  }
}

}  // namespace
}  // namespace intent::snapshot
