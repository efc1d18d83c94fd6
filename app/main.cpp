// The `intent` command (docs/cli.md): argv -> app::runCli -> exit status.
#include <string>
#include <vector>

#include "engine/media/atomic_file.hpp"
#include "app/cli.hpp"

int main(int argc, char** argv) {
  intent::engine::removeTemporariesOnInterrupt();
  const std::vector<std::string> args(argv + 1, argv + argc);
  intent::app::Console console = intent::app::Console::forProcess(intent::app::Verbosity::kNormal);
  return static_cast<int>(intent::app::runCli(args, console));
}
