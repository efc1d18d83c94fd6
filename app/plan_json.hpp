#pragma once
// plan.json (docs/plan-format.md): the manipulation plan as a human-readable JSON report that
// `intent plan` writes and `intent render/export --plan` read back. Writing is deterministic:
// the same plan gives the same bytes (keys in a fixed order, doubles in their shortest
// round-trip form), so the same task and seed give the same file. Wall-clock planning times
// are the one non-reproducible quantity; they are written only when asked for.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planner/manipulation/plan.hpp"
#include "planner/motion/motion.hpp"

namespace intent::app {

// What goes into plan.json beside the plan itself.
struct PlanJsonOptions {
  std::string shot;                           // the task script's name (Shot::name)
  std::vector<planner::TimedSegment> timing;  // per segment start/duration; empty = untimed
  // Grasps and releases on the clock (time_s and frame per plan event); empty = untimed.
  std::vector<planner::TimedEvent> events;
  bool planning_times = false;                // write PlanStats' wall-clock times [s]
};

// A plan read back from plan.json, with what was written beside it.
struct PlanJsonFile {
  planner::ManipulationPlan plan;
  PlanJsonOptions options;  // shot name, timing (if written), whether times were written
};

// The plan as plan.json text (ends with a newline).
std::string planToJson(const planner::ManipulationPlan& plan, const PlanJsonOptions& options);

// Parses plan.json text; `file` names it in messages. Throws InputError
// ("FILE:LINE:COL: error: ...") naming the bad field and what was expected.
PlanJsonFile planFromJson(const std::string& text, const std::string& file);

// Writes plan.json atomically (temporary file + rename).
void writePlanJson(const std::filesystem::path& file, const planner::ManipulationPlan& plan,
                   const PlanJsonOptions& options);

// Reads and parses a plan.json file. Throws InputError.
PlanJsonFile readPlanJson(const std::filesystem::path& file);

// The StatusCode spelt by planner::toString(StatusCode), or std::nullopt.
std::optional<planner::StatusCode> statusCodeFromString(const std::string& name);

}  // namespace intent::app
