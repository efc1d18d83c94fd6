#pragma once
// The task-script compiler: YAML (docs/task-scripts.md) -> Shot, the plain values that the
// planner and the engine consume. The one place that reads task scripts; it validates them
// completely (syntax, names, files, types, units, ranges) and throws InputError at the first
// problem, located at the YAML node that caused it.

#include <filesystem>
#include <string>
#include <string_view>

#include "app/shot.hpp"

namespace intent::app {

// Compiles the script at `script`. Relative paths inside it are resolved against its folder;
// errors name files as the caller spelt them (relative stays relative). Throws InputError.
Shot compileTaskScript(const std::filesystem::path& script);

// Compiles YAML text as if it had been read from `script` (whose folder resolves relative
// paths; the file itself need not exist). For tests and the fuzzer. Throws InputError.
Shot compileTaskScriptText(std::string_view yaml_text, const std::filesystem::path& script);

// The verb as it is written in a sentence ("put", "pick up", ...).
const char* toString(TaskVerb verb);

}  // namespace intent::app
