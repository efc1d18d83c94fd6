// GlContext on this machine's EGL: contexts that share a display, and the version it reports.
#include "engine/gpu/context.hpp"

#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <memory>

#include "engine/gpu/context_checks.hpp"
#include "engine/gpu/gl_error.hpp"

namespace intent::engine {
namespace {

TEST(GlContext, ReportsOpenGl45OrLater) {
  GlContext context;
  const auto version = gpu_checks::parseGlVersion(context.version().c_str());
  ASSERT_TRUE(version.has_value()) << context.version();
  EXPECT_TRUE(gpu_checks::atLeast45(*version)) << context.version();
}

TEST(GlContext, DestroyingOneContextLeavesItsSiblingOnTheSameDisplayWorking) {
  // EGL gives both contexts the same display; when the second one goes, the first must still
  // be usable (an eglTerminate per context would end it).
  GlContext first;
  auto second = std::make_unique<GlContext>();
  EXPECT_EQ(first.platform(), second->platform());
  second.reset();
  ASSERT_NO_THROW(first.makeCurrent());
  const GLubyte* version = glGetString(GL_VERSION);
  ASSERT_NE(version, nullptr);
  // And it still draws: clear an FBO and read the colour back.
  GLuint texture = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 4, 4);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  unsigned char pixel[4] = {0, 0, 0, 0};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  EXPECT_EQ(pixel[0], 255);
  EXPECT_NEAR(pixel[1], 128, 1);
  EXPECT_EQ(pixel[2], 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
}

}  // namespace
}  // namespace intent::engine
