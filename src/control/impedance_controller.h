// An operational-space impedance controller, the one the thesis's future
// work asks for (METHOD.md §10): from the arm's dynamics (H, C of the URDF),
// stiff in the sheet plane, soft along the sheet normal with a contact force
// set-point and a force loop, the pen axis held perpendicular to the sheet,
// and the redundant joints pulled towards the IK's posture in the null space.
// Torque mode: Baxter adds its own gravity compensation (see
// JointTorqueController), so G(q) is not added unless the session
// suppresses the robot's.
// Each tick: the contact state machine (control/impedance_contact.h) places
// the normal equilibrium and ramps the drawing gains, the IK gives the
// posture, the pure law (control/operational_space_law.h) gives the torques
// from the arm's terms the guard computed once for the tick (shared with the
// force estimate), and the torque-mode compensation is added.
#pragma once

#include "control/guarded_controller.h"
#include "control/impedance_contact.h"
#include "control/inverse_kinematics.h"
#include "control/operational_space_law.h"

namespace baxter {

// Five-dimensional impedance (three positions in the sheet frame, two tilts
// of the pen axis) with dynamically consistent null-space posture control.
class ImpedanceController : public GuardedController {
 public:
  // The controller over the chain from the robot base to the pen tip.
  ImpedanceController(const ArmChain& pen_chain, const ControllerConfig& config);
  // "impedance", as scenarios write it.
  std::string name() const override { return "impedance"; }
  // The IK that gives the desired joint positions.
  const InverseKinematics& inverseKinematics() const { return ik_; }
  // The contact state machine.
  const ImpedanceContact& contact() const { return contact_; }
  // m, the normal equilibrium's shift into the paper found by the force loop.
  double heightOffset() const { return contact_.offset(); }

 protected:
  void resetLaw(const RobotState& state) override;
  ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms, const PenForceEstimate& force,
                           ControlOutput& output) noexcept override;

 private:
  InverseKinematics ik_;
  ImpedanceContact contact_;
  OperationalSpaceGains gains_;  // the posture's fixed, the task's set each tick
  OperationalSpaceInput law_input_;
  OperationalSpaceOutput law_output_;
};

}  // namespace baxter
