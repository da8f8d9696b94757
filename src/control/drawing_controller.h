// The interface every drawing controller implements: each control tick it
// turns the robot's state and the pen target into a command for the drawing
// (right) arm in one of Baxter's modes. It never throws: trouble is a status.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <string>

#include "backend/robot_backend.h"
#include "model/arm_chain.h"
#include "planning/pen_trajectory.h"

namespace baxter {

// What a tick ended in. Anything but kOk asks the session for a safe stop
// (pen up, hold position).
enum class ControlStatus {
  kOk,
  kPenForceLimit,   // the pen pressed harder than the limit
  kNonFiniteValue,  // a NaN or infinity in the state or the computation
  kJointLimit,      // the arm would leave its joint limits (minus the margin)
  kUnreachable,     // the IK cannot follow the target
};

const char* statusName(ControlStatus status);

// Everything a controller gets each tick.
struct ControlInput {
  RobotState state;                                       // from the backend
  PenTarget target;                                       // the reference pen tip, robot base frame
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();  // the believed sheet pose
  double period = 0.002;                                  // s
};

// What a controller gives back each tick, with what it computed on the way
// (for the logs and plots of a drawing).
// value moved towards wanted by at most full * period / ramp_time (the
// whole of full in ramp_time; at once when ramp_time is 0).
inline double rampTowards(double value, double wanted, double full, double ramp_time, double period) {
  const double step = ramp_time > 0 ? full * period / ramp_time : full;
  return std::clamp(wanted, value - step, value + step);
}

// The target moved depth (m) into the paper, along the believed sheet's
// normal (rMo's z), its feed-forward velocity with the depth's rate (m/s):
// a controller's own offset from the planned reference (eq. 24's
// x_{t+1} - x_t is then the shifted reference's own step).
inline PenTarget shiftedIntoThePaper(const PenTarget& target, const Eigen::Isometry3d& rMo, double depth,
                                     double depth_rate) {
  const Eigen::Vector3d normal = rMo.linear().col(2);
  PenTarget shifted = target;
  shifted.position += depth * normal;
  shifted.velocity += depth_rate * normal;
  return shifted;
}

struct ControlOutput {
  ArmCommand command;  // for the right arm
  ControlStatus status = ControlStatus::kOk;
  JointVector desired_position = JointVector::Zero();        // q_des from the IK, rad
  JointVector commanded_torque = JointVector::Zero();        // N·m (torque modes; else zero)
  Eigen::Vector3d force_in_sheet = Eigen::Vector3d::Zero();  // N, the end-point force in the sheet frame
  double normal_force = 0.0;   // N, pressing force along the sheet normal (positive into the paper)
  double height_offset = 0.0;  // m, the force-adaptive shift of the reference along the normal
};

// One drawing controller.
class DrawingController {
 public:
  virtual ~DrawingController() = default;
  // The lifecycle, as ros_control's controllers have it: start() once
  // before the first tick with the backend and the state at that moment
  // (the controller sets what it needs on the robot and resets its law),
  // update() each tick, stop() once after the last tick or a safe stop.
  virtual void start(RobotBackend& robot, const RobotState& state) {
    (void)robot;
    reset(state);
  }
  virtual void stop(RobotBackend& robot) { (void)robot; }
  // Resets the law's state from a state (start() calls it).
  virtual void reset(const RobotState& state) = 0;
  // One control tick; never throws, never allocates.
  virtual void update(const ControlInput& input, ControlOutput& output) noexcept = 0;
  // The controller's name as scenarios write it ("position", "velocity",
  // "torque", "impedance").
  virtual std::string name() const = 0;
};

}  // namespace baxter
