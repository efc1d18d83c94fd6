#include "planner/manipulation/plan.hpp"

namespace intent::planner {

const char* toString(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::kTransit: return "transit";
    case SegmentKind::kTransfer: return "transfer";
    case SegmentKind::kRegrasp: return "regrasp";
    case SegmentKind::kHandOver: return "hand_over";
  }
  return "unknown";
}

}  // namespace intent::planner
