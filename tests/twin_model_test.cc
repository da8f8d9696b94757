// The series elastic model of the twin: it compiles cleanly, holds a pose
// under Baxter-style gravity compensation, and gives under a push as its
// springs say.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <iostream>

#include "twin_scene.h"

namespace baxter {
namespace {

TEST(TwinModel, CompilesAndStepsWithoutWarnings) {
  TwinScene scene;
  EXPECT_TRUE(scene.compileWarnings().empty()) << scene.compileWarnings().front();
  scene.resetToPose("drawing_ready");
  for (int i = 0; i < 2000; ++i) mj_step(scene.model(), scene.data());
  for (int w = 0; w < mjNWARNING; ++w)
    EXPECT_EQ(scene.data()->warning[w].number, 0) << "MuJoCo warning " << w;
  EXPECT_TRUE(takeMujocoWarnings().empty());
}

TEST(TwinModel, EveryArmJointHasAMotorSideASpringAndAnActuator) {
  TwinScene scene;
  const mjModel* m = scene.model();
  const SeriesElasticConfig sea;
  for (const std::string side : {"left", "right"}) {
    const auto links = scene.armQposAddresses(side);
    const auto motors = scene.motorQposAddresses(side);
    const auto actuators = scene.actuatorIds(side);
    for (int i = 0; i < kArmJoints; ++i) {
      EXPECT_NE(links[i], motors[i]);
      const std::string joint = armJointNames(side)[i];
      const int tendon = mujocoId(m, mjOBJ_TENDON, joint + kSpringTendonSuffix);
      EXPECT_DOUBLE_EQ(m->tendon_stiffness[tendon], sea.spring_stiffness[i]);
      // The actuator drives the motor side, within the motor's limit.
      EXPECT_EQ(m->actuator_trnid[2 * actuators[i]], mujocoId(m, mjOBJ_JOINT, joint + kMotorJointSuffix));
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * actuators[i] + 1], sea.motor_torque_limit[i]);
      EXPECT_GE(sea.motor_torque_limit[i], scene.robot().joint(joint).effort_limit);
      EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[mujocoId(m, mjOBJ_JOINT, joint)]], 0.7);
    }
  }
}

// Baxter's gravity compensation: the motors apply the gravity torques of
// the robot's own model of the arm, at the control rate.
TEST(TwinModel, GravityCompensationHoldsTheNeutralPoseForTenSeconds) {
  TwinScene scene;
  mjModel* m = scene.model();
  mjData* d = scene.data();
  scene.resetToPose("neutral");
  const int pen_tip = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
  const Eigen::Vector3d start(d->site_xpos + 3 * pen_tip);
  const ArmChain left = scene.robot().armChain("base", "left_hand");
  const ArmChain right = scene.robot().armChain("base", "right_hand");
  const auto left_actuators = scene.actuatorIds("left");
  const auto right_actuators = scene.actuatorIds("right");
  const int steps_per_tick = static_cast<int>(std::lround(0.002 / m->opt.timestep));
  double worst = 0;
  for (int tick = 0; tick < 5000; ++tick) {
    const JointVector gl = left.gravityTorques(scene.armPositions("left"));
    const JointVector gr = right.gravityTorques(scene.armPositions("right"));
    for (int i = 0; i < kArmJoints; ++i) {
      d->ctrl[left_actuators[i]] = gl[i];
      d->ctrl[right_actuators[i]] = gr[i];
    }
    for (int s = 0; s < steps_per_tick; ++s) mj_step(m, d);
    worst = std::max(worst, (Eigen::Vector3d(d->site_xpos + 3 * pen_tip) - start).norm());
  }
  std::cout << "pen tip drift over 10 s under gravity compensation: " << worst * 1000 << " mm\n";
  EXPECT_LT(worst, 1e-3);
}

TEST(TwinModel, WithoutCompensationTheArmFalls) {
  // The same run with no motor torque: the springs alone cannot hold the
  // arm, so the test above measures the compensation, not friction.
  TwinScene scene;
  mjModel* m = scene.model();
  mjData* d = scene.data();
  scene.resetToPose("neutral");
  const int pen_tip = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
  const Eigen::Vector3d start(d->site_xpos + 3 * pen_tip);
  for (int s = 0; s < 1000; ++s) mj_step(m, d);
  EXPECT_GT((Eigen::Vector3d(d->site_xpos + 3 * pen_tip) - start).norm(), 0.02);
}

TEST(TwinModel, PenTipComplianceMatchesTheSpringStiffness) {
  TwinScene scene;
  mjModel* m = scene.model();
  mjData* d = scene.data();
  m->opt.gravity[2] = 0;  // the springs alone, without the gravity gradient
  const auto links = scene.armQposAddresses("right");
  const auto link_dofs = scene.armDofAddresses("right");
  const auto motors = scene.motorQposAddresses("right");
  const auto motor_dofs = scene.motorDofAddresses("right");
  // Heavy link damping so that the arm settles quickly; it does not change
  // the static deflection.
  for (int i = 0; i < kArmJoints; ++i) m->dof_damping[link_dofs[i]] = 30.0;
  const int pen_tip = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
  const int pen_body = m->site_bodyid[pen_tip];
  const ArmChain chain = scene.robot().armChain("base", "right_pen_tip");
  const SeriesElasticConfig sea;
  JointMatrix compliance = JointMatrix::Zero();
  for (int i = 0; i < kArmJoints; ++i) compliance(i, i) = 1.0 / sea.spring_stiffness[i];

  for (int axis = 0; axis < 3; ++axis) {
    scene.resetToPose("drawing_ready");
    JointVector locked;
    for (int i = 0; i < kArmJoints; ++i) {
      d->qpos[motors[i]] = d->qpos[links[i]];  // springs relaxed, no gravity
      locked[i] = d->qpos[links[i]];
    }
    mj_forward(m, d);
    const Eigen::Vector3d start(d->site_xpos + 3 * pen_tip);
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    force[axis] = 10.0;
    for (int s = 0; s < 4000; ++s) {
      mju_zero(d->qfrc_applied, m->nv);
      const mjtNum torque[3] = {0, 0, 0};
      mj_applyFT(m, d, force.data(), torque, d->site_xpos + 3 * pen_tip, pen_body, d->qfrc_applied);
      mj_step(m, d);
      for (int i = 0; i < kArmJoints; ++i) {
        d->qpos[motors[i]] = locked[i];
        d->qvel[motor_dofs[i]] = 0;
      }
    }
    mj_forward(m, d);
    const Eigen::Vector3d deflection = Eigen::Vector3d(d->site_xpos + 3 * pen_tip) - start;
    const Eigen::Matrix<double, 3, kArmJoints> jp = chain.jacobian(locked).topRows<3>();
    const Eigen::Vector3d expected = jp * compliance * jp.transpose() * force;
    std::cout << "10 N along base "
              << "xyz"[axis] << ": deflection " << deflection.transpose() * 1000 << " mm, springs imply "
              << expected.transpose() * 1000 << " mm, stiffness " << force.norm() / expected.norm() / 1000
              << " N/mm\n";
    EXPECT_LT((deflection - expected).norm(), 0.05 * expected.norm());
  }
}

}  // namespace
}  // namespace baxter
