// An operational-space impedance controller, the one the thesis's future
// work asks for (METHOD.md §10): from the arm's dynamics (H, C of the URDF),
// stiff in the sheet plane, soft along the sheet normal with a contact force
// set-point and a force loop, the pen axis held perpendicular to the sheet,
// and the redundant joints pulled towards the IK's posture in the null space.
// Torque mode: Baxter adds its own gravity compensation (see
// JointTorqueController), so G(q) is not added unless the session
// suppresses the robot's.
#pragma once

#include "control/guarded_controller.h"
#include "control/inverse_kinematics.h"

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
  // m, the normal equilibrium's shift into the paper found by the force loop.
  double heightOffset() const { return offset_; }

 protected:
  void resetLaw(const RobotState& state) override;
  ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms, const PenForceEstimate& force,
                           ControlOutput& output) noexcept override;

 private:
  InverseKinematics ik_;
  JointVector posture_stiffness_, posture_damping_;
  double offset_ = 0.0;         // m, into the paper
  double contact_share_ = 0.0;  // 0 pen up, 1 drawing, ramped in between
  double surface_depth_ = 0.0;  // m, the pen's depth beyond the plan when it last pressed
  bool in_contact_ = false;
  bool drawing_ = false;  // the previous tick's target was drawing
};

}  // namespace baxter
