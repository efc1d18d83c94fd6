// Round trip: every shipped example task (assets/tasks/*.yaml) passes `intent check`.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/app/run_intent.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

TEST(ShippedTasks, EveryExampleTaskPassesCheck) {
  const fs::path tasks = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks";
  std::vector<fs::path> scripts;
  if (fs::is_directory(tasks))
    for (const auto& entry : fs::directory_iterator(tasks))
      if (entry.path().extension() == ".yaml") scripts.push_back(entry.path());
  if (scripts.empty()) GTEST_SKIP() << "no assets/tasks/*.yaml yet";
  for (const fs::path& script : scripts) {
    SCOPED_TRACE(script.string());
    const auto result = testing::runIntent({"check", script.string()});
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.err, "");
  }
}

}  // namespace
}  // namespace intent::app
