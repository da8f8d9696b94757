// Everything a control tick needs from the arm's kinematics and dynamics at
// the measured state, computed once per tick from one forward kinematics
// pass (as Pinocchio's computeAllTerms does) and shared by the pen force
// estimate and the controller's law. Fixed-size Eigen types only: computing
// the terms allocates nothing.
#pragma once

#include "model/arm_chain.h"

namespace baxter {

// The chain's terms at one state (q, dq), base frame.
struct ArmTerms {
  ChainPoses joint_poses;                                      // baseMjoint_i
  Eigen::Isometry3d tip_pose = Eigen::Isometry3d::Identity();  // baseMtip, the pen tip
  ArmJacobian jacobian = ArmJacobian::Zero();                  // of the tip origin
  JointMatrix mass_matrix = JointMatrix::Zero();               // H(q), kg·m^2
  JointVector coriolis = JointVector::Zero();                  // C(q, dq) dq, N·m
  JointVector gravity = JointVector::Zero();                   // G(q), N·m
};

// Fills terms for the chain at joint positions q and velocities dq; each
// term equals what the ArmChain method of the same name gives.
void computeAllTerms(const ArmChain& chain, const JointVector& q, const JointVector& dq, ArmTerms& terms);

}  // namespace baxter
