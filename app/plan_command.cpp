#include "app/plan_command.hpp"

#include <ompl/util/Console.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <system_error>

#include "app/diagnostic.hpp"
#include "app/did_you_mean.hpp"
#include "app/plan_json.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/manipulation/manipulation_planner.hpp"
#include "planner/motion/timed_plan.hpp"

namespace intent::app {

namespace fs = std::filesystem;

const char* const kPlanHelp =
    "usage: intent plan TASK.yaml [-o plan.json] [--seed N] [--time-limit SECONDS] [--timings]\n"
    "                             [-q] [-v]\n"
    "\n"
    "Validates TASK.yaml as 'intent check' does, plans every task of the script (grasps,\n"
    "regrasps, transit and transfer motions of every arm) and writes the plan as JSON\n"
    "(docs/plan-format.md). The same script and seed give the same file, byte for byte.\n"
    "\n"
    "  -o, --output FILE     where to write the plan; default plan.json\n"
    "  --seed N              the planner's random seed (0 .. 2^64-1); default 1\n"
    "  --time-limit SECONDS  give up planning after this long (exit 1); default 60\n"
    "  --timings             also record the wall-clock planning time of each stage (the one\n"
    "                        part of the file that differs between runs)\n"
    "\n"
    "exit status: 0 planned and written; 1 no solution (the failed stage is named; nothing\n"
    "written); 2 invalid input (nothing written).\n";

namespace {

[[noreturn]] void usageError(const std::string& message) {
  throw InputError({}, message);
}

// The parsed command line.
struct PlanRequest {
  fs::path script;
  fs::path output = "plan.json";
  std::uint64_t seed = 1;
  double time_limit_s = 60.0;
  bool planning_times = false;
  bool help = false;
};

PlanRequest parsePlanArguments(const std::vector<std::string>& args) {
  PlanRequest request;
  const std::vector<std::string> options = {"--output", "--seed",  "--time-limit", "--timings",
                                            "--help",   "--quiet", "--verbose"};
  bool have_script = false;
  std::map<std::string, bool> seen;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    if (arg == "-h" || arg == "--help") {
      request.help = true;
      continue;
    }
    if (arg == "-q" || arg == "--quiet" || arg == "-v" || arg == "--verbose") continue;
    if (arg == "--timings") {
      request.planning_times = true;
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-') {
      bool inline_value = false;
      if (const size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        inline_value = true;
      }
      if (arg == "-o") arg = "--output";
      if (arg != "--output" && arg != "--seed" && arg != "--time-limit")
        usageError("unknown option '" + arg + "' for 'intent plan'" + didYouMean(arg, options) +
                   "; see 'intent plan --help'");
      if (!inline_value) {
        if (i + 1 >= args.size()) usageError("option '" + arg + "' needs a value");
        value = args[++i];
      }
      if (seen[arg]) usageError("option '" + arg + "' is given twice");
      seen[arg] = true;
      if (arg == "--output") {
        if (value.empty()) usageError("the output file (-o) is empty");
        request.output = value;
      } else if (arg == "--seed") {
        const auto [end, ec] =
            std::from_chars(value.data(), value.data() + value.size(), request.seed);
        if (value.empty() || ec != std::errc() || end != value.data() + value.size())
          usageError("--seed '" + value + "' must be a whole number from 0 to 2^64-1");
      } else {
        char* end = nullptr;
        const double limit = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(limit) ||
            limit <= 0 || limit > 86400)
          usageError("--time-limit '" + value +
                     "' must be a number of seconds above 0 and at most 86400 (a day)");
        request.time_limit_s = limit;
      }
      continue;
    }
    if (have_script) usageError("'intent plan' takes one task script, got '" + arg + "' as well");
    request.script = arg;
    have_script = true;
  }
  if (!have_script && !request.help)
    usageError("'intent plan' needs a task script; see 'intent plan --help'");
  return request;
}

// The output file's folder must exist and be writable before planning starts.
void checkOutputFile(const fs::path& output) {
  std::error_code ec;
  if (fs::is_directory(output, ec))
    usageError("output '" + output.string() + "' is a folder; give a file name (plan.json)");
  const fs::path folder = fs::absolute(output, ec).parent_path();
  if (!fs::is_directory(folder, ec))
    usageError("output '" + output.string() + "': the folder '" + folder.string() +
               "' does not exist");
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

}  // namespace

PlannedShot planShot(const fs::path& script, std::uint64_t seed, double time_limit_s,
                     const std::function<void(const std::string&)>& on_stage) {
  auto stage = [&](const char* name) {
    if (on_stage) on_stage(name);
  };
  // OMPL logs to stdout by default; the app decides what is printed.
  ompl::msg::noOutputHandler();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

  PlannedShot planned;
  stage("compile");
  Shot shot = compileTaskScript(script);
  stage("load assets");
  planned.loaded = loadShot(std::move(shot));
  stage("build the planning world");
  planned.problem = buildManipulationProblem(planned.loaded);
  stage("plan");
  planner::ManipulationSettings settings;
  settings.seed = seed;
  settings.time_limit_s = time_limit_s;
  try {
    planned.plan = planner::planManipulation(planned.problem, settings);
  } catch (const std::invalid_argument& e) {
    // The problem came from a validated script: a malformed one is our bug.
    throw std::logic_error(std::string("the planning world is malformed: ") + e.what());
  }
  if (planned.plan.status.ok()) {
    stage("time");
    planner::TimingSettings timing = planned.loaded.shot.timing;  // the script's `timing:`
    timing.fps = planned.loaded.shot.fps;
    // The objects' Fitts widths, as timePlan(plan, problem, ...) takes them for render/export.
    timing.object_width_m = planner::objectWidths(planned.problem);
    const planner::TimedPlan timed(planned.plan, planner::kinematicsOf(planned.problem), timing);
    planned.timing = timed.segments();
    planned.events = timed.events(timing.fps);
  }
  return planned;
}

ExitCode runPlanCommand(const std::vector<std::string>& args, Console& console) {
  const PlanRequest request = parsePlanArguments(args);
  if (request.help) {
    console.result(kPlanHelp);
    return ExitCode::kSuccess;
  }
  checkOutputFile(request.output);

  const std::vector<std::string> stages = {"compile", "load assets", "build the planning world",
                                           "plan", "time"};
  Progress progress(console, "plan", static_cast<int>(stages.size()));
  int done = 0;
  const auto start = std::chrono::steady_clock::now();
  const PlannedShot planned =
      planShot(request.script, request.seed, request.time_limit_s, [&](const std::string& name) {
        console.detail("intent: " + name);
        progress.update(done++);
      });
  progress.update(static_cast<int>(stages.size()));
  progress.finish();
  for (const std::string& line : terminalNotes(planned.loaded)) console.error(line);
  const planner::ManipulationPlan& plan = planned.plan;
  const planner::PlanStats& stats = plan.stats;
  console.detail("intent: planning took " + seconds(stats.total_s) + " (object path " +
                 seconds(stats.object_path_s) + ", layer search " + seconds(stats.layer_search_s) +
                 ", transit " + seconds(stats.transit_s) + "); " +
                 std::to_string(stats.collision_checks) + " collision checks, " +
                 std::to_string(stats.ik_calls) + " IK calls");
  if (!plan.status.ok()) {
    console.error(request.script.string() + ": error: no solution: " + plan.status.message);
    return exitCodeFor(plan.status.code);
  }
  PlanJsonOptions options;
  options.shot = planned.loaded.shot.name;
  options.timing = planned.timing;
  options.events = planned.events;
  options.planning_times = request.planning_times;
  writePlanJson(request.output, plan, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double duration = 0;
  for (const planner::TimedSegment& t : planned.timing)
    duration = std::max(duration, t.start_s + t.duration_s);
  console.result("intent: planned " + std::to_string(plan.segments.size()) + " segments, " +
                 std::to_string(stats.regrasps) + " regrasps, " + seconds(duration) +
                 " of motion, in " + seconds(wall) + "; wrote " + request.output.string());
  return ExitCode::kSuccess;
}

}  // namespace intent::app
