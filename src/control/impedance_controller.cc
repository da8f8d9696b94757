#include "control/impedance_controller.h"

namespace baxter {

ImpedanceController::ImpedanceController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik), contact_(config.impedance) {
  const ImpedanceConfig& c = config.impedance;
  JointVector limit;
  for (int i = 0; i < kArmJoints; ++i) {
    gains_.posture_stiffness[i] = c.posture_stiffness[i];
    gains_.posture_damping[i] = c.posture_damping[i];
    limit[i] = c.torque_limit[i];
  }
  gains_.decouple_directions = c.decouple_directions;
  setTorqueLimit(limit);
}

void ImpedanceController::resetLaw(const RobotState& state) {
  ik_.reset(state.right.position);
  contact_.reset();
}

ControlStatus ImpedanceController::computeLaw(const ControlInput& input, const ArmTerms& terms,
                                              const PenForceEstimate& force, ControlOutput& output) noexcept {
  const ImpedanceConfig& c = config().impedance;
  const double dt = input.period;
  const bool pen_up = !input.target.drawing;
  const double pressing = force.pressingForce();

  const Eigen::Matrix3d sheet = input.rMo.linear();  // rRo
  const Eigen::Vector3d normal = sheet.col(2);
  const JointVector& q = input.state.right.position;
  const JointVector& dq = input.state.right.velocity;
  const Eigen::Isometry3d& pose = terms.tip_pose;
  // m, how far the pen tip is into the paper beyond the plan.
  const double depth = normal.dot(pose.translation() - input.target.position);

  // Where the normal equilibrium lies, and how far the drawing gains are in.
  contact_.update(pen_up, pressing, depth, dt, force.measurementStep());
  const double share = contact_.share();

  PenTarget reference = input.target;
  reference.position += contact_.offset() * normal;
  reference.velocity += contact_.offsetSpeed() * normal;
  // The IK gives the posture the null space is pulled towards.
  if (!ik_.step(reference, dt)) return ControlStatus::kNonFiniteValue;

  OperationalSpaceInput& law = law_input_;
  penTask(sheet, pose, terms.jacobian, dq, reference.position, reference.velocity, reference.axis, law.task);
  law.mass_matrix = terms.mass_matrix;
  law.posture_error = ik_.state().position - q;
  law.joint_velocity = dq;
  // The set-point plus proportional feedback on the pressing force.
  law.feedforward.setZero();
  law.feedforward[2] = share * (c.contact_force + c.force_gain * (c.contact_force - pressing));
  gains_.stiffness << c.plane_stiffness, c.plane_stiffness,
      (1 - share) * c.normal_stiffness_pen_up + share * c.normal_stiffness, c.tilt_stiffness,
      c.tilt_stiffness;
  gains_.damping_ratio << c.damping_ratio, c.damping_ratio,
      (1 - share) * c.damping_ratio + share * c.normal_damping_ratio, c.tilt_damping_ratio,
      c.tilt_damping_ratio;
  operationalSpaceTorque(law, gains_, law_output_);

  JointVector torque = law_output_.torque;
  if (c.compensate_coriolis) torque += terms.coriolis;
  if (c.effort_feedback_gain > 0) {
    // The series springs measure the torque that reaches each link: closing
    // the loop on it overcomes the gears' friction, which torque mode
    // otherwise subtracts from the command. The robot's own compensation
    // is taken as the URDF's G(q).
    const JointVector delivered_wanted = torque + terms.gravity;
    torque += c.effort_feedback_gain * (delivered_wanted - input.state.right.effort);
  }
  if (!c.robot_compensates_gravity) torque += terms.gravity;

  output.desired_position = ik_.state().position;
  output.height_offset = contact_.offset();
  output.command.mode = CommandMode::kTorque;
  output.command.values = torque;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
