#include "app/shot_motion.hpp"

#include <stdexcept>

#include "app/diagnostic.hpp"
#include "app/plan_command.hpp"
#include "app/plan_json.hpp"
#include "app/planning_world.hpp"
#include "app/task_script.hpp"
#include "planner/motion/timed_plan.hpp"

namespace intent::app {

namespace {

// A plan.json must describe this script's problem: same mechanisms (names, joint counts),
// same objects, every waypoint of the right size. Anything else is a plan of another script.
void checkPlanFits(const planner::ManipulationPlan& plan,
                   const planner::ManipulationProblem& problem, const std::string& file) {
  const auto fail = [&](const std::string& what) {
    throw InputError({file, 0, 0},
                     "this plan does not belong to the task script: " + what +
                         " (re-run 'intent plan' on the script)");
  };
  if (plan.mechanisms.size() != problem.actors.size())
    fail("it has " + std::to_string(plan.mechanisms.size()) + " mechanisms, the script " +
         std::to_string(problem.actors.size()));
  std::vector<int> dof(problem.actors.size());
  for (size_t m = 0; m < problem.actors.size(); ++m) {
    const planner::ActorModel& actor = problem.actors[m];
    if (plan.mechanisms[m].name != actor.info.name)
      fail("mechanism " + std::to_string(m) + " is '" + plan.mechanisms[m].name + "', not '" +
           actor.info.name + "'");
    dof[m] = actor.human ? actor.human->tree().dof() : actor.robot_tree->dof();
  }
  if (plan.objects.size() != problem.objects.size())
    fail("it has " + std::to_string(plan.objects.size()) + " objects, the script " +
         std::to_string(problem.objects.size()));
  for (size_t o = 0; o < problem.objects.size(); ++o)
    if (plan.objects[o] != problem.objects[o].name)
      fail("object " + std::to_string(o) + " is '" + plan.objects[o] + "', not '" +
           problem.objects[o].name + "'");
  for (size_t s = 0; s < plan.segments.size(); ++s)
    for (const planner::PlanWaypoint& w : plan.segments[s].path) {
      if (w.mechanism_q.size() != dof.size() || w.world_from_object.size() != plan.objects.size())
        fail("segment " + std::to_string(s) + " has a waypoint of another size");
      for (size_t m = 0; m < dof.size(); ++m)
        if (w.mechanism_q[m].size() != dof[m])
          fail("segment " + std::to_string(s) + " gives '" + plan.mechanisms[m].name + "' " +
               std::to_string(w.mechanism_q[m].size()) + " joint values, it has " +
               std::to_string(dof[m]));
    }
}

}  // namespace

planner::TimingSettings timingSettingsFor(const Shot& shot,
                                          const planner::ManipulationProblem& problem) {
  planner::TimingSettings timing = shot.timing;  // the script's `timing:` over the defaults
  timing.fps = shot.fps;
  timing.object_width_m = planner::objectWidths(problem);
  return timing;
}

ShotMotion buildShotMotion(const ShotMotionRequest& request,
                           const std::function<void(const std::string&)>& on_stage) {
  const auto stage = [&](const char* name) {
    if (on_stage) on_stage(name);
  };
  ShotMotion out;
  if (request.plan_file.empty()) {
    PlannedShot planned = planShot(request.script, request.seed, request.time_limit_s,
                                   [&](const std::string& name) {
                                     if (name != "time" && on_stage) on_stage(name);
                                   });
    out.loaded = std::move(planned.loaded);
    out.problem = std::move(planned.problem);
    out.plan = std::move(planned.plan);
  } else {
    stage("compile");
    Shot shot = compileTaskScript(request.script);
    stage("load assets");
    out.loaded = loadShot(std::move(shot));
    stage("build the planning world");
    out.problem = buildManipulationProblem(out.loaded);
    stage("read the plan");
    out.plan = readPlanJson(request.plan_file).plan;
    checkPlanFits(out.plan, out.problem, request.plan_file.string());
  }
  if (request.fps) out.loaded.shot.fps = *request.fps;
  if (!out.plan.status.ok()) return out;

  stage("time");
  try {
    out.motion = planner::timePlan(out.plan, planner::kinematicsOf(out.problem),
                                   timingSettingsFor(out.loaded.shot, out.problem));
  } catch (const std::invalid_argument& e) {
    if (request.plan_file.empty()) throw std::logic_error(std::string("timing: ") + e.what());
    throw InputError({request.plan_file.string(), 0, 0},
                     std::string("the plan cannot be timed: ") + e.what());
  }
  stage("bind");
  out.scene = loadShotScene(out.loaded);  // the assets read once, by loadShot
  out.humans = humanBindings(out.loaded);
  out.animation = bindMotion(out.scene, out.humans, out.problem, out.motion);
  return out;
}

}  // namespace intent::app
