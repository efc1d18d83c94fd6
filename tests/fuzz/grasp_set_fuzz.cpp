// libFuzzer target for the grasp-set reader (app/grasp_set_reader.cpp): any input must either
// read into a grasp set or fail with app::InputError - no crash, no other exception, no hang, no
// leak. The scene offers what the shipped tasks offer: both hands of the shipped human (its rig
// file's finger keys, limits and postures) and the arm6 robot's gripper.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/diagnostic.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/rig_file.hpp"
#include "app/urdf.hpp"

namespace {

const intent::app::GraspEffectorCatalogue& scene() {
  static const intent::app::RigFile rig =
      intent::app::readRigFile(INTENT_SOURCE_DIR "/assets/human/human.rig.yaml");
  static const intent::app::UrdfRobot robot =
      intent::app::parseUrdfFile(INTENT_SOURCE_DIR "/assets/robots/arm6/arm6.urdf");
  static const intent::app::GraspEffectorCatalogue catalogue = [] {
    intent::app::GraspEffectorCatalogue c;
    c.arms["left_hand"].push_back(intent::app::humanHandArm("human", "left", &rig));
    c.arms["right_hand"].push_back(intent::app::humanHandArm("human", "right", &rig));
    c.arms["gripper"].push_back(intent::app::robotGripperArm("robot", robot));
    return c;
  }();
  return catalogue;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto& catalogue = scene();
  try {
    (void)intent::app::parseGraspSet(text, "fuzz.grasps.yaml", catalogue);
  } catch (const intent::app::InputError& error) {
    (void)error.format();
  }
  return 0;
}
