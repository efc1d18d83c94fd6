#include "engine/gpu/gl_error.hpp"

#include <GL/glcorearb.h>

#include <cstdio>

namespace intent::engine {

void checkGl(const char* what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", first);
  throw GpuError(std::string("OpenGL error ") + code + " in " + what);
}

}  // namespace intent::engine
