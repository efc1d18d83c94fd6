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

// For the application's main(): installs SIGINT/SIGTERM/SIGHUP handlers that remove the temporaries
// of writes in progress and then terminate the process with the signal's default action. Call once,
// from main.
void removeTemporariesOnInterrupt();

}  // namespace intent::engine
