#include "planner/common/status.hpp"

namespace intent::planner {

const char* toString(StatusCode code) {
  switch (code) {
    case StatusCode::kSuccess:
      return "success";
    case StatusCode::kTimeout:
      return "timeout";
    case StatusCode::kNoSolution:
      return "no solution";
    case StatusCode::kInvalidInput:
      return "invalid input";
    case StatusCode::kStartInCollision:
      return "start in collision";
    case StatusCode::kGoalInCollision:
      return "goal in collision";
    case StatusCode::kUnreachable:
      return "unreachable";
    case StatusCode::kJointLimits:
      return "joint limits";
  }
  return "unknown";
}

}  // namespace intent::planner
