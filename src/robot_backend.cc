#include "robot_backend.h"

namespace baxter {

const char* sideName(ArmSide side) { return side == ArmSide::kLeft ? "left" : "right"; }

const char* modeName(CommandMode mode) {
  switch (mode) {
    case CommandMode::kPosition:
      return "position";
    case CommandMode::kVelocity:
      return "velocity";
    case CommandMode::kTorque:
      return "torque";
    case CommandMode::kRawPosition:
      return "raw_position";
  }
  return "unknown";
}

}  // namespace baxter
