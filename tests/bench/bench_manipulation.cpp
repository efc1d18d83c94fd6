// bench_manipulation: `intent plan` without the file I/O, on every shipped scenario of
// assets/tasks and seeds 1..N (issue 10 "build/bench_manipulation"). The scenes are compiled
// and built through app/planning_world exactly as `intent plan` builds them. One JSON line per
// (scenario, seed): success, the failed stage's message, planning time split into object path /
// layer search / transit paths, regrasps, layers, collision checks and IK calls; then one
// summary line per scenario (success rate, median time). The peer the issue names is the
// paper's own figure (3 minutes for glasses_on_head, 3.5 for chess_box), printed beside the
// median; the exhaustive fewest-regrasps search is not written yet (docs/manipulation.md).
// Usage: bench_manipulation [SEEDS] [TIME_LIMIT_S] [SCENARIO...] (defaults 20, 30, all).
//
// How cost grows (issue 10): bench_manipulation --scaling [SEEDS] [TIME_LIMIT_S] plans
// glasses_on_head with grasp sets of 50, 100 and 200 grasps (those smaller than the shipped
// set) and the whole shipped set (every k-th grasp of the file, both hands kept), and with
// object lattices of 50, 100 and 200 positions along the longest side of the lattice box (the
// start and goal positions +- the workspace margin, measured on the default plan); one JSON
// line per (size, seed) and a summary line per size.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "app/loaded_shot.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/manipulation/manipulation_planner.hpp"

using namespace intent;

namespace {

// A JSON string literal of s (quotes and backslashes escaped, control characters dropped).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One planning run with seed `seed` and the time limit (and, when > 0, the lattice cell).
planner::ManipulationPlan planWithSeed(const planner::ManipulationProblem& problem, int seed,
                                       double time_limit_s, double cell_m = 0) {
  planner::ManipulationSettings settings;
  settings.seed = static_cast<std::uint64_t>(seed);
  settings.time_limit_s = time_limit_s;
  if (cell_m > 0) settings.object_path.cell_m = cell_m;
  return planner::planManipulation(problem, settings);
}

// The plan's first and last pose of object 0 (the default plan of the scaling runs).
std::pair<Eigen::Vector3d, Eigen::Vector3d> objectEnds(const planner::ManipulationPlan& plan) {
  const auto& first = plan.segments.front().path.front().world_from_object.front();
  const auto& last = plan.segments.back().path.back().world_from_object.front();
  return {first.translation(), last.translation()};
}

// Every k-th grasp of the set so that `count` remain (ids renumbered 0, 1, ...).
planner::GraspSet subset(const planner::GraspSet& set, int count) {
  planner::GraspSet out = set;
  out.grasps.clear();
  const int n = static_cast<int>(set.grasps.size());
  for (int i = 0; i < count && i < n; ++i) {
    planner::Grasp g = set.grasps[static_cast<std::size_t>(i * n / count)];
    g.id = static_cast<int>(out.grasps.size());
    out.grasps.push_back(g);
  }
  return out;
}

int scaling(int seeds, double time_limit_s) {
  const std::filesystem::path script =
      std::filesystem::path(INTENT_SOURCE_DIR) / "assets/tasks/glasses_on_head.yaml";
  const app::LoadedShot loaded = app::loadShot(app::compileTaskScript(script));
  const planner::ManipulationProblem shipped = app::buildManipulationProblem(loaded);
  const int object = shipped.tasks.front().object;
  const int all = static_cast<int>(shipped.objects[object].grasps.grasps.size());
  // The lattice box of the default settings, from the default plan's start and end.
  planner::ManipulationSettings defaults;
  defaults.time_limit_s = time_limit_s;
  const planner::ManipulationPlan reference = planner::planManipulation(shipped, defaults);
  if (!reference.status.ok()) {
    std::printf("{\"bench\":\"manipulation_scaling\",\"error\":%s}\n",
                quoted(reference.status.message).c_str());
    return 1;
  }
  const auto [start, end] = objectEnds(reference);
  const double side =
      (end - start).cwiseAbs().maxCoeff() + 2 * defaults.object_path.workspace_margin_m;
  struct Case {
    int grasps;
    int grid;  // positions along the box's longest side; 0: the default cell
  };
  std::vector<Case> cases;
  for (int g : {50, 100, 200})
    if (g < all) cases.push_back({g, 0});
  cases.push_back({all, 0});
  for (int n : {50, 100, 200}) cases.push_back({all, n});
  for (const Case& c : cases) {
    planner::ManipulationProblem problem = shipped;
    problem.objects[object].grasps = subset(shipped.objects[object].grasps, c.grasps);
    int solved = 0;
    std::vector<double> times;
    double cell = defaults.object_path.cell_m;
    if (c.grid > 0) cell = side / c.grid;
    for (int seed = 1; seed <= seeds; ++seed) {
      const planner::ManipulationPlan plan = planWithSeed(problem, seed, time_limit_s, cell);
      const planner::PlanStats& s = plan.stats;
      solved += plan.status.ok() ? 1 : 0;
      times.push_back(s.total_s);
      std::printf(
          "{\"bench\":\"manipulation_scaling\",\"scenario\":\"glasses_on_head\",\"grasps\":%d,"
          "\"grid\":%d,\"cell_m\":%.4f,\"box_side_m\":%.3f,\"seed\":%d,\"success\":%s,"
          "\"message\":%s,\"time_s\":%.4f,\"object_path_s\":%.4f,\"layer_search_s\":%.4f,"
          "\"transit_s\":%.4f,\"regrasps\":%d,\"collision_checks\":%lld,\"ik_calls\":%lld}\n",
          c.grasps, c.grid > 0 ? c.grid : static_cast<int>(std::lround(side / cell)), cell, side,
          seed, plan.status.ok() ? "true" : "false",
          quoted(plan.status.ok() ? "" : plan.status.message).c_str(), s.total_s,
          s.object_path_s, s.layer_search_s, s.transit_s, s.regrasps,
          static_cast<long long>(s.collision_checks), static_cast<long long>(s.ik_calls));
      std::fflush(stdout);
    }
    std::printf(
        "{\"bench\":\"manipulation_scaling_summary\",\"grasps\":%d,\"grid\":%d,\"cell_m\":%.4f,"
        "\"seeds\":%d,\"success_rate\":%.3f,\"median_time_s\":%.4f}\n",
        c.grasps, c.grid > 0 ? c.grid : static_cast<int>(std::lround(side / cell)), cell, seeds,
        static_cast<double>(solved) / seeds, median(times));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // One JSON line per result on stdout: OMPL's own messages (RRTConnect's "Created N states")
  // only with BENCH_OMPL_LOG set, as in bench_planner.
  ompl::msg::setLogLevel(std::getenv("BENCH_OMPL_LOG") ? ompl::msg::LOG_DEBUG
                                                       : ompl::msg::LOG_NONE);
  if (argc > 1 && std::string(argv[1]) == "--scaling")
    return scaling(argc > 2 ? std::max(1, std::atoi(argv[2])) : 5,
                   argc > 3 ? std::atof(argv[3]) : 60.0);
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const double time_limit_s = argc > 2 ? std::atof(argv[2]) : 30.0;
  std::vector<std::string> scenarios;
  for (int i = 3; i < argc; ++i) scenarios.push_back(argv[i]);
  if (scenarios.empty())
    scenarios = {"place_glasses", "glasses_on_head", "chess_box",
                 "bar_swap",      "give_mug",        "two_objects"};
  const std::filesystem::path tasks = std::filesystem::path(INTENT_SOURCE_DIR) / "assets/tasks";
  for (const std::string& name : scenarios) {
    const app::LoadedShot loaded = app::loadShot(app::compileTaskScript(tasks / (name + ".yaml")));
    const planner::ManipulationProblem problem = app::buildManipulationProblem(loaded);
    int solved = 0;
    std::vector<double> times;
    for (int seed = 1; seed <= seeds; ++seed) {
      const planner::ManipulationPlan plan = planWithSeed(problem, seed, time_limit_s);
      const planner::PlanStats& s = plan.stats;
      solved += plan.status.ok() ? 1 : 0;
      times.push_back(s.total_s);
      std::printf(
          "{\"bench\":\"manipulation\",\"scenario\":\"%s\",\"seed\":%d,\"success\":%s,"
          "\"message\":%s,\"time_s\":%.4f,\"object_path_s\":%.4f,\"layer_search_s\":%.4f,"
          "\"transit_s\":%.4f,\"regrasps\":%d,\"layers\":%d,\"segments\":%zu,"
          "\"collision_checks\":%lld,\"ik_calls\":%lld,\"transit_plans\":%lld,"
          "\"pregrasp_fallbacks\":%lld}\n",
          name.c_str(), seed, plan.status.ok() ? "true" : "false",
          quoted(plan.status.ok() ? "" : plan.status.message).c_str(), s.total_s, s.object_path_s,
          s.layer_search_s, s.transit_s, s.regrasps, s.layers, plan.segments.size(),
          static_cast<long long>(s.collision_checks), static_cast<long long>(s.ik_calls),
          static_cast<long long>(s.transit_plans), static_cast<long long>(s.pregrasp_fallbacks));
      std::fflush(stdout);
    }
    const double paper_s = name == "glasses_on_head" ? 180.0 : name == "chess_box" ? 210.0 : 0.0;
    std::printf(
        "{\"bench\":\"manipulation_summary\",\"scenario\":\"%s\",\"seeds\":%d,\"success_rate\":%.3f,"
        "\"median_time_s\":%.4f,\"time_limit_s\":%.1f,\"paper_time_s\":%s}\n",
        name.c_str(), seeds, static_cast<double>(solved) / seeds, median(times), time_limit_s,
        paper_s > 0 ? std::to_string(paper_s).c_str() : "null");
    std::fflush(stdout);
  }
  return 0;
}
