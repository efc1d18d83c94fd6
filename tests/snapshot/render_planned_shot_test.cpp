// renderShot on the real, planned motion of the shipped task that plans end to end
// (place_glasses: plan -> time -> bind, app/shot_motion, the Animation `intent export` writes):
// one PNG per frame of the timed shot (frame count = the timed duration at the script's fps),
// and the carried glasses are drawn where the plan puts them: at a frame of the carry, the pixels
// that change when the glasses' track is removed (glasses left on the table) lie around the
// projection of the plan's object pose - the glasses really are in the hand in the picture.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "engine/export/bvh_writer.hpp"
#include "engine/media/image.hpp"
#include "tests/app/planned_place_glasses.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

using intent::testing::placeGlasses;


fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("intent_render_planned_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

// Pixel of a world point through the script's camera (x right, y down), or nullopt behind it.
std::optional<Eigen::Vector2d> project(const Shot& shot, const Eigen::Vector3d& world, int width,
                                       int height) {
  engine::Camera camera;
  camera.position = shot.camera->position.cast<float>();
  camera.look_at = shot.camera->look_at.cast<float>();
  camera.vertical_fov_rad = static_cast<float>(shot.camera->vertical_fov_rad);
  const Eigen::Vector4f clip = camera.projection(static_cast<float>(width) / height) *
                               camera.view() * world.cast<float>().homogeneous();
  if (clip.w() <= 0) return std::nullopt;
  const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
  return Eigen::Vector2d((ndc.x() + 1) * 0.5 * width, (1 - ndc.y()) * 0.5 * height);
}

TEST(RenderPlannedShot, EveryFrameOfTheTimedShotIsWritten) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  RenderRequest request;
  request.output_dir = freshDir("all");
  request.width = 128;
  request.height = 72;
  request.quality = RenderQuality::kPreview;
  const RenderReport report = renderShot(s.loaded.shot, s.scene, s.animation, request);
  const int expected =
      static_cast<int>(std::ceil(s.motion.duration_s * s.loaded.shot.fps - 1e-9)) + 1;
  EXPECT_EQ(report.rendered, expected);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(request.output_dir))
    files += entry.path().extension() == ".png";
  EXPECT_EQ(files, expected);
  char last[32];
  std::snprintf(last, sizeof last, "place_glasses.%04d.png", expected);
  EXPECT_TRUE(fs::exists(request.output_dir / last));
  fs::remove_all(request.output_dir.parent_path());
}

// Without a camera in the script, the default camera frames the whole motion: every bone of the
// human and the glasses project inside the image at every frame of the shot (only frame 1 is
// rendered; the framing comes from the bounds over all frames).
TEST(RenderPlannedShot, DefaultCameraFramesTheWholeMotion) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  Shot shot = s.loaded.shot;
  shot.camera.reset();
  RenderRequest request;
  request.output_dir = freshDir("default_camera");
  request.first_frame = request.last_frame = 1;
  request.width = 160;
  request.height = 90;
  request.quality = RenderQuality::kPreview;
  const RenderReport report = renderShot(shot, s.scene, s.animation, request);
  fs::remove_all(request.output_dir.parent_path());
  const engine::Camera& camera = report.camera;
  const Eigen::Matrix4f clip_from_world =
      camera.projection(static_cast<float>(request.width) / request.height) * camera.view();
  const int human = s.scene.find("human"), glasses = s.scene.find("glasses");
  double worst = 0;  // largest |NDC| coordinate of any point (<= 1: inside the image)
  int points = 0;
  for (int f = 0; f < s.animation.frame_count; ++f) {
    std::vector<Eigen::Vector3f> world;
    for (const Eigen::Affine3f& node :
         engine::animatedNodeWorld(s.scene.models, s.scene.instances, human, s.animation, f))
      world.push_back(node.translation());
    world.push_back(
        engine::animatedPlacement(s.scene.instances, glasses, s.animation, f).translation());
    for (const Eigen::Vector3f& p : world) {
      EXPECT_TRUE(report.shot_bounds.contains(p)) << "frame " << f + 1;
      const Eigen::Vector4f clip = clip_from_world * p.homogeneous();
      ASSERT_GT(clip.w(), 0);
      worst = std::max(worst, static_cast<double>(clip.head<2>().cwiseAbs().maxCoeff() / clip.w()));
      ++points;
    }
  }
  std::printf("default camera: %d points over %d frames, largest |ndc| %.3f\n", points,
              s.animation.frame_count, worst);
  EXPECT_LE(worst, 1.0);
}

TEST(RenderPlannedShot, TheCarriedGlassesAreDrawnWhereThePlanPutsThem) {
  const ShotMotion& s = placeGlasses();
  ASSERT_TRUE(s.plan.status.ok()) << s.plan.status.message;
  ASSERT_TRUE(s.loaded.shot.camera);
  const int width = 640, height = 360;
  // The frame of the first transfer where the carried glasses are drawn farthest from where
  // they rested (in pixels).
  const auto resting =
      project(s.loaded.shot, s.problem.objects[0].world_from_object.translation(), width, height);
  ASSERT_TRUE(resting);
  int frame = -1;
  double separation = 0;
  for (size_t seg = 0; seg < s.plan.segments.size() && frame < 0; ++seg) {
    if (s.plan.segments[seg].kind != planner::SegmentKind::kTransfer) continue;
    const planner::TimedSegment& t = s.motion.segments[seg];
    for (int f = 1; f <= s.motion.frameCount(); ++f) {
      const double time = s.motion.times_s[static_cast<size_t>(f - 1)];
      if (time <= t.start_s || time >= t.start_s + t.duration_s) continue;
      const auto p = project(
          s.loaded.shot,
          s.motion.samples[static_cast<size_t>(f - 1)].world_from_object[0].translation(), width,
          height);
      if (p && (*p - *resting).norm() > separation) {
        separation = (*p - *resting).norm();
        frame = f;
      }
    }
  }
  ASSERT_GT(frame, 0);
  const int glasses = s.scene.find("glasses");
  ASSERT_GE(glasses, 0);
  engine::Animation without = s.animation;  // the glasses keep their rest pose on the table
  std::erase_if(without.tracks,
                [&](const engine::AnimationTrack& t) { return t.instance == glasses; });
  ASSERT_LT(without.tracks.size(), s.animation.tracks.size());

  RenderRequest request;
  request.output_dir = freshDir("carry");
  request.first_frame = request.last_frame = frame;
  request.width = width;
  request.height = height;
  request.quality = RenderQuality::kPreview;
  renderShot(s.loaded.shot, s.scene, s.animation, request);
  char name[32];
  std::snprintf(name, sizeof name, "place_glasses.%04d.png", frame);
  const engine::Image with_glasses = engine::readImage(request.output_dir / name);
  fs::remove(request.output_dir / name);
  renderShot(s.loaded.shot, s.scene, without, request);
  const engine::Image on_table = engine::readImage(request.output_dir / name);
  fs::remove_all(request.output_dir.parent_path());

  // Where the plan puts the glasses at that frame, and where they rest without their track.
  const auto carried = project(s.loaded.shot,
                               s.motion.samples[static_cast<size_t>(frame - 1)].world_from_object[0]
                                   .translation(),
                               width, height);
  ASSERT_TRUE(carried);
  // The glasses are ~0.14 m wide, ~2.7 m from the camera: ~40 px at this size. Differing pixels
  // within 10 px of the carried pose's projection (the glasses drawn there) and of the resting
  // one (drawn there instead), none farther than 60 px from either (nothing else changes but
  // their shadows, cast close by).
  int near_carried = 0, near_resting = 0, elsewhere = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* a = with_glasses.pixel(x, y);
      const std::uint8_t* b = on_table.pixel(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 24) continue;
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const double dc = (p - *carried).norm(), dr = (p - *resting).norm();
      if (dc < 10) ++near_carried;
      if (dr < 10) ++near_resting;
      if (dc > 60 && dr > 60) ++elsewhere;
    }
  std::printf("frame %d: carried glasses at (%.0f, %.0f) px, resting at (%.0f, %.0f); changed "
              "pixels: %d near the carried pose, %d near the resting one, %d elsewhere\n",
              frame, carried->x(), carried->y(), resting->x(), resting->y(), near_carried,
              near_resting, elsewhere);
  EXPECT_GT((*carried - *resting).norm(), 20.0);  // the glasses were carried visibly far
  EXPECT_GE(near_carried, 10);
  EXPECT_GE(near_resting, 10);
  EXPECT_LE(elsewhere, 10);  // shadows are cast near the objects; allow a few stray pixels
}

}  // namespace
}  // namespace intent::app
