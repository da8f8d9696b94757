#include "control/controller_factory.h"

#include <stdexcept>

#include "control/impedance_controller.h"
#include "control/joint_torque_controller.h"
#include "control/position_controller.h"
#include "control/velocity_force_controller.h"

namespace baxter {

const char* controllerTypeName(ControllerType type) {
  for (const auto& [named, name] : kControllerTypeNames)
    if (named == type) return name;
  return "unknown";
}

ControllerType controllerTypeFromName(const std::string& name) {
  std::string names;
  for (const auto& [type, type_name] : kControllerTypeNames) {
    if (name == type_name) return type;
    names += (names.empty() ? "" : ", ") + std::string(type_name);
  }
  throw std::invalid_argument("controller type '" + name + "' is none of " + names);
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
