#pragma once
// A fresh folder for one test with $XDG_CACHE_HOME pointed at its "cache" subfolder (where the
// generated grasp sets are cached, app/auto_grasps.hpp); on destruction the variable is put
// back as it was (or unset) and the folder removed.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace intent::testing {

class TempCacheHome {
 public:
  // `tag` names the folder (with the process id): unique per test when the caller adds the
  // test's name.
  explicit TempCacheHome(const std::string& tag)
      : root_(std::filesystem::temp_directory_path() /
              (tag + "-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    if (const char* old = std::getenv("XDG_CACHE_HOME")) old_ = old;
    setenv("XDG_CACHE_HOME", (root_ / "cache").c_str(), 1);
  }
  ~TempCacheHome() {
    if (old_)
      setenv("XDG_CACHE_HOME", old_->c_str(), 1);
    else
      unsetenv("XDG_CACHE_HOME");
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  TempCacheHome(const TempCacheHome&) = delete;
  TempCacheHome& operator=(const TempCacheHome&) = delete;

  // The test's folder; the cache is root() / "cache".
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  std::optional<std::string> old_;
};

}  // namespace intent::testing
