#pragma once
// A synthetic rehearsal motion for a shot: every actor and object moves in a smooth,
// deterministic cycle - the humanoid's arms raise and bend and its fingers curl, the swivel
// chair (and the person on it) turns, robot joints sweep, objects lift and come back. It
// exercises the whole render path (skinning, moving shadows, transparency, framing over all
// frames) before the planner's motion exists; `intent render --synthetic SECONDS` draws it.
// It is not a plan: nothing here avoids collisions or reaches a goal.

#include "app/shot.hpp"
#include "app/shot_scene.hpp"
#include "engine/animation/animation.hpp"

namespace intent::app {

// round(duration_s x fps) frames (at least 1) at `fps`; frame f is at t = (f - 1) / fps and
// the cycle starts and ends at the rest pose (it spans duration_s).
engine::Animation syntheticAnimation(const Shot& shot, const ShotScene& scene, double duration_s,
                                     double fps);

}  // namespace intent::app
