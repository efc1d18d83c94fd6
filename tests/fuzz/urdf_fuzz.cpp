// libFuzzer target for the URDF reader (app/urdf.cpp, on urdfdom): any input must either parse
// into a robot whose kinematic tree can be built, or fail with app::InputError - no crash, no
// other exception, no hang, no leak. Mesh paths resolve against assets/robots/arm6/, so inputs
// derived from the shipped robot reach its real meshes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/diagnostic.hpp"
#include "app/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const intent::app::UrdfRobot robot =
        intent::app::parseUrdfString(xml, "fuzz.urdf", INTENT_SOURCE_DIR "/assets/robots/arm6");
    (void)intent::app::toKinematicTree(robot);
  } catch (const intent::app::InputError& error) {
    (void)error.format();
  }
  return 0;
}
