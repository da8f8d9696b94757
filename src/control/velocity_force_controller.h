// The thesis's velocity controller with force-adaptive height (METHOD.md
// §5, Algorithm 4): the pen tip reference moves along the sheet normal with
// the pressing force, and the IK's joint velocities go to Baxter's velocity
// mode.
#pragma once

#include "control/guarded_controller.h"
#include "control/inverse_kinematics.h"

namespace baxter {

// IK velocities in velocity mode, the reference height adapted to keep the
// pressing force between contact_force_min and contact_force_max.
class VelocityForceController : public GuardedController {
 public:
  // The controller over the chain from the robot base to the pen tip.
  VelocityForceController(const ArmChain& pen_chain, const ControllerConfig& config);
  // "velocity", as scenarios write it.
  std::string name() const override { return "velocity"; }
  // The IK that gives the desired joint positions.
  const InverseKinematics& inverseKinematics() const { return ik_; }
  // m, the current shift of the reference into the paper.
  double heightOffset() const { return offset_; }

 protected:
  void resetLaw(const RobotState& state) override;
  ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms, const PenForceEstimate& force,
                           ControlOutput& output) noexcept override;

 private:
  InverseKinematics ik_;
  double offset_ = 0.0;  // m, into the paper
};

// One tick of Algorithm 4: the new offset (m, into the paper) given the
// pressing force (N). With pen_up only the moving-away branch acts, so that
// a pen that touches while it should be up is lifted.
double adaptHeightOffset(double offset, double pressing_force, const ForceAdaptiveHeightConfig& config,
                         bool pen_up, double period);

}  // namespace baxter
