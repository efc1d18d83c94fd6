// bench_grasps: all feasible grasp assignments at the initial pose of the shipped scenes
// (issue 9 "Grasp assignments"): time, feasible and infeasible counts by reason. The scenes are
// built from assets/tasks through app/planning_world (the planner's input in `intent plan`).
// The peer in the same run: the same enumeration on one thread and split over two threads, each
// with its own CollisionContext (the answers must agree). One JSON line per (scene, threads).
// Usage: bench_grasps [REPEATS [SCENE]] (default 20 repeats, the median time is reported; SCENE
// runs that scene only, e.g. under callgrind, whose instruction counts do not depend on load).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/loaded_shot.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/manipulation/grasp_assignments.hpp"

using namespace intent;
using planner::AssignmentCounts;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Enumerates grasps [begin, end) of the set with every arm choice (as GraspAssigner::enumerate).
int enumerateRange(const planner::GraspAssigner& assigner, planner::CollisionContext& context,
                   const Eigen::Isometry3d& pose, planner::BodyId support, int begin, int end) {
  std::vector<planner::PosedAssignment> out;
  const auto& grasps = assigner.scene().grasps().grasps;
  for (int g = begin; g < end; ++g) {
    const int n = static_cast<int>(grasps[g].effectors.size());
    std::vector<int> index(n, 0), chosen(n);
    bool any = true;
    for (int e = 0; e < n; ++e) any = any && !assigner.armsFor(g, e).empty();
    if (!any) continue;
    while (true) {
      bool distinct = true;
      for (int e = 0; e < n; ++e) {
        chosen[e] = assigner.armsFor(g, e)[index[e]];
        for (int f = 0; f < e; ++f) distinct = distinct && chosen[f] != chosen[e];
      }
      if (distinct)
        assigner.enumerateGrasp(context, pose, g, chosen, out, nullptr, nullptr, support);
      int e = n - 1;
      while (e >= 0 && ++index[e] == static_cast<int>(assigner.armsFor(g, e).size()))
        index[e--] = 0;
      if (e < 0) break;
    }
  }
  return static_cast<int>(out.size());
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  // place_glasses: the glasses on a table within reach (x = 0.62), where the assignments are
  // actually posed and collision-checked; the shipped glasses_on_head and chess_box tables
  // (x = 0.8) put every grasp out of reach today (docs/manipulation.md "Status").
  const std::string only = argc > 2 ? argv[2] : "";
  for (const char* name : {"place_glasses", "glasses_on_head", "chess_box"}) {
    if (!only.empty() && only != name) continue;
    const std::string script = std::string(INTENT_SOURCE_DIR) + "/assets/tasks/" + name + ".yaml";
    const app::LoadedShot loaded = app::loadShot(app::compileTaskScript(script));
    const planner::ManipulationProblem problem = app::buildManipulationProblem(loaded);
    const int object = problem.tasks.front().object;
    const planner::SceneState state = planner::SceneState::initial(problem);
    const planner::ManipulationScene scene(problem, object, state);
    const planner::GraspAssigner assigner(scene);
    const Eigen::Isometry3d pose = problem.objects[object].world_from_object;
    const planner::BodyId support = scene.findBody(problem.objects[object].support);
    // Reasons (one counted run).
    planner::CollisionContext context(scene.world());
    AssignmentCounts counts;
    std::int64_t ik_calls = 0;
    const auto all = assigner.enumerate(context, pose, &counts, &ik_calls, support);
    std::string with;
    for (const auto& [body, n] : counts.collision_with)
      with += (with.empty() ? "" : ", ") + std::string("\"") + body + "\": " + std::to_string(n);
    for (int threads : {1, 2}) {
      std::vector<double> times;
      int feasible = 0;
      const int grasps = static_cast<int>(scene.grasps().grasps.size());
      std::vector<std::unique_ptr<planner::CollisionContext>> contexts;
      for (int t = 0; t < threads; ++t)
        contexts.push_back(std::make_unique<planner::CollisionContext>(scene.world()));
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<int> found(threads, 0);
        std::vector<std::thread> workers;
        for (int t = 0; t < threads; ++t)
          workers.emplace_back([&, t] {
            found[t] = enumerateRange(assigner, *contexts[t], pose, support, grasps * t / threads,
                                      grasps * (t + 1) / threads);
          });
        for (std::thread& w : workers) w.join();
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        feasible = 0;
        for (int f : found) feasible += f;
      }
      std::printf(
          "{\"bench\": \"grasps\", \"scene\": \"%s\", \"threads\": %d, \"grasps\": %d, \"arms\": "
          "%d, "
          "\"candidates\": %d, \"feasible\": %d, \"feasible_check\": %d, \"out_of_reach\": %d, "
          "\"joint_limits\": %d, \"in_collision\": %d, \"arms_collide\": %d, \"collision_with\": "
          "{%s}, \"ik_calls\": %lld, \"median_ms\": %.2f, \"min_ms\": %.2f, \"target_ms\": 20}\n",
          name, threads, counts.grasps, counts.arms, counts.candidates, counts.feasible, feasible,
          counts.out_of_reach, counts.joint_limits, counts.in_collision, counts.arms_collide,
          with.c_str(), static_cast<long long>(ik_calls), 1e3 * median(times),
          1e3 * *std::min_element(times.begin(), times.end()));
      std::fflush(stdout);
    }
    (void)all;
  }
  return 0;
}
