// The MuJoCo twin behind the backend contract: a simulated Baxter that
// behaves like the real one (series elastic arms, Baxter's own joint
// controllers and their modes, the command timeout, a deliberately wrong
// gravity model, noisy effort sensing), a pen that inks the paper, and a
// hand camera rendered on request.
#pragma once

#include <algorithm>
#include <cmath>

#include <future>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/sheet_ink.h"
#include "backend/simulation_truth.h"
#include "backend/twin_config.h"
#include "pen_friction.h"
#include "twin_scene.h"
#include "vision/lens_distortion.h"

namespace baxter {

// Baxter's three cameras. The left hand camera is the drawing's, with the
// scenario's intrinsics and perturbations (mounting and intrinsics errors);
// the right hand camera (looking along the pen) and the head camera render
// where the URDF puts them, with their nominal intrinsics. Every camera gets
// the scenario's picture effects.
enum class TwinCamera { kLeftHand = 0, kRightHand = 1, kHead = 2 };
inline constexpr int kTwinCameras = 3;
// Baxter's name of a camera (left_hand_camera, right_hand_camera, head_camera).
const char* cameraName(TwinCamera camera);

// When a twin makes its camera renderer: in a background thread as it is
// built (a drawing's first picture then waits for little), or at its first
// picture (a twin that may take none spends nothing on it).
enum class TwinRendering { kInBackground, kOnFirstPicture };

class MujocoTwin : public RobotBackend, public SimulationTruth, public SheetInk {
 public:
  // Builds the twin; throws naming the file or field on a set-up error. Empty
  // paths mean the models/ folder's files.
  explicit MujocoTwin(const TwinConfig& config, const std::string& urdf_path = "",
                      const std::string& poses_path = "",
                      TwinRendering rendering = TwinRendering::kInBackground);
  ~MujocoTwin() override;

  // RobotBackend
  void read(RobotState& state) override;
  void write(ArmSide arm, const ArmCommand& command) override;
  void setPositionSpeedRatio(ArmSide arm, double ratio) override;
  bool grabLeftHandImage(CameraFrame& frame) override;
  void setLeftHandCameraResolution(int width, int height) override;
  double time() const override;
  void waitForNextTick() override;
  double controlPeriod() const override { return config_.control_period; }
  std::string description() const override;

  // SimulationTruth
  Eigen::Isometry3d trueSheetPose() const override;
  Eigen::Isometry3d trueHandCameraMount() const override;
  Eigen::Vector3d truePenTipOffset() const override;
  double truePenForce() const override { return pen_force_; }
  Eigen::Vector3d truePenTipInSheet() const override;
  const cv::Mat& inkImage() const override { return ink_; }
  double inkPixelsPerMetre() const override;  // SheetInk's too
  const std::vector<ContactInterval>& contactTimeline() const override { return contacts_; }

  // Simulation only: the world itself, the configuration it was built from,
  // the robot's own (wrong) model of an arm.
  TwinScene& scene() { return *scene_; }
  const TwinScene& scene() const { return *scene_; }
  const TwinConfig& config() const { return config_; }
  const ArmChain& internalModel(ArmSide arm) const;
  // Appends every physics step's motor torques (d->ctrl) to sink while it
  // is set, for replaying the same physics; nullptr stops.
  void recordMotorTorques(std::vector<double>* sink) { torque_sink_ = sink; }
  // The true pen tip position in the robot base frame, m.
  Eigen::Vector3d truePenTip() const;
  // A camera's picture of this instant drawn beside the physics (served
  // over ROS, a picture must not stall the robot's loop): the scene is taken
  // now, the picture drawn in another thread while the simulation steps on;
  // one picture at a time, false while the previous one is still drawn.
  bool startCameraImage(TwinCamera camera);
  // The picture started last, once drawn (false before, and after it was
  // taken); camera, when given, says whose it is.
  bool takeCameraImage(CameraFrame& frame, TwinCamera* camera = nullptr);
  // A camera's picture of this instant, drawn now. Both are the camera's
  // own, through its lens (perturbations.lens_distortion); the backend's
  // grabLeftHandImage takes out what the camera reports of its lens.
  CameraFrame cameraImage(TwinCamera camera);
  // What a camera reports of its lens (camera_info's D): the left hand
  // camera's lens_distortion when lens_distortion_reported, else none.
  LensCoefficients reportedLensDistortion(TwinCamera camera) const;
  // One of Baxter's modes (1280x800 and its centred windows) for a camera;
  // throws naming the size otherwise.
  void setCameraResolution(TwinCamera camera, int width, int height);
  // A disabled (or stopped) Baxter's motors are unpowered ("Power to
  // motors is OFF"): the arm sinks under gravity against its gear trains'
  // friction until it rests. Powered again, it holds where it is.
  void setArmPowered(ArmSide arm, bool powered);
  bool armPowered(ArmSide arm) const;
  // Baxter's joint_command_timeout, s: non-positive, NaN and infinite
  // values are ignored (the arm would never hold), longer ones than 5 s
  // taken as 5 s, as the served twin does.
  void setCommandTimeout(double seconds) {
    if (seconds > 0 && std::isfinite(seconds)) config_.command_timeout = std::min(seconds, 5.0);
  }

  // SheetInk: ink put on the paper by someone other than the robot goes
  // into the paper texture and, where at least half dark, into the truth
  // ink image; the sheet is a fixed body of the world, moved in place.
  cv::Size inkImageSize() const override { return ink_.size(); }
  cv::Point2d inkPixel(const Eigen::Vector2d& sheet_point) const override;  // SimulationTruth's too
  void addInk(const cv::Mat& mask) override;
  void moveSheetInPlane(const Eigen::Vector2d& shift, double rotation) override;

 private:
  struct Arm;
  void jointControlStep(Arm& arm);
  void updateGravityModels();
  void updateInk();
  void inkSegment(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double width);
  void slipPen(double along);
  void prepareCameraPicture(TwinCamera camera);
  cv::Mat drawCameraPicture(TwinCamera camera);

  TwinConfig config_;
  bool sheet_moved_ = false;  // the scenario's sheet move (Perturbations::sheet_move_time_s) is done
  double pen_slip_ = 0.0;     // m along the pen, once the scenario's slip (pen_slip_time_s) happened
  bool pen_slipped_ = false;
  std::vector<int> pen_geoms_;  // the pen's and its tip's geoms, which a slip moves
  std::unique_ptr<TwinScene> scene_;
  std::unique_ptr<Arm> left_;
  std::unique_ptr<Arm> right_;
  ArmChain right_pen_chain_;  // the robot's own model, to the pen tip
  ArmChain true_pen_chain_;   // the URDF's, for ground truth
  std::mt19937_64 sensor_rng_;
  std::mt19937_64 camera_rng_;
  LensRemap through_lens_{LensRemap::Direction::kThroughLens};  // drawCameraPicture's
  LensRemap out_of_lens_{LensRemap::Direction::kOutOfLens};     // grabLeftHandImage's
  int steps_per_tick_ = 2;
  Eigen::Isometry3d sheet_pose_;
  Eigen::Isometry3d robot_to_sheet_;  // oMr
  int pen_geom_ = -1;
  int paper_geom_ = -1;
  // The tip's Coulomb friction, unless MuJoCo's solver has it (PenContactConfig).
  std::unique_ptr<PenFriction> pen_friction_;
  double pen_force_ = 0.0;
  bool inking_ = false;
  Eigen::Vector2d last_ink_point_ = Eigen::Vector2d::Zero();
  cv::Mat ink_;
  std::vector<ContactInterval> contacts_;
  bool in_contact_ = false;
  std::vector<double>* torque_sink_ = nullptr;
  std::future<cv::Mat> camera_job_;
  double camera_job_time_ = 0.0;
  CameraIntrinsics camera_job_intrinsics_;
  TwinCamera camera_job_camera_ = TwinCamera::kLeftHand;
  // Each camera at its full sensor (the left hand camera in its drawing
  // window): as it truly renders, and as the robot reports it; the window
  // open now, in both.
  CameraIntrinsics true_sensor_[kTwinCameras];
  CameraIntrinsics reported_sensor_[kTwinCameras];
  CameraIntrinsics true_camera_[kTwinCameras];
  CameraIntrinsics reported_camera_[kTwinCameras];
};

}  // namespace baxter
