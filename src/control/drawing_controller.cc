#include "control/drawing_controller.h"

namespace baxter {

const char* statusName(ControlStatus status) {
  switch (status) {
    case ControlStatus::kOk:
      return "ok";
    case ControlStatus::kPenForceLimit:
      return "pen_force_limit";
    case ControlStatus::kNonFiniteValue:
      return "non_finite_value";
    case ControlStatus::kJointLimit:
      return "joint_limit";
    case ControlStatus::kUnreachable:
      return "unreachable";
  }
  return "unknown";
}

}  // namespace baxter
