#pragma once
// A headless OpenGL 4.5 core context made with EGL: no window system, no display server.
//
// Platforms are tried in order: the EGL device platform on a hardware device (NVIDIA and
// other GPU machines), then Mesa's surfaceless platform (llvmpipe on CPU-only machines).
// INTENT_EGL_PLATFORM=device|surfaceless forces one. Rendering goes into framebuffer
// objects; the context has no default framebuffer.
//
// Ownership/threading: a GlContext is current on the thread that created it and must be
// used and destroyed there. Move-only.

#include <string>

namespace intent::engine {

class GlContext {
 public:
  // Creates the context and makes it current. Throws GpuError listing every platform tried
  // and why each failed.
  GlContext();
  ~GlContext();
  GlContext(GlContext&& other) noexcept;
  GlContext& operator=(GlContext&& other) noexcept;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread again (after another context was made or
  // destroyed). Throws GpuError when EGL refuses (e.g. its display was terminated).
  void makeCurrent() const;

  // "surfaceless" or "device".
  const std::string& platform() const { return platform_; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile)
  // Mesa 22.3.6".
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }

 private:
  void release() noexcept;

  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_, renderer_, version_;
};

}  // namespace intent::engine
