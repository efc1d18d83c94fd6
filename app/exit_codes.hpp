#pragma once
// The one place that turns outcomes into the `intent` command's exit status (docs/cli.md).

#include <exception>

#include "app/console.hpp"
#include "planner/common/status.hpp"

namespace intent::app {

// The command's exit statuses. 0, 1 and 2 are DESIGN.md's contract; 3 and 4 are ours.
enum class ExitCode : int {
  kSuccess = 0,        // the command did what was asked
  kNoSolution = 1,     // the task has no solution (or none within the time limit)
  kInvalidInput = 2,   // bad script, name, file, value or command line; nothing was written
  kCannotRunHere = 3,  // the input is fine but this machine cannot do it (no OpenGL, disk full)
  kInternalError = 4,  // a bug in intent
};

// The exit status for a planner outcome: success 0, invalid input 2, any other failure 1.
ExitCode exitCodeFor(planner::StatusCode code);

// Prints the error held by `failure` on the console (one "...: error: ..." line) and returns
// its exit status: InputError 2, engine::GpuError and file-system errors 3, anything else 4.
ExitCode reportFailure(const std::exception_ptr& failure, Console& console);

}  // namespace intent::app
