// Renderer failure paths: a shader that does not compile names its file and the driver's
// log; a forced EGL platform that cannot work names what was tried.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "engine/gpu/context.hpp"
#include "engine/gpu/gl_error.hpp"
#include "engine/render/renderer.hpp"

namespace intent::engine {
namespace {

TEST(Renderer, BrokenShaderReportsFileAndLog) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("intent_shaders_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(INTENT_SOURCE_DIR) / "shaders"))
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "mesh.frag")
      << "#version 450 core\nout vec4 c;\nvoid main() { c = undefined_thing; }\n";
  setenv("INTENT_SHADER_DIR", dir.c_str(), 1);
  try {
    Renderer renderer;
    ADD_FAILURE() << "a broken shader compiled";
  } catch (const GpuError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("mesh.frag"), std::string::npos) << message;
    EXPECT_NE(message.find("undefined_thing"), std::string::npos) << message;
  }
  unsetenv("INTENT_SHADER_DIR");
}

TEST(Renderer, UnknownPlatformIsRefusedClearly) {
  setenv("INTENT_EGL_PLATFORM", "x11", 1);
  try {
    GlContext context;
    ADD_FAILURE() << "x11 accepted";
  } catch (const GpuError& e) {
    EXPECT_NE(std::string(e.what()).find("'device' or 'surfaceless'"), std::string::npos)
        << e.what();
  }
  unsetenv("INTENT_EGL_PLATFORM");
}

// The context's version (4.5 or later, as a GPU driver's 4.6) is tested in gl_context_test.cpp.

}  // namespace
}  // namespace intent::engine
