#pragma once
// `intent plan TASK.yaml [-o plan.json] [--seed N] [--time-limit S]` (docs/cli.md): compiles the
// script, loads its assets once, builds the manipulation problem, runs the manipulation
// planner and writes plan.json (docs/plan-format.md). The app-level API below is what the
// command and the scenario tests share.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/loaded_shot.hpp"
#include "planner/manipulation/plan.hpp"
#include "planner/manipulation/problem.hpp"
#include "planner/motion/motion.hpp"

namespace intent::app {

// A planned shot: the loaded scene, its problem and the plan (successful or not).
struct PlannedShot {
  LoadedShot loaded;
  planner::ManipulationProblem problem;
  planner::ManipulationPlan plan;
  std::vector<planner::TimedSegment> timing;  // the segments on the shot's clock (success only)
  std::vector<planner::TimedEvent> events;    // grasps/releases on that clock, at its fps
};

// Compiles `script`, loads it, builds the problem and plans it with `seed` within
// `time_limit_s`. Throws InputError for bad input; planning failures are in plan.status.
// `on_stage` (optional) is told each stage's name as it starts.
PlannedShot planShot(const std::filesystem::path& script, std::uint64_t seed, double time_limit_s,
                     const std::function<void(const std::string&)>& on_stage = {});

// The command's help text.
extern const char* const kPlanHelp;

// Runs `intent plan` with the arguments after the command word: exit 0 and plan.json written
// on success; 1 with the failed stage named when the task has no solution within the limit
// (nothing written); 2 for invalid input (nothing written). Throws InputError for bad input.
ExitCode runPlanCommand(const std::vector<std::string>& args, Console& console);

}  // namespace intent::app
