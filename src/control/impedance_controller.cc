#include "control/impedance_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace baxter {

namespace {

using TaskJacobian = Eigen::Matrix<double, 5, kArmJoints>;
using TaskVector = Eigen::Matrix<double, 5, 1>;
using TaskMatrix = Eigen::Matrix<double, 5, 5>;

}  // namespace

ImpedanceController::ImpedanceController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik) {
  const ImpedanceConfig& c = config.impedance;
  JointVector limit;
  for (int i = 0; i < kArmJoints; ++i) {
    posture_stiffness_[i] = c.posture_stiffness[i];
    posture_damping_[i] = c.posture_damping[i];
    limit[i] = c.torque_limit[i];
  }
  setTorqueLimit(limit);
}

void ImpedanceController::resetLaw(const RobotState& state) {
  ik_.reset(state.right.position);
  offset_ = 0.0;
  surface_depth_ = 0.0;
  contact_share_ = 0.0;
  in_contact_ = false;
  drawing_ = false;
}

ControlStatus ImpedanceController::computeLaw(const ControlInput& input, const ArmTerms& terms,
                                              const PenForceEstimate& force, ControlOutput& output) noexcept {
  const ImpedanceConfig& c = config().impedance;
  const double dt = input.period;
  const double dt_force = force.measurementStep();  // the force loop integrates measurements
  const bool pen_up = !input.target.drawing;
  const double pressing = force.pressingForce();

  const Eigen::Matrix3d sheet = input.rMo.linear();  // rRo
  const Eigen::Vector3d normal = sheet.col(2);
  const JointVector& q = input.state.right.position;
  const JointVector& dq = input.state.right.velocity;
  const Eigen::Isometry3d& pose = terms.tip_pose;
  // m, how far the pen tip is into the paper beyond the plan.
  const double depth = normal.dot(pose.translation() - input.target.position);

  // The normal equilibrium, as a shift of the plan along the normal. Before
  // the pen touches it moves into the paper at the landing speed, at most a
  // little ahead of the pen; in contact it is the force loop's integral,
  // kept as close to the pen (anti-windup).
  const double previous = offset_;
  const double lead = c.equilibrium_lead_max;
  if (pen_up) {
    // Between strokes the plan is shifted to where the pen found the paper
    // (not to the equilibrium, which lies deeper by what the soft spring
    // adds to the set-point).
    if (drawing_ || !c.keep_offset_between_strokes) {
      offset_ = c.keep_offset_between_strokes ? surface_depth_ : 0.0;
    }
    in_contact_ = false;
    // A pen that touches while it should be up is lifted.
    if (pressing > c.contact_force)
      offset_ -= c.force_integral_speed * (pressing - c.contact_force) * dt_force;
  } else {
    if (!in_contact_ && pressing > c.contact_detection_force) {
      // Landed: the landing's lead would press on top of the set-point.
      in_contact_ = true;
      offset_ = depth;
    } else if (in_contact_ && pressing < c.contact_release_force) {
      in_contact_ = false;
    }
    if (in_contact_) {
      offset_ = std::clamp(offset_ + c.force_integral_speed * (c.contact_force - pressing) * dt_force,
                           depth - lead, depth + lead);
      surface_depth_ = depth;
    } else {
      offset_ = std::min(offset_ + c.landing_speed * dt, depth + lead);
    }
  }
  drawing_ = !pen_up;
  offset_ = std::clamp(offset_, -c.height_offset_max, c.height_offset_max);
  // The equilibrium's own speed enters the damping while landing (the pen
  // descends at the landing speed) but not in contact, where it would turn
  // the damping into a proportional force gain of damping times
  // force_integral_speed.
  const double offset_speed = pen_up || !in_contact_ ? (offset_ - previous) / dt : 0.0;
  const double ramp = c.transition_time > 0 ? dt / c.transition_time : 1.0;
  contact_share_ = std::clamp(contact_share_ + (pen_up ? -ramp : ramp), 0.0, 1.0);

  PenTarget reference = input.target;
  reference.position += offset_ * normal;
  reference.velocity += offset_speed * normal;
  // The IK gives the posture the null space is pulled towards.
  if (!ik_.step(reference, dt)) return ControlStatus::kNonFiniteValue;

  const ArmJacobian& jacobian = terms.jacobian;
  const Eigen::Matrix3d rotation = pose.linear();

  // Task coordinates: the pen tip along the sheet's x, y, z, then the tilt
  // of the pen about the tip frame's x and y (rotation about the axis free).
  TaskJacobian j_task;
  j_task.topRows<3>() = sheet.transpose() * jacobian.topRows<3>();
  j_task.bottomRows<2>() = (rotation.transpose() * jacobian.bottomRows<3>()).topRows<2>();
  TaskVector error, velocity_error;
  error.head<3>() = sheet.transpose() * (reference.position - pose.translation());
  error.tail<2>() = (rotation.transpose() * axisError(rotation.col(2), reference.axis)).head<2>();
  const TaskVector task_velocity = j_task * dq;
  velocity_error.head<3>() = sheet.transpose() * reference.velocity - task_velocity.head<3>();
  velocity_error.tail<2>() = -task_velocity.tail<2>();

  // The task-space inertia Lambda = (J H^-1 J^T)^-1 couples the directions
  // (see decouple_directions) and makes the null space dynamically
  // consistent.
  const JointMatrix& inertia = terms.mass_matrix;
  const Eigen::LDLT<JointMatrix> inertia_ldlt(inertia);
  const Eigen::Matrix<double, kArmJoints, 5> inverse_inertia_jt = inertia_ldlt.solve(j_task.transpose());
  const TaskMatrix task_mobility = j_task * inverse_inertia_jt + 1e-6 * TaskMatrix::Identity();
  const TaskMatrix task_inertia = task_mobility.ldlt().solve(TaskMatrix::Identity());

  // Each direction's damping comes from the inertia of its own sub-task
  // (position alone, tilt alone): the 5-D inertia's tilt diagonal holds the
  // pen tip still and so carries the whole arm, and a damping sized on it
  // overloads the wrist's series springs.
  const Eigen::Matrix3d position_inertia =
      (task_mobility.topLeftCorner<3, 3>()).ldlt().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix2d tilt_inertia =
      (task_mobility.bottomRightCorner<2, 2>()).ldlt().solve(Eigen::Matrix2d::Identity());
  TaskVector direction_inertia;
  direction_inertia << position_inertia.diagonal(), tilt_inertia.diagonal();

  const double share = contact_share_;
  TaskVector stiffness, damping_ratio;
  stiffness << c.plane_stiffness, c.plane_stiffness,
      (1 - share) * c.normal_stiffness_pen_up + share * c.normal_stiffness, c.tilt_stiffness,
      c.tilt_stiffness;
  damping_ratio << c.damping_ratio, c.damping_ratio,
      (1 - share) * c.damping_ratio + share * c.normal_damping_ratio, c.tilt_damping_ratio,
      c.tilt_damping_ratio;
  TaskVector wrench;
  for (int i = 0; i < 5; ++i) {
    const double damping =
        2.0 * damping_ratio[i] * std::sqrt(std::max(direction_inertia[i], 0.0) * stiffness[i]);
    wrench[i] = stiffness[i] * error[i] + damping * velocity_error[i];
  }
  if (c.decouple_directions) {
    // Each direction's force asks for the acceleration it would give alone;
    // the task inertia then adds what the other directions need, so that a
    // move along the paper does not push or pull the pen along the normal.
    TaskVector acceleration;
    for (int i = 0; i < 5; ++i) acceleration[i] = wrench[i] / std::max(task_inertia(i, i), 1e-6);
    wrench = task_inertia * acceleration;
  }
  // The set-point plus proportional feedback on the pressing force.
  wrench[2] += share * (c.contact_force + c.force_gain * (c.contact_force - pressing));

  // Dynamically consistent null space: N^T = I - J^T (H^-1 J^T Lambda)^T.
  const Eigen::Matrix<double, kArmJoints, 5> consistent_inverse = inverse_inertia_jt * task_inertia;
  const JointMatrix null_space_t =
      JointMatrix::Identity() - j_task.transpose() * consistent_inverse.transpose();
  const JointVector posture =
      posture_stiffness_.cwiseProduct(ik_.state().position - q) - posture_damping_.cwiseProduct(dq);

  JointVector torque = j_task.transpose() * wrench + null_space_t * posture;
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
  output.height_offset = offset_;
  output.command.mode = CommandMode::kTorque;
  output.command.values = torque;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
