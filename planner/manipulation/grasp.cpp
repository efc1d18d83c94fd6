#include "planner/manipulation/grasp.hpp"

namespace intent::planner {

const char* toString(GraspClass grasp_class) {
  switch (grasp_class) {
    case GraspClass::kOneArm: return "one_arm";
    case GraspClass::kTwoArm: return "two_arm";
    case GraspClass::kThreeArm: return "three_arm";
  }
  return "unknown";
}

}  // namespace intent::planner
