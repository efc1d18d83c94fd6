#pragma once
// The export tests' shipped task that plans end to end (place_glasses): planned once per test
// process with the real `intent plan` into plan.json, exported with the real `intent export
// --plan`, and Intent's own Motion/Animation rebuilt in-process from the same plan.json
// (app/shot_motion) to compare the files against.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/shot_motion.hpp"
#include "tests/app/run_intent.hpp"

namespace intent::testing {

inline const std::filesystem::path kPlannedTask =
    std::filesystem::path(INTENT_SOURCE_DIR) / "assets" / "tasks" / "place_glasses.yaml";

struct PlannedTask {
  std::filesystem::path dir;   // scratch folder of this process
  std::filesystem::path plan;  // dir/plan.json
  app::ShotMotion motion;      // the same plan, timed and bound in-process
  std::string error;           // why planning failed ("" = it worked)
};

inline const PlannedTask& plannedTask() {
  static const PlannedTask task = [] {
    PlannedTask t;
    t.dir = std::filesystem::temp_directory_path() /
            ("intent_planned_export_" + std::to_string(getpid()));
    std::filesystem::remove_all(t.dir);
    std::filesystem::create_directories(t.dir);
    t.plan = t.dir / "plan.json";
    const auto run =
        app::testing::runIntent({"plan", kPlannedTask.string(), "-o", t.plan.string(), "-q"});
    if (run.exit_code != 0) {
      t.error = "intent plan failed (" + std::to_string(run.exit_code) + "): " + run.err;
      return t;
    }
    app::ShotMotionRequest request;
    request.script = kPlannedTask;
    request.plan_file = t.plan;
    t.motion = app::buildShotMotion(request);
    return t;
  }();
  return task;
}

// `intent export TASK --plan plan.json -o dir/NAME EXTRA...`; returns the file ("" on failure,
// with a test failure naming the error).
inline std::string exportPlanned(const std::string& name,
                                 const std::vector<std::string>& extra = {}) {
  const PlannedTask& t = plannedTask();
  if (!t.error.empty()) {
    ADD_FAILURE() << t.error;
    return "";
  }
  const std::filesystem::path file = t.dir / name;
  std::vector<std::string> args = {"export", kPlannedTask.string(), "--plan", t.plan.string(),
                                   "-o", file.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto run = app::testing::runIntent(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  if (run.exit_code != 0) return "";
  return file.string();
}

// Six Intent frames (1-based) spread over the whole shot: start, the reach, the carry, the end.
inline std::vector<int> plannedFrames() {
  const int n = plannedTask().motion.animation.frame_count;
  std::vector<int> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(1 + (n - 1) * i / 5);
  return frames;
}

}  // namespace intent::testing
