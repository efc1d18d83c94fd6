// A shader compile error names the file and the line OF THE FILE, even though the program's
// #defines are injected after its #version line (engine/gpu/shader.cpp emits #line).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/gpu/context.hpp"
#include "engine/gpu/gl_error.hpp"
#include "engine/gpu/shader.hpp"

namespace intent::engine {
namespace {

TEST(Shader, CompileErrorsPointAtTheFilesLineAfterInjectedDefines) {
  const auto dir = std::filesystem::temp_directory_path() / "intent_shader_line_test";
  std::filesystem::create_directories(dir);
  // Line 5 of the fragment shader uses an undeclared name.
  std::ofstream(dir / "ok.vert") << "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  std::ofstream(dir / "bad.frag") << "#version 450 core\n"             // 1
                                     "out vec4 colour;\n"              // 2
                                     "void main() {\n"                 // 3
                                     "  colour = vec4(1.0);\n"         // 4
                                     "  colour += undeclared_name;\n"  // 5
                                     "}\n";
  setenv("INTENT_SHADER_DIR", dir.c_str(), 1);
  GlContext context;
  std::string message;
  try {
    loadProgram("ok.vert", "bad.frag", "#define ONE 1\n#define TWO 2\n#define THREE 3\n");
  } catch (const GpuError& error) {
    message = error.what();
  }
  unsetenv("INTENT_SHADER_DIR");
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(message.empty()) << "the broken shader compiled";
  EXPECT_NE(message.find("bad.frag"), std::string::npos) << message;
  // Mesa reports "0:LINE(COLUMN): error: ..."; the line must be the file's 5, not 5 + 3 defines.
  EXPECT_NE(message.find("0:5("), std::string::npos) << message;
  EXPECT_EQ(message.find("0:8("), std::string::npos) << message;
}

}  // namespace
}  // namespace intent::engine
