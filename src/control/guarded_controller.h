// What every drawing controller shares: the checks around its control law
// (non-finite values, pen force, joint limits, velocity and torque clamps,
// the hold command of a safe stop) and the pressing force read from Baxter's
// endpoint wrench estimate.
#pragma once

#include <Eigen/Geometry>

#include "control/controller_config.h"
#include "control/drawing_controller.h"
#include "model/arm_terms.h"

namespace baxter {

// The pen's contact force as the controllers use it: Baxter's end-point
// wrench estimate (the force the environment applies on the pen tip, base
// frame), low-pass filtered, with the bias it shows while the pen is up
// removed, projected into the sheet frame (eq. 25).
class PenForceEstimate {
 public:
  // Reads the estimate of the arm whose chain is given (kept by reference).
  PenForceEstimate(const ArmChain& pen_chain, const ForceEstimateConfig& config);

  // Starts from a state in which the pen touches nothing and the arm is still;
  // terms are the chain's at that state (computeAllTerms).
  void reset(const RobotState& state, const ArmTerms& terms);
  // One tick: the state and the chain's terms at it (the tick's one
  // computation, shared with the law), the believed sheet pose, and whether
  // the pen is meant to be up (then a still arm's estimate is the bias).
  void update(const RobotState& state, const ArmTerms& terms, const Eigen::Isometry3d& rMo, bool pen_up,
              double period);
  // The same, computing the chain's terms at the state itself.
  void reset(const RobotState& state);
  void update(const RobotState& state, const Eigen::Isometry3d& rMo, bool pen_up, double period);

  // N, force on the pen tip in the sheet frame (z into the paper).
  const Eigen::Vector3d& forceInSheet() const { return force_in_sheet_; }
  // N, the pressing force along the sheet normal, positive into the paper.
  double pressingForce() const { return -force_in_sheet_.z(); }
  // N, the bias removed, base frame.
  const Eigen::Vector3d& bias() const { return bias_; }
  // The time the last update moved on by, s: the ticks since the previous
  // measurement times the period, 0 when the tick read the same measurement
  // again (over ROS, joint states and ticks are not in step). Integrators
  // driven by the estimate use it instead of the period.
  double measurementStep() const { return measurement_step_; }

 private:
  // N, the wrench estimate without the arm's own dynamic torques; dt is the
  // time since the previous measurement (0: the first).
  Eigen::Vector3d staticForce(const RobotState& state, const ArmTerms& terms, double dt);

  const ArmChain& chain_;
  ForceEstimateConfig config_;
  JointVector joint_damping_;                            // N·m·s/rad, the URDF's
  JointVector previous_velocity_ = JointVector::Zero();  // rad/s
  double previous_time_ = 0.0;                           // s, of the measurement previous_velocity_ came from
  double measurement_step_ = 0.0;                        // s
  JointVector acceleration_ = JointVector::Zero();       // rad/s^2, filtered
  Eigen::Vector3d filtered_ = Eigen::Vector3d::Zero();   // base frame
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_in_sheet_ = Eigen::Vector3d::Zero();
};

// A DrawingController whose update() runs the safety checks around the
// law of a derived class; the law itself never sees a non-finite input.
class GuardedController : public DrawingController {
 public:
  // A guard over the chain from the robot base to the pen tip.
  GuardedController(const ArmChain& pen_chain, const ControllerConfig& config);
  GuardedController(const GuardedController&) = delete;
  GuardedController& operator=(const GuardedController&) = delete;

  // Resets the force estimate (taring it) and the law.
  void reset(const RobotState& state) final;
  // Checks the input, runs the law, clamps its command; a safe stop holds.
  void update(const ControlInput& input, ControlOutput& output) noexcept final;

  // The chain the controller was built for, and its configuration.
  const ArmChain& chain() const { return chain_; }
  const ControllerConfig& config() const { return config_; }

 protected:
  // The law's own state from the measured state.
  virtual void resetLaw(const RobotState& state) = 0;
  // One tick of the law: fills output.command and what it logs; returns
  // kOk or the trouble it found. terms are the chain's at the measured state,
  // computed once this tick and already used by the force estimate. The
  // guard clamps the command afterwards.
  virtual ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms,
                                   const PenForceEstimate& force, ControlOutput& output) noexcept = 0;
  // N·m, the law's own torque clamp (within Baxter's effort limits).
  void setTorqueLimit(const JointVector& limit);

 private:
  void clampCommand(const ControlInput& input, ControlOutput& output) const;

  ArmChain chain_;
  ControllerConfig config_;
  PenForceEstimate force_;                  // refers to chain_
  ArmTerms terms_;                          // the chain's at this tick's measured state
  JointVector lower_, upper_;               // rad, the URDF's limits
  JointVector speed_limit_;                 // rad/s
  JointVector torque_limit_;                // N·m
  JointVector hold_ = JointVector::Zero();  // rad, the last finite measured position
  bool has_hold_ = false;                   // a finite position has been measured
};

// True when every coefficient of the state the controllers read is finite.
bool isFinite(const RobotState& state);

}  // namespace baxter
