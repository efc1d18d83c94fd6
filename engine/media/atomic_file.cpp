#include "engine/media/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <system_error>

namespace intent::engine {

namespace fs = std::filesystem;

namespace {

// Temporaries of writes in progress, readable from a signal handler: fixed slots of
// NUL-terminated paths, claimed and released with atomics (no allocation, no locks).
constexpr size_t kSlots = 64;
constexpr size_t kPathBytes = 4096;
struct TemporarySlot {
  std::atomic<bool> claimed{false};
  std::atomic<bool> ready{false};
  char path[kPathBytes];
};
std::array<TemporarySlot, kSlots> g_temporaries;
std::atomic<unsigned long> g_counter{0};

// Claims a slot for `path`; returns its index, or kSlots when all are busy or the path is
// too long (the write still happens, it is only not cleaned up on a signal).
size_t remember(const std::string& path) {
  if (path.size() + 1 > kPathBytes) return kSlots;
  for (size_t i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_temporaries[i].claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_temporaries[i].path, path.c_str(), path.size() + 1);
    g_temporaries[i].ready.store(true);
    return i;
  }
  return kSlots;
}

void forget(size_t slot) {
  if (slot >= kSlots) return;
  g_temporaries[slot].ready.store(false);
  g_temporaries[slot].claimed.store(false);
}

extern "C" void removeTemporariesAndExit(int signal_number) {
  for (auto& slot : g_temporaries)
    if (slot.ready.load()) unlink(slot.path);  // async-signal-safe
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

[[noreturn]] void fail(const std::string& what, const fs::path& target, int error) {
  throw fs::filesystem_error(what, target, std::error_code(error, std::generic_category()));
}

}  // namespace

void writeFileAtomically(const fs::path& target, std::string_view bytes) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temporary =
      folder / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                std::to_string(g_counter.fetch_add(1)));
  const size_t slot = remember(temporary.string());
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int error = errno;
    forget(slot);
    fail("cannot create a temporary file for", target, error);
  }
  auto abandon = [&](const char* what, int error) {
    close(fd);
    unlink(temporary.c_str());
    forget(slot);
    fail(what, target, error);
  };
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) abandon("cannot write", errno);
    written += static_cast<size_t>(n);
  }
  if (fsync(fd) != 0) abandon("cannot flush", errno);
  if (close(fd) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    forget(slot);
    fail("cannot close", target, error);
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    forget(slot);
    fail("cannot rename the temporary file onto", target, error);
  }
  forget(slot);
}

AtomicTemporary::AtomicTemporary(const fs::path& target)
    : target_(target),
      temporary_((target.has_parent_path() ? target.parent_path() : fs::path(".")) /
                 ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                  std::to_string(g_counter.fetch_add(1)))),
      slot_(remember(temporary_.string())) {}

AtomicTemporary::~AtomicTemporary() {
  if (!committed_) unlink(temporary_.c_str());
  forget(slot_);
}

void AtomicTemporary::commit() {
  const int fd = open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot open the temporary file for", target_, errno);
  if (fsync(fd) != 0) {
    const int error = errno;
    close(fd);
    fail("cannot flush", target_, error);
  }
  close(fd);
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    fail("cannot rename the temporary file onto", target_, errno);
  committed_ = true;
}

void removeTemporariesOnInterrupt() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP})
    std::signal(signal_number, removeTemporariesAndExit);
}

}  // namespace intent::engine
