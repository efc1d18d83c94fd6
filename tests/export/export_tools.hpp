#pragma once
// Helpers for the export tests that run outside tools: the Khronos glTF-Validator (node) and
// Blender (headless). Both are installed by scripts/setup; a missing one fails the test with
// the command that installs it.

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace intent::testing {

// Runs `command` through the shell; returns its exit status and fills `output` with stdout.
inline int runCommand(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The build folder: test executables live at its top (CMAKE_RUNTIME_OUTPUT_DIRECTORY).
inline std::filesystem::path buildDir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path();
}

// The gltf-validator package folder: $INTENT_GLTF_VALIDATOR, else where scripts/setup puts it
// (BUILD/tools/gltf-validator/node_modules/gltf-validator).
inline std::filesystem::path validatorPackage() {
  if (const char* dir = std::getenv("INTENT_GLTF_VALIDATOR")) return dir;
  return buildDir() / "tools/gltf-validator/node_modules/gltf-validator";
}

// Shell-quotes a path or word.
inline std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace intent::testing
