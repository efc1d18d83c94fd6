#pragma once
// A timed motion (DESIGN.md "motion"): the manipulation plan with time, sampled at the shot's
// frame rate. Frame f (numbered from 1) is at t = (f - 1) / fps. Every sample holds every
// joint of every mechanism and every object's pose, so binding (app/) and the plan validator
// need nothing else. Plain values.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "planner/manipulation/plan.hpp"

namespace intent::planner {

// One segment's place on the shot's clock.
struct TimedSegment {
  int segment = -1;              // index into ManipulationPlan::segments
  double start_s = 0;            // when it starts
  double duration_s = 0;         // how long it lasts
  double motion_start_s = 0;     // when its arms start moving (after fingers open, if they do)
  double motion_duration_s = 0;  // how long the arms move (before fingers close, if they do)
};

// A grasp or release on the clock.
struct TimedEvent {
  PlanEvent event;    // what happens
  double time_s = 0;  // when
  int frame = 1;      // the first frame at or after time_s (1-based)
};

// The sampled motion of a shot.
struct Motion {
  double fps = 24;                     // samples per second
  std::vector<double> times_s;         // times_s[i] = i / fps, i = 0 .. frameCount()-1
  std::vector<PlanWaypoint> samples;   // one whole-scene configuration per time
  std::vector<TimedSegment> segments;  // the plan's segments on the clock
  std::vector<TimedEvent> events;      // grasps and releases on the clock
  double duration_s = 0;               // end of the last segment

  // Number of frames (samples).
  int frameCount() const { return static_cast<int>(samples.size()); }
};

}  // namespace intent::planner
