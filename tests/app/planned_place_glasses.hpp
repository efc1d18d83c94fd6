#pragma once
// The shipped task that plans end to end (place_glasses), planned, timed and bound in-process
// through app/shot_motion once per test process (each TEST runs in its own process under ctest).

#include <string>

#include "app/shot_motion.hpp"

namespace intent::testing {

inline const std::string kPlaceGlassesTask =
    std::string(INTENT_SOURCE_DIR) + "/assets/tasks/place_glasses.yaml";

inline const app::ShotMotion& placeGlasses() {
  static const app::ShotMotion shot = [] {
    app::ShotMotionRequest request;
    request.script = kPlaceGlassesTask;
    return app::buildShotMotion(request);
  }();
  return shot;
}

}  // namespace intent::testing
