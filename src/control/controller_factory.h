// Builds a drawing controller from its plain-data configuration, so that a
// scenario names the controller and its gains and never the classes.
#pragma once

#include <memory>

#include "control/controller_config.h"
#include "control/drawing_controller.h"

namespace baxter {

// The controller of config.type over the chain from the robot base to the
// pen tip (RobotModel::armChain("base", "right_pen_tip")). Before its first
// tick the session calls start() with the backend and the measured state
// (pen up); the position controller sets Baxter's speed ratio to
// config.position.speed_ratio there.
std::unique_ptr<DrawingController> makeController(const ControllerConfig& config, const ArmChain& pen_chain);

}  // namespace baxter
