#pragma once
// `intent export TASK.yaml -o FILE.glb|FILE.gltf|FILE.bvh [--plan plan.json] [--keys baked|sparse]
// [--seed N] [--time-limit S]` (docs/export.md, docs/cli.md): compiles the script, loads its
// scene, takes the plan from --plan or plans it, times it (planner/motion), binds the Motion
// to the shot's instances and writes the file atomically (engine/export). Nothing is written
// on invalid input (exit 2) or when the task has no solution (exit 1).

#include <string>
#include <vector>

#include "app/console.hpp"
#include "app/exit_codes.hpp"

namespace intent::app {

// The command's help text.
extern const char* const kExportHelp;

// Runs `intent export` with the arguments after the command word. Throws InputError for bad input.
ExitCode runExportCommand(const std::vector<std::string>& args, Console& console);

}  // namespace intent::app
