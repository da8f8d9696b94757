// Parity of the core's kinematics and dynamics with MuJoCo's own, on the
// rigid version of the same arms, at random configurations of both arms.
#include <gtest/gtest.h>

#include <iostream>
#include <vector>

#include "model/model_files.h"
#include "test_support.h"
#include "twin_scene.h"

namespace baxter {
namespace {

constexpr int kConfigurations = 1000;

class Parity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TwinSceneOptions options;
    options.mjcf.series_elastic = false;
    options.mjcf.include_scene = false;
    scene_ = new TwinScene(options);
  }
  static void TearDownTestSuite() { delete scene_; }

  // Puts random configurations of both arms into MuJoCo and runs check for
  // each arm that has the tip frame, with its core chain.
  template <typename Check>
  void forRandomConfigurations(const std::string& tip_suffix, Check check) {
    std::vector<std::string> sides;
    for (const std::string side : {"left", "right"}) {
      if (scene_->robot().hasLink(side + tip_suffix)) sides.push_back(side);
    }
    mjModel* m = scene_->model();
    mjData* d = scene_->data();
    std::mt19937 rng(2024);
    for (int trial = 0; trial < kConfigurations; ++trial) {
      mj_resetData(m, d);
      std::map<std::string, JointVector> q;
      for (const std::string side : {"left", "right"}) {
        const ArmChain chain = scene_->robot().armChain("base", side + "_hand");
        q[side] = test::randomConfiguration(chain, rng);
        const auto adr = scene_->armQposAddresses(side);
        for (int i = 0; i < kArmJoints; ++i) d->qpos[adr[i]] = q[side][i];
      }
      mj_forward(m, d);
      for (const std::string& side : sides) {
        check(side, scene_->robot().armChain("base", side + tip_suffix), q[side], trial);
      }
    }
  }

  static TwinScene* scene_;
};
TwinScene* Parity::scene_ = nullptr;

TEST_F(Parity, ForwardKinematicsOfEveryArmFrame) {
  double worst_position = 0, worst_rotation = 0;
  for (const std::string tip : {"_hand", "_gripper", "_hand_camera", "_wrist"}) {
    forRandomConfigurations(
        tip, [&](const std::string& side, const ArmChain& chain, const JointVector& q, int) {
          const int site = mujocoId(scene_->model(), mjOBJ_SITE, side + tip);
          const Eigen::Isometry3d pose = chain.tipPose(q);
          const Eigen::Map<const Eigen::Vector3d> position(scene_->data()->site_xpos + 3 * site);
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(
              scene_->data()->site_xmat + 9 * site);
          worst_position = std::max(worst_position, (pose.translation() - position).norm());
          worst_rotation = std::max(worst_rotation, test::rotationDifference(pose.linear(), rotation));
        });
  }
  std::cout << "worst frame position error " << worst_position << " m, rotation " << worst_rotation << "\n";
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
}

TEST_F(Parity, PenTipForwardKinematics) {
  double worst = 0;
  forRandomConfigurations(
      "_pen_tip", [&](const std::string&, const ArmChain& chain, const JointVector& q, int) {
        const int site = mujocoId(scene_->model(), mjOBJ_SITE, "right_pen_tip");
        const Eigen::Map<const Eigen::Vector3d> position(scene_->data()->site_xpos + 3 * site);
        worst = std::max(worst, (chain.tipPose(q).translation() - position).norm());
      });
  std::cout << "worst pen tip error " << worst << " m\n";
  EXPECT_LT(worst, 1e-9);
}

TEST_F(Parity, JacobianOfThePenTipAndTheCamera) {
  const mjModel* m = scene_->model();
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  double worst = 0;
  for (const std::string tip : {"_pen_tip", "_hand_camera"}) {
    forRandomConfigurations(
        tip, [&](const std::string& side, const ArmChain& chain, const JointVector& q, int) {
          mj_jacSite(m, scene_->data(), jacp.data(), jacr.data(), mujocoId(m, mjOBJ_SITE, side + tip));
          const ArmJacobian jacobian = chain.jacobian(q);
          const auto dof = scene_->armDofAddresses(side);
          for (int i = 0; i < kArmJoints; ++i) {
            for (int r = 0; r < 3; ++r) {
              worst = std::max(worst, std::abs(jacobian(r, i) - jacp[r * m->nv + dof[i]]));
              worst = std::max(worst, std::abs(jacobian(3 + r, i) - jacr[r * m->nv + dof[i]]));
            }
          }
        });
  }
  std::cout << "worst Jacobian element error " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

TEST_F(Parity, GravityTorques) {
  const mjModel* m = scene_->model();
  std::vector<mjtNum> bias(m->nv);
  double worst = 0;
  forRandomConfigurations("_hand",
                          [&](const std::string& side, const ArmChain& chain, const JointVector& q, int) {
                            mj_rne(m, scene_->data(), 0, bias.data());  // qvel = 0: gravity only
                            const JointVector g = chain.gravityTorques(q);
                            const auto dof = scene_->armDofAddresses(side);
                            double error = 0;
                            for (int i = 0; i < kArmJoints; ++i)
                              error = std::max(error, std::abs(g[i] - bias[dof[i]]));
                            worst = std::max(worst, error / g.cwiseAbs().maxCoeff());
                          });
  std::cout << "worst relative G error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST_F(Parity, JointSpaceInertia) {
  const mjModel* m = scene_->model();
  std::vector<mjtNum> dense(m->nv * m->nv);
  double worst = 0;
  forRandomConfigurations("_hand",
                          [&](const std::string& side, const ArmChain& chain, const JointVector& q, int) {
                            mj_fullM(m, dense.data(), scene_->data()->qM);
                            const JointMatrix h = chain.massMatrix(q);
                            const auto dof = scene_->armDofAddresses(side);
                            double error = 0;
                            for (int i = 0; i < kArmJoints; ++i) {
                              for (int j = 0; j < kArmJoints; ++j) {
                                error = std::max(error, std::abs(h(i, j) - dense[dof[i] * m->nv + dof[j]]));
                              }
                            }
                            worst = std::max(worst, error / h.cwiseAbs().maxCoeff());
                          });
  std::cout << "worst relative H error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

TEST_F(Parity, CoriolisAndCentrifugalTorques) {
  mjModel* m = scene_->model();
  mjData* d = scene_->data();
  std::vector<mjtNum> with_velocity(m->nv), gravity_only(m->nv);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> speed(-1.5, 1.5);
  double worst = 0;
  forRandomConfigurations(
      "_hand", [&](const std::string& side, const ArmChain& chain, const JointVector& q, int) {
        mj_rne(m, d, 0, gravity_only.data());
        JointVector dq;
        for (int i = 0; i < kArmJoints; ++i) dq[i] = speed(rng);
        const auto dof = scene_->armDofAddresses(side);
        for (int i = 0; i < kArmJoints; ++i) d->qvel[dof[i]] = dq[i];
        mj_fwdVelocity(m, d);
        mj_rne(m, d, 0, with_velocity.data());
        for (int i = 0; i < kArmJoints; ++i) d->qvel[dof[i]] = 0;
        const JointVector c = chain.coriolisTorques(q, dq);
        double error = 0;
        for (int i = 0; i < kArmJoints; ++i) {
          error = std::max(error, std::abs(c[i] - (with_velocity[dof[i]] - gravity_only[dof[i]])));
        }
        worst = std::max(worst, error / std::max(1e-3, c.cwiseAbs().maxCoeff()));
      });
  std::cout << "worst relative C(q,dq)dq error " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace baxter
