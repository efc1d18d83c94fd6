// make_assets: regenerates every shipped asset under an assets folder (default: the
// repository's assets/). Deterministic: the same build writes the same bytes.
//   make_assets [ASSETS_DIR]
//   make_assets ASSETS_DIR --pictures OUT_DIR   (docs/grasp-sets.md: one picture per family)
#include <cstdio>
#include <string>

#include "assets/src/grasp_pictures.hpp"
#include "assets/src/grasps.hpp"
#include "assets/src/human.hpp"
#include "assets/src/props.hpp"
#include "assets/src/robot.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : INTENT_SOURCE_DIR "/assets";
  std::string report;
  if (argc == 4 && std::string(argv[2]) == "--pictures") {
    const std::string error = intent::assets::writeGraspPictures(argv[1], argv[3], report);
    std::fputs(report.c_str(), stdout);
    if (!error.empty()) std::fprintf(stderr, "make_assets: error: %s\n", error.c_str());
    return error.empty() ? 0 : 1;
  }
  using Step = std::string (*)(const std::string&, std::string&);
  const Step steps[] = {&intent::assets::generateHuman, &intent::assets::generateProps,
                        &intent::assets::generateRobot, &intent::assets::generateGraspSets};
  for (Step step : steps) {
    const std::string error = step(dir, report);
    if (!error.empty()) {
      std::fprintf(stderr, "make_assets: error: %s\n", error.c_str());
      return 1;
    }
  }
  std::fputs(report.c_str(), stdout);
  return 0;
}
