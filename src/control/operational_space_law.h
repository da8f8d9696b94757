// The impedance controller's operational-space law as pure functions, with
// no state and no robot: the pen task (the pen tip's three positions in the
// sheet frame and the two tilts of the pen axis about the tip frame's x and
// y, rotation about the axis free) built from the arm's pose and Jacobian,
// and the joint torques of a five-dimensional impedance on that task:
//   Lambda = (J H^-1 J^T + eps I)^-1            task-space inertia
//   w_i    = K_i e_i + 2 zeta_i sqrt(m_i K_i) de_i
//            (m_i from the inertia of direction i's own sub-task, position
//             or tilt; optionally decoupled: w = Lambda diag(Lambda)^-1 w)
//   w     += w_ff                               (the contact force set-point)
//   tau    = J^T w + N^T (Kq (q_posture - q) - Dq dq)
//   N^T    = I - J^T (H^-1 J^T Lambda)^T        dynamically consistent
// so that J H^-1 N^T tau0 = eps Lambda J H^-1 tau0: the posture torque gives
// the pen no acceleration but for the regularisation eps. The controller
// (control/impedance_controller.h) adds the torque-mode compensation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/arm_chain.h"

namespace baxter {

// Three positions along the sheet's x, y, z, then two tilts.
constexpr int kPenTaskSize = 5;
using PenTaskJacobian = Eigen::Matrix<double, kPenTaskSize, kArmJoints>;
using PenTaskVector = Eigen::Matrix<double, kPenTaskSize, 1>;
using PenTaskMatrix = Eigen::Matrix<double, kPenTaskSize, kPenTaskSize>;

// The pen task at one state.
struct PenTask {
  PenTaskJacobian jacobian = PenTaskJacobian::Zero();    // d(task)/dq
  PenTaskVector error = PenTaskVector::Zero();           // m, rad: the reference minus the pen
  PenTaskVector velocity_error = PenTaskVector::Zero();  // m/s, rad/s: the reference's minus J dq
};

// The pen task of a pen at pose (base frame) with the tip Jacobian jacobian
// (linear rows over angular, base frame) moving at joint velocities dq,
// against a reference position and velocity (base frame) and pen axis, on a
// sheet of rotation sheet (rRo, its z the normal into the paper).
void penTask(const Eigen::Matrix3d& sheet, const Eigen::Isometry3d& pose, const ArmJacobian& jacobian,
             const JointVector& dq, const Eigen::Vector3d& reference_position,
             const Eigen::Vector3d& reference_velocity, const Eigen::Vector3d& reference_axis,
             PenTask& task) noexcept;

// The law's gains.
struct OperationalSpaceGains {
  PenTaskVector stiffness = PenTaskVector::Zero();      // N/m (positions), N·m/rad (tilts)
  PenTaskVector damping_ratio = PenTaskVector::Zero();  // of each direction, on its sub-task's inertia
  // Each direction's force turned into the acceleration it asks for alone
  // and back through the whole task inertia.
  bool decouple_directions = true;
  JointVector posture_stiffness = JointVector::Zero();  // N·m/rad, null space
  JointVector posture_damping = JointVector::Zero();    // N·m·s/rad, null space
};

// What the law computes from.
struct OperationalSpaceInput {
  PenTask task;
  JointMatrix mass_matrix = JointMatrix::Identity();  // H(q), kg·m^2
  PenTaskVector feedforward = PenTaskVector::Zero();  // N, N·m: added to the feedback wrench
  JointVector posture_error = JointVector::Zero();    // rad, q_posture - q
  JointVector joint_velocity = JointVector::Zero();   // rad/s, dq
};

// What the law gives.
struct OperationalSpaceOutput {
  JointVector torque = JointVector::Zero();                 // N·m, J^T w + N^T tau_posture
  PenTaskVector wrench = PenTaskVector::Zero();             // N, N·m: w, the feed-forward included
  PenTaskMatrix task_inertia = PenTaskMatrix::Zero();       // Lambda
  PenTaskVector direction_inertia = PenTaskVector::Zero();  // m_i, kg and kg·m^2
};

// The regularisation eps of the task mobility J H^-1 J^T.
constexpr double kTaskMobilityRegularisation = 1e-6;

// One evaluation of the law; allocates nothing.
void operationalSpaceTorque(const OperationalSpaceInput& input, const OperationalSpaceGains& gains,
                            OperationalSpaceOutput& output) noexcept;

}  // namespace baxter
