#include "control/controller_factory.h"

#include <stdexcept>

#include "control/impedance_controller.h"
#include "control/joint_torque_controller.h"
#include "control/position_controller.h"
#include "control/velocity_force_controller.h"

namespace baxter {

const char* controllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::kPosition:
      return "position";
    case ControllerType::kVelocity:
      return "velocity";
    case ControllerType::kJointTorque:
      return "torque";
    case ControllerType::kImpedance:
      return "impedance";
  }
  return "unknown";
}

ControllerType controllerTypeFromName(const std::string& name) {
  for (ControllerType type : {ControllerType::kPosition, ControllerType::kVelocity,
                              ControllerType::kJointTorque, ControllerType::kImpedance}) {
    if (name == controllerTypeName(type)) return type;
  }
  throw std::invalid_argument("controller type '" + name +
                              "' is none of position, velocity, torque, impedance");
}

std::unique_ptr<DrawingController> makeController(const ControllerConfig& config, const ArmChain& pen_chain) {
  switch (config.type) {
    case ControllerType::kPosition:
      return std::make_unique<PositionController>(pen_chain, config);
    case ControllerType::kVelocity:
      return std::make_unique<VelocityForceController>(pen_chain, config);
    case ControllerType::kJointTorque:
      return std::make_unique<JointTorqueController>(pen_chain, config);
    case ControllerType::kImpedance:
      return std::make_unique<ImpedanceController>(pen_chain, config);
  }
  throw std::invalid_argument("controller type " + std::to_string(static_cast<int>(config.type)) +
                              " is not one of the known ones");
}

}  // namespace baxter
