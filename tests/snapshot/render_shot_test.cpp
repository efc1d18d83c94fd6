// renderShot end to end on a shot built in code: frame names, a frame range matching the
// same frames of a longer render, objects resting on their support, and nothing written
// when an asset is bad; on an animated shot (the synthetic rehearsal motion of the shipped
// glasses task): frame count = duration x fps, frame ranges pixel-identical to the full
// render, --resume, the video's frame count and rate (ffprobe), the contact sheet's layout.

#include "app/render_shot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "engine/gpu/gl_error.hpp"
#include "engine/media/contact_sheet.hpp"

#include "engine/media/image.hpp"
#include "tests/snapshot/shot_bounds.hpp"

namespace intent::app {
namespace {

const std::filesystem::path kProps = std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "props";

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("intent_render_shot_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

RenderRequest makeRequest(std::filesystem::path dir, int first, int last, int width, int height) {
  RenderRequest request;
  request.output_dir = std::move(dir);
  request.first_frame = first;
  request.last_frame = last;
  request.width = width;
  request.height = height;
  return request;
}

Shot tableShot() {
  Shot shot;
  shot.name = "table_shot";
  PropSpec table;
  table.name = "table";
  table.asset = kProps / "table.glb";
  table.world_from_prop.translate(Eigen::Vector3d(0.5, 0, 0));
  shot.props.push_back(table);
  ObjectSpec mug;
  mug.name = "mug";
  mug.asset = kProps / "mug.glb";
  mug.support = "table";
  mug.world_from_object.translate(Eigen::Vector3d(0.5, 0.1, 0));
  mug.support_height_known = false;
  shot.objects.push_back(mug);
  return shot;
}

TEST(RenderShot, WritesNumberedFramesAndRangesMatchTheFullRender) {
  if (!std::filesystem::exists(kProps / "table.glb")) GTEST_SKIP() << "assets not generated";
  const Shot shot = tableShot();
  RenderRequest full = makeRequest(freshDir("full"), 1, 3, 320, 180);
  renderShot(shot, full);
  for (int f = 1; f <= 3; ++f)
    EXPECT_TRUE(
        std::filesystem::exists(full.output_dir / ("table_shot.000" + std::to_string(f) + ".png")));
  RenderRequest part = makeRequest(freshDir("part"), 2, 2, 320, 180);
  renderShot(shot, part);
  EXPECT_FALSE(std::filesystem::exists(part.output_dir / "table_shot.0001.png"));
  EXPECT_EQ(engine::readImage(part.output_dir / "table_shot.0002.png").rgb,
            engine::readImage(full.output_dir / "table_shot.0002.png").rgb);
}

using intent::testing::worldBounds;

TEST(RenderShot, ObjectsRestOnTheirSupport) {
  if (!std::filesystem::exists(kProps / "table.glb")) GTEST_SKIP() << "assets not generated";
  // The mug's height is left open (support_height_known false): the scene the renderer draws
  // lifts its lowest point onto the table's top. Float coordinates under 1 m: 1e-6 m.
  const ShotScene scene = loadShotScene(tableShot());
  const Eigen::AlignedBox3f table = worldBounds(scene, "table");
  const Eigen::AlignedBox3f mug = worldBounds(scene, "mug");
  EXPECT_GT(table.max().z(), 0.5f);  // a table, not a mat
  EXPECT_NEAR(mug.min().z(), table.max().z(), 1e-6);
  // Where the script put it on the surface: (0.5, 0.1), inside the table's outline.
  EXPECT_NEAR(mug.center().x(), 0.5, 0.05);
  EXPECT_NEAR(mug.center().y(), 0.1, 0.05);
  EXPECT_TRUE(table.min().x() < mug.min().x() && mug.max().x() < table.max().x());
}

TEST(RenderShot, BadAssetIsAnInputErrorAndNothingIsWritten) {
  Shot shot = tableShot();
  const auto bad = freshDir("assets");
  std::filesystem::create_directories(bad);
  std::ofstream(bad / "broken.glb") << "glTF this is not a model";
  shot.props[0].asset = bad / "broken.glb";
  shot.props[0].where = {"scene.yaml", 7, 5};
  const RenderRequest request = makeRequest(freshDir("out"), 1, 1, 64, 64);
  try {
    renderShot(shot, request);
    ADD_FAILURE() << "a broken asset rendered";
  } catch (const InputError& e) {
    const std::string line = e.format();
    EXPECT_EQ(line.rfind("scene.yaml:7:5: error: ", 0), 0u) << line;
    EXPECT_NE(line.find("broken.glb"), std::string::npos) << line;
  }
  EXPECT_FALSE(std::filesystem::exists(request.output_dir));
}

// The shipped glasses task, animated by the synthetic motion: 2 s at 6 frames/s = 12 frames.
struct AnimatedShot {
  Shot shot;
  ShotScene scene;
  engine::Animation animation;
};
const AnimatedShot& glassesShot() {
  static const AnimatedShot shot = [] {
    AnimatedShot s;
    s.shot = compileTaskScript(std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "tasks" /
                               "glasses_on_head.yaml");
    s.shot.fps = 6;
    s.scene = loadShotScene(s.shot);
    s.animation = syntheticAnimation(s.shot, s.scene, 2.0, s.shot.fps);
    return s;
  }();
  return shot;
}

std::filesystem::path framePath(const std::filesystem::path& dir, int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "glasses_on_head.%04d.png", frame);
  return dir / name;
}

size_t filesIn(const std::filesystem::path& dir) {
  size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) n += entry.is_regular_file();
  return n;
}

// Renders the animated shot once per test executable: all 12 frames at 160x90.
const std::filesystem::path& fullRender() {
  static const std::filesystem::path dir = [] {
    const auto d = freshDir("animated_full");
    RenderRequest request = makeRequest(d, 1, 0, 160, 90);
    renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
    return d;
  }();
  return dir;
}

TEST(RenderShotAnimated, FrameCountIsDurationTimesFps) {
  EXPECT_EQ(glassesShot().animation.frame_count, 12);  // 2 s x 6 frames/s
  EXPECT_EQ(filesIn(fullRender()), 12u);
  EXPECT_TRUE(std::filesystem::exists(framePath(fullRender(), 1)));
  EXPECT_TRUE(std::filesystem::exists(framePath(fullRender(), 12)));
  EXPECT_FALSE(std::filesystem::exists(framePath(fullRender(), 13)));
  // The motion shows: the mid-cycle frame differs from the first.
  EXPECT_NE(engine::readImage(framePath(fullRender(), 1)).rgb,
            engine::readImage(framePath(fullRender(), 7)).rgb);
}

TEST(RenderShotAnimated, FrameRangeIsPixelIdenticalToTheFullRender) {
  const auto dir = freshDir("animated_range");
  RenderRequest request = makeRequest(dir, 6, 8, 160, 90);
  const RenderReport report =
      renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
  EXPECT_EQ(report.rendered, 3);
  EXPECT_EQ(filesIn(dir), 3u);
  for (int f = 6; f <= 8; ++f)
    EXPECT_EQ(engine::readImage(framePath(dir, f)).rgb,
              engine::readImage(framePath(fullRender(), f)).rgb)
        << "frame " << f;
}

// The full render above draws with RenderRequest's default two renderers (two GL contexts on two
// threads, frames handed out alternately and collected in order). One renderer drawing every
// frame, and three drawing frames 3-9 (7 frames: the threads get 3, 2 and 2), give the same
// files: the same pixels, each under its own frame number.
TEST(RenderShotAnimated, AnyNumberOfRenderersGivesTheSameFrames) {
  ASSERT_EQ(RenderRequest{}.renderers, 2);
  for (const int renderers : {1, 3}) {
    const auto dir = freshDir("animated_renderers_" + std::to_string(renderers));
    RenderRequest request =
        makeRequest(dir, renderers == 1 ? 1 : 3, renderers == 1 ? 0 : 9, 160, 90);
    request.renderers = renderers;
    const RenderReport report =
        renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
    EXPECT_EQ(report.rendered, renderers == 1 ? 12 : 7);
    for (int f = report.first_frame; f <= report.last_frame; ++f)
      EXPECT_EQ(engine::readImage(framePath(dir, f)).rgb,
                engine::readImage(framePath(fullRender(), f)).rgb)
          << renderers << " renderer(s), frame " << f;
  }
}

// A renderer that cannot be made (here: no such EGL platform) fails the render on its own
// thread; the error reaches the caller as engine::GpuError before any file or folder exists.
TEST(RenderShotAnimated, ContextFailureOnARendererThreadWritesNothing) {
  const auto dir = freshDir("animated_no_context");
  RenderRequest request = makeRequest(dir / "frames", 1, 0, 160, 90);
  request.video = dir / "shot.mp4";
  ASSERT_EQ(request.renderers, 2);
  const char* before = std::getenv("INTENT_EGL_PLATFORM");
  const std::string saved = before ? before : "";
  ::setenv("INTENT_EGL_PLATFORM", "no-such-platform", 1);
  EXPECT_THROW(
      renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request),
      engine::GpuError);
  if (before)
    ::setenv("INTENT_EGL_PLATFORM", saved.c_str(), 1);
  else
    ::unsetenv("INTENT_EGL_PLATFORM");
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(RenderShotAnimated, RangeOutsideTheShotIsRefused) {
  RenderRequest request = makeRequest(freshDir("animated_outside"), 10, 13, 160, 90);
  EXPECT_THROW(
      renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request),
      InputError);
  EXPECT_FALSE(std::filesystem::exists(request.output_dir));
}

TEST(RenderShotAnimated, ResumeRendersOnlyMissingFrames) {
  const auto dir = freshDir("animated_resume");
  std::filesystem::create_directories(dir);
  for (int f = 1; f <= 12; ++f)
    if (f != 4 && f != 9) std::filesystem::copy_file(framePath(fullRender(), f), framePath(dir, f));
  // A truncated file is not complete: it is rendered again.
  {
    std::ifstream in(framePath(fullRender(), 9), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(framePath(dir, 9), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  RenderRequest request = makeRequest(dir, 1, 0, 160, 90);
  request.resume = true;
  const RenderReport report =
      renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
  EXPECT_EQ(report.rendered, 2);
  EXPECT_EQ(report.skipped, 10);
  for (int f : {4, 9})
    EXPECT_EQ(engine::readImage(framePath(dir, f)).rgb,
              engine::readImage(framePath(fullRender(), f)).rgb)
        << "frame " << f;
}

// Runs a command and returns its stdout.
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

TEST(RenderShotAnimated, VideoHasEveryFrameAtTheShotRate) {
  if (capture("command -v ffprobe").empty()) GTEST_SKIP() << "ffprobe is not installed";
  const auto dir = freshDir("animated_video");
  std::filesystem::create_directories(dir);
  RenderRequest request;
  request.width = 160;
  request.height = 90;
  request.video = dir / "shot.mp4";  // no PNGs: only the video
  renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
  EXPECT_EQ(filesIn(dir), 1u);  // the video and no temporary
  const std::string probe = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames -of "
      "default=noprint_wrappers=1 " +
      request.video.string());
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("r_frame_rate=6/1"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=12"), std::string::npos) << probe;
}

TEST(RenderShotAnimated, ContactSheetShowsEvenlySpacedNumberedFrames) {
  const auto dir = freshDir("animated_sheet");
  std::filesystem::create_directories(dir);
  RenderRequest request = makeRequest(dir / "frames", 1, 0, 160, 90);
  request.contact_sheet = dir / "sheet.png";
  request.contact_sheet_frames = 4;
  renderShot(glassesShot().shot, glassesShot().scene, glassesShot().animation, request);
  const engine::Image sheet = engine::readImage(request.contact_sheet);
  const engine::ContactSheetLayout layout;  // 4 columns of 320 px, 8 px margins, 22 px labels
  const int tile_h = engine::contactSheetTileHeight(layout, 160, 90);
  EXPECT_EQ(tile_h, 180);
  EXPECT_EQ(sheet.width, 8 + 4 * (320 + 8));
  EXPECT_EQ(sheet.height, 8 + 1 * (180 + 22 + 8));
  // Tiles are frames 1, 5, 8, 12 (evenly spaced, both ends), in order: each tile's centre
  // pixel is the centre pixel of its frame (upscaled 2x, nearest neighbour).
  const std::vector<int> frames = {1, 5, 8, 12};
  EXPECT_EQ(engine::contactSheetFrames(1, 12, 4), frames);
  for (int i = 0; i < 4; ++i) {
    const engine::Image frame =
        engine::readImage(framePath(request.output_dir, frames[static_cast<size_t>(i)]));
    const engine::TileOrigin at = engine::contactSheetTile(layout, i, tile_h);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(sheet.pixel(at.x + 161, at.y + 91)[k], frame.pixel(80, 45)[k]) << "tile " << i;
  }
}

TEST(RenderShot, BadFrameRangeIsRefused) {
  const RenderRequest request = makeRequest(freshDir("range"), 3, 2, 64, 64);
  EXPECT_THROW(renderShot(tableShot(), request), InputError);
  EXPECT_FALSE(std::filesystem::exists(request.output_dir));
}

}  // namespace
}  // namespace intent::app
