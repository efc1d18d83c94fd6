#pragma once
// One outcome type for every planner stage (kinematics, IK, collision, search,
// manipulation, timing). Outcomes are values; programming errors are exceptions.

#include <string>
#include <utility>

namespace intent::planner {

// What happened. Add codes here (and to toString) rather than inventing per-module enums.
enum class StatusCode {
  kSuccess,           // the request was answered exactly
  kTimeout,           // the termination condition fired before a solution was found
  kNoSolution,        // the search space was exhausted / proven infeasible
  kInvalidInput,      // the request itself is malformed (caller bug or bad data)
  kStartInCollision,  // the start configuration is invalid; message names the bodies
  kGoalInCollision,   // the goal configuration is invalid; message names the bodies
  kUnreachable,       // a pose lies outside the kinematic workspace
  kJointLimits,       // a pose is reachable only outside the joint limits
};

// Short stable name of a code ("success", "timeout", ...), for reports and logs.
const char* toString(StatusCode code);

// A code plus a human-readable message saying which stage failed and why.
struct Status {
  StatusCode code = StatusCode::kSuccess;
  std::string message;

  static Status success() { return {}; }
  static Status failure(StatusCode c, std::string why) { return {c, std::move(why)}; }
  bool ok() const { return code == StatusCode::kSuccess; }
  explicit operator bool() const { return ok(); }
};

}  // namespace intent::planner
