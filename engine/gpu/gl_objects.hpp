#pragma once
// Move-only RAII owners of OpenGL object names. Create them only while a GlContext is
// current on this thread, and destroy them before it goes away (the Renderer owns both
// and orders them so).

#include <GL/glcorearb.h>

#include <utility>

namespace intent::engine {

// One GL object name plus the function that deletes it. `Traits` supplies
// `static GLuint create()` and `static void destroy(GLuint)`.
template <typename Traits>
class GlObject {
 public:
  GlObject() = default;
  // Takes ownership of a freshly generated name.
  static GlObject create() { return GlObject(Traits::create()); }
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Traits::destroy(name_);
    name_ = 0;
  }

 private:
  explicit GlObject(GLuint name) : name_(name) {}
  GLuint name_ = 0;
};

namespace gl_traits {
struct Buffer {
  static GLuint create() {
    GLuint n = 0;
    glCreateBuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct VertexArray {
  static GLuint create() {
    GLuint n = 0;
    glCreateVertexArrays(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct Framebuffer {
  static GLuint create() {
    GLuint n = 0;
    glCreateFramebuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct Renderbuffer {
  static GLuint create() {
    GLuint n = 0;
    glCreateRenderbuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); }
};
struct Program {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint n) { glDeleteProgram(n); }
};
}  // namespace gl_traits

using GlBuffer = GlObject<gl_traits::Buffer>;
using GlVertexArray = GlObject<gl_traits::VertexArray>;
using GlFramebuffer = GlObject<gl_traits::Framebuffer>;
using GlRenderbuffer = GlObject<gl_traits::Renderbuffer>;
using GlProgram = GlObject<gl_traits::Program>;

// Textures need their target at creation (glCreateTextures), so they get their own type.
class GlTexture {
 public:
  GlTexture() = default;
  explicit GlTexture(GLenum target) : target_(target) { glCreateTextures(target, 1, &name_); }
  ~GlTexture() { reset(); }
  GlTexture(GlTexture&& o) noexcept : name_(std::exchange(o.name_, 0)), target_(o.target_) {}
  GlTexture& operator=(GlTexture&& o) noexcept {
    if (this != &o) {
      reset();
      name_ = std::exchange(o.name_, 0);
      target_ = o.target_;
    }
    return *this;
  }
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  GLuint get() const { return name_; }
  GLenum target() const { return target_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) glDeleteTextures(1, &name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
  GLenum target_ = GL_TEXTURE_2D;
};

}  // namespace intent::engine
