#pragma once
// The pipeline `intent render` and `intent export` share (DESIGN.md "The flow of one shot";
// issues 11, 12): compile the task script, load its assets once, build the planning problem,
// plan it (or read a plan.json from `intent plan`), time the plan at the shot's fps
// (planner/motion) and bind the timed Motion to the rigs (app/bind). The result holds the ONE
// engine::Animation that both the renderer and the exporters consume, so the frames and the
// exported files show the same motion.
//
// Plain function over plain values; the result owns everything it returns.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/bind.hpp"
#include "app/loaded_shot.hpp"
#include "app/shot_scene.hpp"
#include "engine/animation/animation.hpp"
#include "planner/manipulation/plan.hpp"
#include "planner/manipulation/problem.hpp"
#include "planner/motion/motion.hpp"
#include "planner/motion/timing_settings.hpp"

namespace intent::app {

// Where the motion comes from.
struct ShotMotionRequest {
  std::filesystem::path script;     // the task script
  std::filesystem::path plan_file;  // a plan.json of this script; empty = plan now
  std::uint64_t seed = 1;           // planning seed (planning only)
  double time_limit_s = 60;         // planning time limit [s] (planning only)
  std::optional<double> fps;        // overrides the script's fps (timing and the Animation)
};

// A planned (or read), timed and bound shot.
struct ShotMotion {
  LoadedShot loaded;                     // the compiled script (fps overridden) and its assets
  planner::ManipulationProblem problem;  // built from `loaded`
  planner::ManipulationPlan plan;        // plan.status: when not ok, nothing below is filled
  planner::Motion motion;                // the plan timed and sampled at loaded.shot.fps
  ShotScene scene;                       // the renderable instances the Animation indexes
  std::vector<HumanBindingEntry> humans;
  engine::Animation animation;  // bindMotion(scene, humans, problem, motion)
};

// The timing settings of a shot: the script's `timing:` over docs/timing.md's defaults, at the
// shot's fps, with the problem's objects' Fitts target widths (planner::objectWidths).
planner::TimingSettings timingSettingsFor(const Shot& shot,
                                          const planner::ManipulationProblem& problem);

// Runs the pipeline. `on_stage` (optional) is told each stage's name as it starts ("compile",
// "load assets", "build the planning world", "plan" or "read the plan", "time", "bind").
// Throws InputError for bad input: the script, its assets, an unreadable plan.json, or one
// that does not belong to this script (other mechanisms, joints or objects). A plan that
// failed (or a plan.json recording a failure) is returned with its status and no motion.
ShotMotion buildShotMotion(const ShotMotionRequest& request,
                           const std::function<void(const std::string&)>& on_stage = {});

}  // namespace intent::app
