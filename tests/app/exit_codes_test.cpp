// The one mapping from outcomes to exit statuses (DESIGN.md: 0 / 1 / 2; ours: 3, 4).
#include "app/exit_codes.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "app/diagnostic.hpp"
#include "engine/gpu/gl_error.hpp"

namespace intent::app {
namespace {

using planner::StatusCode;

TEST(ExitCodes, PlannerStatusesMapAsDesignSays) {
  EXPECT_EQ(static_cast<int>(exitCodeFor(StatusCode::kSuccess)), 0);
  for (StatusCode failure :
       {StatusCode::kTimeout, StatusCode::kNoSolution, StatusCode::kStartInCollision,
        StatusCode::kGoalInCollision, StatusCode::kUnreachable, StatusCode::kJointLimits})
    EXPECT_EQ(static_cast<int>(exitCodeFor(failure)), 1) << planner::toString(failure);
  EXPECT_EQ(static_cast<int>(exitCodeFor(StatusCode::kInvalidInput)), 2);
}

int report(std::exception_ptr failure, std::string& printed) {
  std::ostringstream out, err;
  Console console(out, err, false, Verbosity::kQuiet);  // errors print even when quiet
  const int code = static_cast<int>(reportFailure(failure, console));
  printed = err.str();
  return code;
}

TEST(ExitCodes, ExceptionsMapToOneLineAndAStatus) {
  std::string printed;
  EXPECT_EQ(report(std::make_exception_ptr(InputError({"a.yaml", 3, 7}, "bad")), printed), 2);
  EXPECT_EQ(printed, "a.yaml:3:7: error: bad\n");
  EXPECT_EQ(report(std::make_exception_ptr(engine::GpuError("no EGL display")), printed), 3);
  EXPECT_EQ(printed, "intent: error: cannot run here: no EGL display\n");
  EXPECT_EQ(report(std::make_exception_ptr(std::logic_error("oops")), printed), 4);
  EXPECT_EQ(printed, "intent: error: internal error (please report it): oops\n");
}

}  // namespace
}  // namespace intent::app
