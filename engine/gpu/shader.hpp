#pragma once
// GLSL programs loaded from files in shaders/. Compile and link errors throw GpuError with
// the file name and the driver's info log.

#include <filesystem>
#include <string>

#include "engine/gpu/gl_objects.hpp"

namespace intent::engine {

// The folder holding the GLSL sources: $INTENT_SHADER_DIR if set, else dataDirectory()/shaders.
std::filesystem::path shaderDirectory();

// Compiles `vertex_file` and `fragment_file` (names relative to shaderDirectory()), with
// `defines` ("#define X 1\n" lines) inserted after each #version line, and links them.
GlProgram loadProgram(const std::string& vertex_file, const std::string& fragment_file,
                      const std::string& defines = "");

}  // namespace intent::engine
