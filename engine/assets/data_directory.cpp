#include "engine/assets/data_directory.hpp"

#include <cstdlib>
#include <system_error>

namespace intent::engine {

std::filesystem::path dataDirectory() {
  if (const char* dir = std::getenv("INTENT_DATA_DIR"); dir != nullptr && *dir != '\0') return dir;
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        executable.parent_path().parent_path() / "share" / "intent";
    if (std::filesystem::is_directory(installed / "shaders", error)) return installed;
  }
  return INTENT_SOURCE_DIR;
}

}  // namespace intent::engine
