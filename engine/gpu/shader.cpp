#include "engine/gpu/shader.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/assets/data_directory.hpp"
#include "engine/gpu/gl_error.hpp"

namespace intent::engine {
namespace {

std::string readSource(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GpuError("cannot read shader " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Inserts `defines` right after the first line (the #version directive), then a #line directive
// so that the driver's messages give the line numbers of the file, not of the edited text.
std::string withDefines(const std::string& source, const std::string& defines) {
  if (defines.empty()) return source;
  const size_t end = source.find('\n');
  if (end == std::string::npos) return source + "\n" + defines;
  std::string block = defines;
  if (!block.empty() && block.back() != '\n') block += '\n';
  return source.substr(0, end + 1) + block + "#line 2\n" + source.substr(end + 1);
}

GLuint compile(GLenum stage, const std::filesystem::path& path, const std::string& defines) {
  const std::string source = withDefines(readSource(path), defines);
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw GpuError("shader " + path.string() + " does not compile:\n" + log.data());
  }
  return shader;
}

}  // namespace

std::filesystem::path shaderDirectory() {
  if (const char* dir = std::getenv("INTENT_SHADER_DIR")) return dir;
  return dataDirectory() / "shaders";
}

GlProgram loadProgram(const std::string& vertex_file, const std::string& fragment_file,
                      const std::string& defines) {
  const auto dir = shaderDirectory();
  GLuint vs = compile(GL_VERTEX_SHADER, dir / vertex_file, defines);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, dir / fragment_file, defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  GlProgram program = GlProgram::create();
  glAttachShader(program.get(), vs);
  glAttachShader(program.get(), fs);
  glLinkProgram(program.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program.get(), length, nullptr, log.data());
    throw GpuError("program " + vertex_file + " + " + fragment_file + " does not link:\n" +
                   log.data());
  }
  return program;
}

}  // namespace intent::engine
