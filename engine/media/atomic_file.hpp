#pragma once
// Atomic output files: written to a temporary file beside the target, flushed to disk, then
// renamed over it, so a reader (or an interrupted run) never sees a half-written file. Every
// file Intent writes (frames, exports, reports) goes through writeFileAtomically.
//
// The one piece of process-wide state in the engine: a fixed table of the temporaries being
// written, so that a signal handler (installed by the application, never by the library) can
// remove them. The table is lock-free and async-signal-safe.

#include <filesystem>
#include <string_view>

namespace intent::engine {

// Writes `bytes` to `target` atomically (temporary ".NAME.tmp-PID-N" in the same folder,
// fsync, rename). The folder must exist. On failure the temporary is removed, an existing
// `target` is left untouched, and std::filesystem::filesystem_error is thrown.
// Safe to call from several threads at once for different targets.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

// A temporary beside `target` for a writer that streams (a video encoder child process):
// the temporary is registered for removal on a signal, commit() renames it onto the target,
// and the destructor removes it unless committed. Owned by one thread; move-only.
class AtomicTemporary {
 public:
  explicit AtomicTemporary(const std::filesystem::path& target);
  ~AtomicTemporary();
  AtomicTemporary(const AtomicTemporary&) = delete;
  AtomicTemporary& operator=(const AtomicTemporary&) = delete;

  // The temporary's path (".NAME.tmp-PID-N" in the target's folder); not created yet.
  const std::filesystem::path& path() const { return temporary_; }
  // Flushes the temporary to disk and renames it onto the target. Throws filesystem_error.
  void commit();

 private:
  std::filesystem::path target_, temporary_;
  size_t slot_;
  bool committed_ = false;
};

// For the application's main(): installs SIGINT/SIGTERM/SIGHUP handlers that remove the temporaries
// of writes in progress and then terminate the process with the signal's default action. Call once,
// from main.
void removeTemporariesOnInterrupt();

}  // namespace intent::engine
