#include "engine/media/image.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/media/frame_writer.hpp"

namespace intent::engine {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("intent_image_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Image gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 255);
    }
  return image;
}

TEST(Png, RoundTripIsLosslessAtBothEfforts) {
  const auto dir = freshDir("roundtrip");
  const Image image = gradient(97, 61);
  for (const PngEffort effort : {PngEffort::kFast, PngEffort::kSmall}) {
    const auto path = dir / (effort == PngEffort::kFast ? "fast.png" : "small.png");
    writePng(path, image, effort);
    const Image back = readImage(path);
    ASSERT_EQ(back.width, image.width);
    ASSERT_EQ(back.height, image.height);
    EXPECT_EQ(back.rgb, image.rgb);
  }
}

TEST(Png, AtomicWriteLeavesOnlyTheFinalFile) {
  const auto dir = freshDir("atomic");
  writePng(dir / "frame.png", gradient(8, 8));
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "frame.png");
  }
  EXPECT_EQ(files, 1u);
}

TEST(FrameWriter, WritesEveryQueuedFrame) {
  const auto dir = freshDir("writer");
  {
    FrameWriter writer(PngEffort::kFast, 2);
    for (int i = 1; i <= 6; ++i)
      writer.push(dir / ("f." + std::to_string(i) + ".png"), gradient(32, 16));
    writer.finish();
  }
  for (int i = 1; i <= 6; ++i)
    EXPECT_EQ(readImage(dir / ("f." + std::to_string(i) + ".png")).rgb, gradient(32, 16).rgb);
}

TEST(FrameWriter, ReportsAWriteError) {
  FrameWriter writer;
  writer.push("/nonexistent-folder-for-intent/f.png", gradient(4, 4));
  EXPECT_THROW(writer.finish(), std::runtime_error);
}

}  // namespace
}  // namespace intent::engine
