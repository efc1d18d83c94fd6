#pragma once
// The `intent` command line: argument parsing, the commands (check, render), their --help,
// and the exit status (docs/cli.md). main() is a thin wrapper around runCli.

#include <optional>
#include <string>
#include <vector>

#include "app/console.hpp"
#include "app/exit_codes.hpp"

namespace intent::app {

// An inclusive 1-based frame range parsed from "--frames A-B" (or "N" for a single frame).
struct FrameRange {
  int first = 1;
  int last = 1;
};

// Parses "A-B" or "N" (1 <= A <= B <= 1000000); nothing if malformed.
std::optional<FrameRange> parseFrameRange(const std::string& text);

// Parses "WxH" (16..16384 each); nothing if malformed.
std::optional<std::pair<int, int>> parseImageSize(const std::string& text);

// Runs the command `args` (argv without the program name) and returns its exit status.
// Everything is printed through `console`; its verbosity is set from --quiet/--verbose.
ExitCode runCli(const std::vector<std::string>& args, Console& console);

}  // namespace intent::app
