#include "engine/gpu/context_checks.hpp"

#include <algorithm>
#include <cstdlib>

namespace intent::engine::gpu_checks {

std::string displayFailure(const void* display, const std::string& lookup_why,
                           const std::string& fallback) {
  if (display != nullptr) return "";
  if (!lookup_why.empty()) return lookup_why;
  return "no display (" + fallback + ")";
}

std::optional<std::pair<int, int>> parseGlVersion(const char* version) {
  if (version == nullptr) return std::nullopt;
  char* end = nullptr;
  const long major = std::strtol(version, &end, 10);
  if (end == version || *end != '.') return std::nullopt;
  const char* minor_start = end + 1;
  const long minor = std::strtol(minor_start, &end, 10);
  if (end == minor_start || major < 0 || minor < 0) return std::nullopt;
  return std::make_pair(static_cast<int>(major), static_cast<int>(minor));
}

bool atLeast45(const std::pair<int, int>& version) {
  return version.first > 4 || (version.first == 4 && version.second >= 5);
}

void DisplayReferences::acquire(const void* display) {
  std::lock_guard lock(mutex_);
  for (auto& [d, n] : counts_) {
    if (d == display) {
      ++n;
      return;
    }
  }
  counts_.emplace_back(display, 1);
}

bool DisplayReferences::release(const void* display) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(counts_.begin(), counts_.end(),
                         [&](const auto& entry) { return entry.first == display; });
  if (it == counts_.end()) return true;  // never acquired: nobody else can be using it
  if (--it->second > 0) return false;
  counts_.erase(it);
  return true;
}

int DisplayReferences::count(const void* display) const {
  std::lock_guard lock(mutex_);
  for (const auto& [d, n] : counts_) {
    if (d == display) return n;
  }
  return 0;
}

}  // namespace intent::engine::gpu_checks
