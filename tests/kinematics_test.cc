// Core kinematics and dynamics, checked against independent figures: the DH
// table, published hand positions, finite differences and energy.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <fstream>

#include "model/joint_poses.h"
#include "model/model_files.h"
#include "model/robot_model.h"
#include "test_support.h"

namespace baxter {
namespace {

class Kinematics : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotModel(RobotModel::fromUrdfFile(defaultUrdfPath())); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* Kinematics::robot_ = nullptr;

Eigen::Isometry3d standardDh(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, d));
  t.translate(Eigen::Vector3d(a, 0, 0));
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return t;
}

// The standard DH table of Baxter (Ju, Yang, Ma 2014, with the URDF's
// unrounded lengths), from the s0 axis frame to the hand.
Eigen::Isometry3d handFromDh(const Eigen::Isometry3d& base_to_mount, const JointVector& q) {
  const double half_pi = M_PI / 2;
  const double d[7] = {0.27035, 0, 0.102 + 0.26242, 0, 0.10359 + 0.2707, 0, 0.115975 + 0.11355};
  const double a[7] = {0.069, 0, 0.069, 0, 0.010, 0, 0};
  const double alpha[7] = {-half_pi, half_pi, -half_pi, half_pi, -half_pi, half_pi, 0};
  const double offset[7] = {0, half_pi, 0, 0, 0, 0, 0};
  Eigen::Isometry3d t = base_to_mount * Eigen::Translation3d(0.055695, 0, 0.011038);
  for (int i = 0; i < 7; ++i) t = t * standardDh(q[i] + offset[i], d[i], a[i], alpha[i]);
  return t;
}

TEST_F(Kinematics, DhTableGivesTheSameHandPoseAsTheUrdf) {
  std::mt19937 rng(7);
  for (const std::string side : {"left", "right"}) {
    const ArmChain chain = robot_->armChain("base", side + "_hand");
    const Eigen::Isometry3d mount = robot_->linkPose(side + "_arm_mount");
    for (int trial = 0; trial < 500; ++trial) {
      const JointVector q = test::randomConfiguration(chain, rng);
      const Eigen::Isometry3d urdf = chain.tipPose(q);
      const Eigen::Isometry3d dh = handFromDh(mount, q);
      ASSERT_LT((urdf.translation() - dh.translation()).norm(), 1e-9) << side << " trial " << trial;
      ASSERT_LT(test::rotationDifference(urdf.linear(), dh.linear()), 1e-9) << side << " trial " << trial;
    }
  }
}

TEST_F(Kinematics, PublishedHandPositionsOfKnownPoses) {
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  struct Known {
    std::string pose;
    Eigen::Vector3d right_hand;  // baxter_interface / baxter_tools poses; left: y negated
  };
  const Known known[] = {{"neutral", {0.634, -0.829, 0.219}}, {"untuck", {0.571, -0.181, 0.271}}};
  for (const std::string side : {"left", "right"}) {
    const ArmChain chain = robot_->armChain("base", side + "_hand");
    const double mirror = side == "left" ? -1.0 : 1.0;
    const Eigen::Vector3d zero = chain.tipPose(JointVector::Zero()).translation();
    EXPECT_LT((zero - Eigen::Vector3d(0.79746, mirror * -0.99246, 0.32098)).norm(), 1e-5) << side << " zero";
    for (const Known& k : known) {
      const JointVector q = side == "left" ? poses.get(k.pose).left : poses.get(k.pose).right;
      Eigen::Vector3d expected = k.right_hand;
      expected.y() *= mirror;
      // The published positions are rounded to the millimetre.
      EXPECT_LT((chain.tipPose(q).translation() - expected).norm(), 1e-3) << side << " " << k.pose;
    }
  }
}

TEST_F(Kinematics, PenTipLiesOnTheApproachAxis) {
  const ArmChain hand = robot_->armChain("base", "right_hand");
  const ArmChain pen = robot_->armChain("base", "right_pen_tip");
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::randomConfiguration(hand, rng);
    const Eigen::Isometry3d h = hand.tipPose(q);
    const Eigen::Isometry3d p = pen.tipPose(q);
    EXPECT_LT((p.translation() - (h.translation() + 0.175 * h.linear().col(2))).norm(), 1e-12);
    EXPECT_LT(test::rotationDifference(p.linear(), h.linear()), 1e-12);
  }
}

TEST_F(Kinematics, HandCameraLooksAlongTheApproachAxis) {
  const ArmChain hand = robot_->armChain("base", "left_hand");
  const ArmChain camera = robot_->armChain("base", "left_hand_camera");
  const JointVector q = JointVector::Constant(0.3);
  const Eigen::Matrix3d h = hand.tipPose(q).linear();
  const Eigen::Matrix3d c = camera.tipPose(q).linear();
  EXPECT_LT((c.col(2) - h.col(2)).norm(), 1e-12);  // optical axis = hand z
  EXPECT_LT((c.col(0) + h.col(1)).norm(), 1e-12);  // image right = -hand y
  EXPECT_LT((c.col(1) - h.col(0)).norm(), 1e-12);  // image down = hand x
}

TEST_F(Kinematics, JacobianMatchesFiniteDifferences) {
  const ArmChain chain = robot_->armChain("base", "right_pen_tip");
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::randomConfiguration(chain, rng);
    const ArmJacobian jacobian = chain.jacobian(q);
    for (int j = 0; j < kArmJoints; ++j) {
      JointVector plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::Isometry3d a = chain.tipPose(plus), b = chain.tipPose(minus);
      const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
      const Eigen::AngleAxisd turn(a.linear() * b.linear().transpose());
      const Eigen::Vector3d angular = turn.axis() * turn.angle() / (2 * h);
      EXPECT_LT((linear - jacobian.col(j).head<3>()).norm(), 1e-7);
      EXPECT_LT((angular - jacobian.col(j).tail<3>()).norm(), 1e-7);
    }
  }
}

// Potential energy of the arm from the forward kinematics of each body.
double potentialEnergy(const ArmChain& chain, const JointVector& q) {
  std::array<Eigen::Isometry3d, kArmJoints> poses;
  chain.jointPoses(q, poses);
  double energy = 0;
  for (int i = 0; i < kArmJoints; ++i) {
    energy -= chain.joint(i).mass * chain.gravity().dot(poses[i] * chain.joint(i).center_of_mass);
  }
  return energy;
}

TEST_F(Kinematics, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const ArmChain chain = robot_->armChain("base", "right_pen_tip");
  std::mt19937 rng(5);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::randomConfiguration(chain, rng);
    const JointVector g = chain.gravityTorques(q);
    for (int j = 0; j < kArmJoints; ++j) {
      JointVector plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const double gradient = (potentialEnergy(chain, plus) - potentialEnergy(chain, minus)) / (2 * h);
      EXPECT_NEAR(g[j], gradient, 1e-6 * std::max(1.0, g.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_F(Kinematics, MassMatrixIsTheInverseDynamicsOfUnitAccelerations) {
  const ArmChain chain = robot_->armChain("base", "left_hand");
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::randomConfiguration(chain, rng);
    const JointMatrix h = chain.massMatrix(q);
    for (int j = 0; j < kArmJoints; ++j) {
      const JointVector column = chain.inverseDynamics(q, JointVector::Zero(), JointVector::Unit(j), false);
      EXPECT_LT((column - h.col(j)).cwiseAbs().maxCoeff(), 1e-12);
    }
    EXPECT_LT((h - h.transpose()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<JointMatrix>(h).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_F(Kinematics, CoriolisTermsFollowFromTheMassMatrix) {
  // c_i = sum_jk (dH_ij/dq_k - 1/2 dH_jk/dq_i) dq_j dq_k: RNEA's velocity
  // terms against finite differences of CRBA's inertia.
  const ArmChain chain = robot_->armChain("base", "right_pen_tip");
  std::mt19937 rng(13);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = test::randomConfiguration(chain, rng);
    JointVector dq = JointVector::Random();
    std::array<JointMatrix, kArmJoints> dh;
    for (int k = 0; k < kArmJoints; ++k) {
      JointVector plus = q, minus = q;
      plus[k] += h;
      minus[k] -= h;
      dh[k] = (chain.massMatrix(plus) - chain.massMatrix(minus)) / (2 * h);
    }
    JointVector expected = JointVector::Zero();
    for (int i = 0; i < kArmJoints; ++i) {
      for (int j = 0; j < kArmJoints; ++j) {
        for (int k = 0; k < kArmJoints; ++k) expected[i] += (dh[k](i, j) - 0.5 * dh[i](j, k)) * dq[j] * dq[k];
      }
    }
    EXPECT_LT((chain.coriolisTorques(q, dq) - expected).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST_F(Kinematics, ArmMassesIncludeGripperAndPen) {
  double left = 0, right = 0;
  const ArmChain l = robot_->armChain("base", "left_hand");
  const ArmChain r = robot_->armChain("base", "right_hand");
  for (int i = 0; i < kArmJoints; ++i) {
    left += l.joint(i).mass;
    right += r.joint(i).mass;
  }
  // 19.71 kg of arm (baxter_common v1.2.0) plus the gripper base and dummy frames;
  // the right one also carries two fingers and the 15 g pen.
  EXPECT_NEAR(left, 19.71 + 0.3, 0.01);
  EXPECT_NEAR(right - left, 2 * 0.03 + 0.015, 1e-3);
}

TEST(RobotModelErrors, NameTheFileAndTheProblem) {
  try {
    RobotModel::fromUrdfFile("/nonexistent/robot.urdf");
    FAIL() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
  }
  try {
    RobotModel::fromUrdfString("not xml at all", "broken.urdf");
    FAIL() << "no error for a broken URDF";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf"), std::string::npos) << e.what();
  }
  const RobotModel robot = RobotModel::fromUrdfFile(defaultUrdfPath());
  try {
    robot.armChain("base", "head");
    FAIL() << "no error for a chain without seven joints";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expected 7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(robot.armChain("base", "no_such_link"), std::runtime_error);
}

TEST(JointPosesErrors, NameTheFileTheFieldAndTheValue) {
  const std::string path = ::testing::TempDir() + "/poses_bad.yaml";
  std::ofstream(path) << "ready:\n  left: [0, 0, 0, 0, 0, 0, 0]\n  right: [0, 0, zero, 0, 0, 0, 0]\n";
  try {
    JointPoses::load(path);
    FAIL() << "no error for a bad value";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("right[2]"), std::string::npos) << message;
    EXPECT_NE(message.find("zero"), std::string::npos) << message;
  }
  std::ofstream(path) << "ready:\n  left: [0, 0, 0, 0, 0, 0, 0]\n  rihgt: [0, 0, 0, 0, 0, 0, 0]\n";
  EXPECT_THROW(JointPoses::load(path), std::runtime_error);
}

}  // namespace
}  // namespace baxter
