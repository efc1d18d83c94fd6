// The decisions GlContext makes about EGL's and GL's answers, with each failure injected.
#include "engine/gpu/context_checks.hpp"

#include <gtest/gtest.h>

namespace intent::engine::gpu_checks {
namespace {

TEST(ContextChecks, NullDisplayWithoutReasonIsAFailure) {
  // eglGetPlatformDisplayEXT may return EGL_NO_DISPLAY and set no reason of ours: that attempt
  // must not count as a success.
  EXPECT_EQ(displayFailure(nullptr, "", "EGL error 0x3000"), "no display (EGL error 0x3000)");
  EXPECT_EQ(displayFailure(nullptr, "no EGL devices", "x"), "no EGL devices");
  int some_display = 0;
  EXPECT_EQ(displayFailure(&some_display, "", "x"), "");
}

TEST(ContextChecks, VersionStrings) {
  EXPECT_EQ(parseGlVersion("4.5 (Core Profile) Mesa 22.3.6"), std::make_pair(4, 5));
  EXPECT_EQ(parseGlVersion("4.6.0 NVIDIA 535.129.03"), std::make_pair(4, 6));
  EXPECT_EQ(parseGlVersion(nullptr), std::nullopt);  // glGetString returned NULL
  EXPECT_EQ(parseGlVersion(""), std::nullopt);
  EXPECT_EQ(parseGlVersion("OpenGL ES 3.2"), std::nullopt);
  EXPECT_TRUE(atLeast45({4, 5}));
  EXPECT_TRUE(atLeast45({4, 6}));  // a GPU driver's 4.6 is accepted
  EXPECT_TRUE(atLeast45({5, 0}));
  EXPECT_FALSE(atLeast45({4, 4}));
  EXPECT_FALSE(atLeast45({3, 3}));
}

TEST(ContextChecks, OnlyTheLastContextOfADisplayTerminatesIt) {
  DisplayReferences references;
  int display = 0, other = 0;
  references.acquire(&display);
  references.acquire(&display);
  references.acquire(&other);
  EXPECT_FALSE(references.release(&display));  // a sibling still uses it
  EXPECT_EQ(references.count(&display), 1);
  EXPECT_TRUE(references.release(&display));
  EXPECT_EQ(references.count(&display), 0);
  EXPECT_TRUE(references.release(&other));
}

}  // namespace
}  // namespace intent::engine::gpu_checks
