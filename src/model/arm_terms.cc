#include "model/arm_terms.h"

namespace baxter {

void computeAllTerms(const ArmChain& chain, const JointVector& q, const JointVector& dq, ArmTerms& terms) {
  chain.jointPoses(q, terms.joint_poses);
  terms.tip_pose = chain.tipPose(terms.joint_poses);
  terms.jacobian = chain.jacobian(terms.joint_poses);
  terms.mass_matrix = chain.massMatrix(terms.joint_poses);
  terms.coriolis = chain.inverseDynamics(terms.joint_poses, dq, JointVector::Zero(), false);
  terms.gravity = chain.inverseDynamics(terms.joint_poses, JointVector::Zero(), JointVector::Zero(), true);
}

}  // namespace baxter
