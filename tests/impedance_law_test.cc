// The impedance controller's operational-space law on hand-computable
// cases: with the task Jacobian [I 0] and a unit mass matrix the torque is
// K e + D de + feed-forward on the task joints and the posture torque on the
// others; a pure force set-point maps to J^T f; the dynamically consistent
// null space gives the pen no acceleration (but for the regularisation);
// decoupled directions keep a move along the paper from accelerating the pen
// along the normal; the pen task's coordinates of simple poses.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "control/operational_space_law.h"

namespace baxter {
namespace {

constexpr double kEps = kTaskMobilityRegularisation;

PenTaskJacobian identityTaskJacobian() {
  PenTaskJacobian j = PenTaskJacobian::Zero();
  j.leftCols<kPenTaskSize>().setIdentity();
  return j;
}

// A fixed, well conditioned task Jacobian and mass matrix with coupling.
PenTaskJacobian someTaskJacobian() {
  PenTaskJacobian j;
  for (int r = 0; r < kPenTaskSize; ++r)
    for (int c = 0; c < kArmJoints; ++c) j(r, c) = std::sin(1.0 + 3 * r + 0.7 * c * (r + 1));
  j.leftCols<kPenTaskSize>() += 2.0 * PenTaskMatrix::Identity();
  return j;
}

JointMatrix someMassMatrix() {
  JointMatrix a;
  for (int r = 0; r < kArmJoints; ++r)
    for (int c = 0; c < kArmJoints; ++c) a(r, c) = 0.3 * std::cos(0.5 + r * 1.3 + c * 0.9);
  return a * a.transpose() + 0.5 * JointMatrix::Identity();
}

OperationalSpaceGains someGains() {
  OperationalSpaceGains g;
  g.stiffness << 100, 400, 900, 16, 25;
  g.damping_ratio << 0.5, 1.0, 1.5, 0.25, 2.0;
  g.posture_stiffness << 30, 30, 15, 15, 4, 4, 2;
  g.posture_damping << 6, 6, 3, 3, 0.6, 0.6, 0.3;
  return g;
}

TEST(ImpedanceLaw, IdentityJacobianAndUnitInertiaGiveSpringDamperAndFeedForward) {
  for (const bool decouple : {false, true}) {
    OperationalSpaceGains gains = someGains();
    gains.decouple_directions = decouple;
    OperationalSpaceInput in;
    in.task.jacobian = identityTaskJacobian();
    in.task.error << 0.01, -0.02, 0.003, 0.1, -0.05;
    in.task.velocity_error << 0.2, 0.1, -0.3, 0.5, 1.0;
    in.mass_matrix = JointMatrix::Identity();
    in.feedforward << 1.0, -2.0, 4.0, 0.5, 0.0;
    in.posture_error << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7;
    in.joint_velocity << -1, 1, -1, 1, -1, 0.5, 2;
    OperationalSpaceOutput out;
    operationalSpaceTorque(in, gains, out);

    // Lambda = (I + eps I)^-1; each direction's inertia the same.
    const double m = 1.0 / (1.0 + kEps);
    EXPECT_TRUE(out.task_inertia.isApprox(m * PenTaskMatrix::Identity(), 1e-12));
    EXPECT_TRUE(out.direction_inertia.isApprox(PenTaskVector::Constant(m), 1e-12));
    const JointVector posture = gains.posture_stiffness.cwiseProduct(in.posture_error) -
                                gains.posture_damping.cwiseProduct(in.joint_velocity);
    for (int i = 0; i < kPenTaskSize; ++i) {
      const double k = gains.stiffness[i];
      const double d = 2.0 * gains.damping_ratio[i] * std::sqrt(m * k);
      const double w = k * in.task.error[i] + d * in.task.velocity_error[i] + in.feedforward[i];
      EXPECT_NEAR(out.wrench[i], w, 1e-12) << i << (decouple ? " decoupled" : "");
      // N^T = I - J^T Lambda J: on the task joints only eps / (1 + eps) of
      // the posture torque is left.
      EXPECT_NEAR(out.torque[i], w + kEps / (1.0 + kEps) * posture[i], 1e-12) << i;
    }
    // The redundant joints: the posture torque alone.
    EXPECT_NEAR(out.torque[5], posture[5], 1e-12);
    EXPECT_NEAR(out.torque[6], posture[6], 1e-12);
  }
  // A hand check of one figure: K 100, zeta 0.5, unit inertia: D = 10.
  OperationalSpaceInput in;
  in.task.jacobian = identityTaskJacobian();
  in.task.error[0] = 0.01;
  in.task.velocity_error[0] = 0.2;
  OperationalSpaceOutput out;
  operationalSpaceTorque(in, someGains(), out);
  EXPECT_NEAR(out.torque[0], 100 * 0.01 + 10 * 0.2, 1e-5);
}

TEST(ImpedanceLaw, DampingComesFromEachDirectionsOwnInertia) {
  // A diagonal mass matrix under J = [I 0]: each direction carries its own
  // joint's inertia.
  OperationalSpaceGains gains = someGains();
  gains.decouple_directions = false;
  OperationalSpaceInput in;
  in.task.jacobian = identityTaskJacobian();
  in.mass_matrix.diagonal() << 4.0, 0.25, 9.0, 1.0, 0.01, 1.0, 1.0;
  in.task.velocity_error = PenTaskVector::Ones();
  OperationalSpaceOutput out;
  operationalSpaceTorque(in, gains, out);
  for (int i = 0; i < kPenTaskSize; ++i) {
    const double m = 1.0 / (1.0 / in.mass_matrix(i, i) + kEps);
    EXPECT_NEAR(out.direction_inertia[i], m, 1e-12 * m);
    EXPECT_NEAR(out.torque[i], 2.0 * gains.damping_ratio[i] * std::sqrt(m * gains.stiffness[i]), 1e-9) << i;
  }
}

TEST(ImpedanceLaw, APureForceSetPointMapsToTheJacobianTranspose) {
  for (const bool decouple : {false, true}) {
    OperationalSpaceGains gains = someGains();
    gains.decouple_directions = decouple;
    OperationalSpaceInput in;
    in.task.jacobian = someTaskJacobian();
    in.mass_matrix = someMassMatrix();
    in.feedforward << 0.0, 0.0, 4.0, 0.0, 0.0;  // 4 N along the sheet normal
    OperationalSpaceOutput out;
    operationalSpaceTorque(in, gains, out);
    EXPECT_TRUE(out.wrench.isApprox(in.feedforward, 1e-15));
    const JointVector expected = in.task.jacobian.transpose() * in.feedforward;
    EXPECT_LT((out.torque - expected).cwiseAbs().maxCoeff(), 1e-12) << (decouple ? "decoupled" : "");
    // The normal force column: 4 N times the normal row of J.
    EXPECT_LT((out.torque - 4.0 * in.task.jacobian.row(2).transpose()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ImpedanceLaw, TheNullSpacePostureGivesThePenNoAcceleration) {
  OperationalSpaceInput in;
  in.task.jacobian = someTaskJacobian();
  in.mass_matrix = someMassMatrix();
  in.posture_error << 0.3, -0.2, 0.5, 0.1, -0.4, 0.6, -0.7;
  in.joint_velocity << 0.1, 0.2, -0.1, 0.3, 0.0, -0.5, 0.4;
  const OperationalSpaceGains gains = someGains();
  OperationalSpaceOutput out;
  operationalSpaceTorque(in, gains, out);
  const JointVector posture = gains.posture_stiffness.cwiseProduct(in.posture_error) -
                              gains.posture_damping.cwiseProduct(in.joint_velocity);
  const Eigen::LDLT<JointMatrix> h(in.mass_matrix);
  const PenTaskVector raw = in.task.jacobian * h.solve(posture);  // what the posture alone would give
  const PenTaskVector task_acceleration = in.task.jacobian * h.solve(out.torque);  // J H^-1 N^T tau0
  ASSERT_GT(raw.norm(), 1.0);
  // Exactly what the regularised projector leaves: eps Lambda J H^-1 tau0.
  const PenTaskVector left = kEps * out.task_inertia * raw;
  EXPECT_LT((task_acceleration - left).norm(), 1e-9 * raw.norm());
  EXPECT_LT(task_acceleration.norm(), 1e-5 * raw.norm());
  // And the torque is not zero: the posture is served in the null space.
  EXPECT_GT(out.torque.norm(), 0.1 * posture.norm());
}

TEST(ImpedanceLaw, DecoupledDirectionsKeepAPlaneMoveFromAcceleratingAlongTheNormal) {
  OperationalSpaceInput in;
  in.task.jacobian = someTaskJacobian();
  in.mass_matrix = someMassMatrix();
  in.task.error << 0.01, 0.0, 0.0, 0.0, 0.0;  // along the sheet's x only
  const Eigen::LDLT<JointMatrix> h(in.mass_matrix);
  OperationalSpaceGains gains = someGains();
  OperationalSpaceOutput coupled, decoupled;
  gains.decouple_directions = false;
  operationalSpaceTorque(in, gains, coupled);
  gains.decouple_directions = true;
  operationalSpaceTorque(in, gains, decoupled);
  const PenTaskVector a_coupled = in.task.jacobian * h.solve(coupled.torque);
  const PenTaskVector a_decoupled = in.task.jacobian * h.solve(decoupled.torque);
  // The arm's inertia couples the directions: without decoupling the x
  // force accelerates the pen along the others too.
  EXPECT_GT(std::abs(a_coupled[2]), 1e-3 * std::abs(a_coupled[0]));
  // Decoupled, the pen accelerates along x alone, at K e / Lambda_xx.
  for (int i = 1; i < kPenTaskSize; ++i) EXPECT_LT(std::abs(a_decoupled[i]), 1e-5 * std::abs(a_decoupled[0]));
  EXPECT_NEAR(a_decoupled[0], gains.stiffness[0] * 0.01 / decoupled.task_inertia(0, 0),
              1e-5 * std::abs(a_decoupled[0]));
}

TEST(ImpedanceLaw, ThePenTaskOfSimplePoses) {
  // The sheet turned a quarter about the base z: sheet x is base y.
  const Eigen::Matrix3d sheet = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.5, 0.1, 0.2);
  ArmJacobian jacobian;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < kArmJoints; ++c) jacobian(r, c) = 0.1 * (r + 1) - 0.05 * c;
  JointVector dq;
  dq << 1, 0, 0, 0, 0, 0, 0;  // the first column's motion
  // The reference 1 cm further along base y, the pen axis (tip z) tilted
  // 0.1 rad about the tip's x.
  const Eigen::Vector3d position = pose.translation() + Eigen::Vector3d(0, 0.01, 0);
  const Eigen::Vector3d velocity(0, 0.05, 0);
  const Eigen::Vector3d axis = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  PenTask task;
  penTask(sheet, pose, jacobian, dq, position, velocity, axis, task);
  EXPECT_NEAR(task.error[0], 0.01, 1e-15);  // sheet x
  EXPECT_NEAR(task.error[1], 0.0, 1e-15);
  EXPECT_NEAR(task.error[2], 0.0, 1e-15);
  EXPECT_NEAR(task.error[3], 0.1, 1e-12);  // tilt about the tip's x
  EXPECT_NEAR(task.error[4], 0.0, 1e-12);
  // Rows: sheet x is base y, sheet y is base -x; tilts are the angular rows
  // about the tip's (here the base's) x and y.
  EXPECT_TRUE(task.jacobian.row(0).isApprox(jacobian.row(1)));
  EXPECT_TRUE(task.jacobian.row(1).isApprox(-jacobian.row(0)));
  EXPECT_TRUE(task.jacobian.row(2).isApprox(jacobian.row(2)));
  EXPECT_TRUE(task.jacobian.row(3).isApprox(jacobian.row(3)));
  EXPECT_TRUE(task.jacobian.row(4).isApprox(jacobian.row(4)));
  // Velocity error: the reference's (0.05 along sheet x) minus J dq.
  EXPECT_NEAR(task.velocity_error[0], 0.05 - jacobian(1, 0), 1e-15);
  EXPECT_NEAR(task.velocity_error[1], jacobian(0, 0), 1e-15);
  EXPECT_NEAR(task.velocity_error[2], -jacobian(2, 0), 1e-15);
  EXPECT_NEAR(task.velocity_error[3], -jacobian(3, 0), 1e-15);
  EXPECT_NEAR(task.velocity_error[4], -jacobian(4, 0), 1e-15);
}

}  // namespace
}  // namespace baxter
