#pragma once
// The golden-image harness shared by the snapshot tests.
//
// A pixel "differs" when any channel differs from the golden by more than
// Tolerance::max_channel_difference levels (of 255: absorbs llvmpipe's small differences
// across CPUs, REFERENCE.md §7, §9). A comparison passes when at most
// Tolerance::max_differing_pixels pixels differ in the whole image AND, for every region of
// interest, at most that region's own cap. The cap is absolute, not a fraction: a fraction
// of the frame (the old 1% rule) let a render without the glasses pass - they cover ~0.13%.
// Each test states its tolerance; the default allows a handful of pixels (a few edge pixels
// may round differently on another CPU), far fewer than the outline of any object.
//
// Goldens live in tests/snapshot/goldens/<name>.png. On failure the actual image and a diff
// image (differing pixels red over a dimmed grey copy) are written to
// <build>/tests/snapshot-failures/. To regenerate goldens after an intended change:
//   INTENT_UPDATE_GOLDENS=1 ctest --test-dir build -L snapshot
// then look at every changed PNG (git diff --stat tests/snapshot/goldens) before committing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/media/image.hpp"
#include "engine/render/renderer.hpp"

namespace intent::snapshot {

// A rectangle of the image (an object's screen box) with its own cap on differing pixels.
struct Region {
  std::string name;                 // for the failure message ("glasses", "left hand")
  int x = 0, y = 0;                 // top-left [px]
  int width = 0, height = 0;        // [px]
  size_t max_differing_pixels = 0;  // allowed inside the region
};

struct Tolerance {
  int max_channel_difference = 3;   // levels of 255
  size_t max_differing_pixels = 8;  // in the whole image
  std::vector<Region> regions;      // each with its own, usually stricter, cap
};

struct Comparison {
  bool same_size = false;
  size_t differing_pixels = 0;
  double differing_fraction = 1.0;
  int max_difference = 255;
  std::vector<size_t> region_differing_pixels;  // per Tolerance::regions entry
};

inline Comparison compareImages(const engine::Image& actual, const engine::Image& expected,
                                int threshold, const std::vector<Region>& regions = {}) {
  Comparison c;
  c.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!c.same_size) return c;
  c.max_difference = 0;
  c.region_differing_pixels.assign(regions.size(), 0);
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      int worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(e[k])));
      c.max_difference = std::max(c.max_difference, worst);
      if (worst <= threshold) continue;
      ++c.differing_pixels;
      for (size_t r = 0; r < regions.size(); ++r)
        if (x >= regions[r].x && x < regions[r].x + regions[r].width && y >= regions[r].y &&
            y < regions[r].y + regions[r].height)
          ++c.region_differing_pixels[r];
    }
  const size_t pixels = static_cast<size_t>(actual.width) * actual.height;
  c.differing_fraction =
      pixels ? static_cast<double>(c.differing_pixels) / static_cast<double>(pixels) : 0.0;
  return c;
}

inline bool passes(const Comparison& c, const Tolerance& t) {
  if (!c.same_size || c.differing_pixels > t.max_differing_pixels) return false;
  for (size_t r = 0; r < t.regions.size(); ++r)
    if (r >= c.region_differing_pixels.size() ||
        c.region_differing_pixels[r] > t.regions[r].max_differing_pixels)
      return false;
  return true;
}

// Differing pixels in red over a dimmed greyscale copy of `actual`.
inline engine::Image diffImage(const engine::Image& actual, const engine::Image& expected,
                               int threshold) {
  engine::Image out(actual.width, actual.height);
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      std::uint8_t* o = out.pixel(x, y);
      int worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(a[k]) - int(e[k])));
      const auto grey = static_cast<std::uint8_t>((a[0] + a[1] + a[2]) / 9);
      if (worst > threshold) {
        o[0] = 255;
        o[1] = o[2] = 0;
      } else {
        o[0] = o[1] = o[2] = grey;
      }
    }
  return out;
}

// tests/snapshot/goldens/<name>.png; `name` may name a sub-folder ("assets/robot_vertical").
inline std::filesystem::path goldenPath(const std::string& name) {
  return std::filesystem::path(INTENT_TEST_DIR) / "snapshot" / "goldens" / (name + ".png");
}

// Compares `actual` with the golden called `name` (or writes it in update mode).
inline ::testing::AssertionResult matchesGolden(const engine::Image& actual,
                                                const std::string& name,
                                                const Tolerance& tolerance = {}) {
  const auto golden = goldenPath(name);
  const std::string file_name = golden.stem().string();
  if (const char* update = std::getenv("INTENT_UPDATE_GOLDENS");
      update && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    engine::writePng(golden, actual, engine::PngEffort::kSmall);
    return ::testing::AssertionSuccess() << "updated " << golden;
  }
  if (!std::filesystem::exists(golden))
    return ::testing::AssertionFailure()
           << "no golden " << golden
           << "; create it with INTENT_UPDATE_GOLDENS=1 ctest -L snapshot";
  const engine::Image expected = engine::readImage(golden);
  const Comparison c =
      compareImages(actual, expected, tolerance.max_channel_difference, tolerance.regions);
  if (passes(c, tolerance)) return ::testing::AssertionSuccess();
  const auto out_dir = std::filesystem::current_path() / "snapshot-failures";
  std::filesystem::create_directories(out_dir);
  engine::writePng(out_dir / (file_name + ".actual.png"), actual);
  if (c.same_size)
    engine::writePng(out_dir / (file_name + ".diff.png"),
                     diffImage(actual, expected, tolerance.max_channel_difference));
  auto failure = ::testing::AssertionFailure();
  if (!c.same_size)
    return failure << name << ": size " << actual.width << "x" << actual.height
                   << " but the golden is " << expected.width << "x" << expected.height
                   << "; actual written to " << out_dir;
  failure << name << ": " << c.differing_pixels << " pixels (" << 100.0 * c.differing_fraction
          << "%) differ by more than " << tolerance.max_channel_difference << " (allowed "
          << tolerance.max_differing_pixels << "), max difference " << c.max_difference;
  for (size_t r = 0; r < tolerance.regions.size(); ++r)
    failure << "; region '" << tolerance.regions[r].name << "': " << c.region_differing_pixels[r]
            << " (allowed " << tolerance.regions[r].max_differing_pixels << ")";
  return failure << "; actual and diff written to " << out_dir;
}

// Snapshot size: small enough to keep goldens and test time small, large enough to see detail.
inline engine::RenderSettings snapshotSettings() {
  engine::RenderSettings s;
  s.width = 640;
  s.height = 360;
  return s;
}

// One renderer per test executable (context creation is the slow part).
inline engine::Renderer& sharedRenderer() {
  static engine::Renderer renderer(snapshotSettings());
  return renderer;
}

}  // namespace intent::snapshot
