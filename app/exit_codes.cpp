#include "app/exit_codes.hpp"

#include <filesystem>
#include <string>

#include "app/diagnostic.hpp"
#include "engine/gpu/gl_error.hpp"

namespace intent::app {

ExitCode exitCodeFor(planner::StatusCode code) {
  switch (code) {
    case planner::StatusCode::kSuccess:
      return ExitCode::kSuccess;
    case planner::StatusCode::kInvalidInput:
      return ExitCode::kInvalidInput;
    case planner::StatusCode::kTimeout:
    case planner::StatusCode::kNoSolution:
    case planner::StatusCode::kStartInCollision:
    case planner::StatusCode::kGoalInCollision:
    case planner::StatusCode::kUnreachable:
    case planner::StatusCode::kJointLimits:
      return ExitCode::kNoSolution;
  }
  return ExitCode::kNoSolution;  // a code added later without a line here still fails
}

ExitCode reportFailure(const std::exception_ptr& failure, Console& console) {
  try {
    std::rethrow_exception(failure);
  } catch (const InputError& e) {
    console.error(e.format());
    return ExitCode::kInvalidInput;
  } catch (const engine::GpuError& e) {
    console.error(std::string("intent: error: cannot run here: ") + e.what());
    return ExitCode::kCannotRunHere;
  } catch (const std::filesystem::filesystem_error& e) {
    console.error(std::string("intent: error: cannot run here: ") + e.what());
    return ExitCode::kCannotRunHere;
  } catch (const std::bad_alloc&) {
    console.error("intent: error: cannot run here: out of memory");
    return ExitCode::kCannotRunHere;
  } catch (const std::exception& e) {
    console.error(std::string("intent: error: internal error (please report it): ") + e.what());
    return ExitCode::kInternalError;
  } catch (...) {
    console.error("intent: error: internal error (please report it): unknown exception");
    return ExitCode::kInternalError;
  }
}

}  // namespace intent::app
