#pragma once
// The decisions GlContext makes about what EGL and GL return, apart from EGL itself so that each
// failure can be injected in a test: a display lookup that fails without saying why, a
// glGetString that returns NULL, a version string older than 4.5, and displays shared between
// contexts (EGL hands out one display per platform and device: eglTerminate on it ends every
// context made on it, so only the last context to go may terminate it).

#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace intent::engine::gpu_checks {

// Why an attempt failed, or "" when it succeeded: a null display always fails, with
// `lookup_why` or, when the lookup gave no reason, `fallback` (e.g. the EGL error code).
std::string displayFailure(const void* display, const std::string& lookup_why,
                           const std::string& fallback);

// (major, minor) from a GL_VERSION string ("4.5 (Core Profile) Mesa 22.3.6", "4.6.0 NVIDIA
// 535.129"); std::nullopt for NULL or a string that does not start with "<major>.<minor>".
std::optional<std::pair<int, int>> parseGlVersion(const char* version);

// True when `version` is 4.5 or later.
bool atLeast45(const std::pair<int, int>& version);

// Counts the live contexts of each EGL display in the process. Threading: all methods lock.
class DisplayReferences {
 public:
  // One more context uses `display`.
  void acquire(const void* display);
  // One context stopped using `display`; true when it was the last (then terminate it).
  bool release(const void* display);
  // Contexts using `display` now.
  int count(const void* display) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<const void*, int>> counts_;
};

}  // namespace intent::engine::gpu_checks
