// The simulated world as one object: Baxter (series elastic or rigid), the
// table and the sheet with its dots, built from the URDF and a scene
// description, with cameras rendered on request.
#pragma once

#include <future>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mjcf_writer.h"
#include "model/joint_poses.h"
#include "model/robot_model.h"
#include "mujoco_model.h"

namespace baxter {

class OffscreenRenderer;

// Where the model comes from and what goes in it.
struct TwinSceneOptions {
  std::string urdf_path;   // default: models/baxter.urdf
  std::string poses_path;  // default: models/poses.yaml
  MjcfOptions mjcf;
  // Creates the renderer in a background thread, begun as the scene is
  // built: the OpenGL context meanwhile, then MuJoCo's rendering context
  // with every texture and a picture of the left hand camera and of the
  // overview camera, which has the software renderer compile what it draws
  // with. The first picture asked later waits only for what is left of it.
  // Otherwise the first picture creates the renderer itself.
  bool background_renderer = false;
};

class TwinScene {
 public:
  explicit TwinScene(TwinSceneOptions options = {});
  ~TwinScene();
  TwinScene(const TwinScene&) = delete;
  TwinScene& operator=(const TwinScene&) = delete;

  mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_.get(); }
  const RobotModel& robot() const { return robot_; }
  const JointPoses& poses() const { return poses_; }
  const MjcfOptions& mjcfOptions() const { return options_.mjcf; }
  const std::string& mjcf() const { return mjcf_; }
  // What MuJoCo warned about while compiling the model.
  const std::vector<std::string>& compileWarnings() const { return warnings_; }

  // Resets the simulation to a named keyframe (from models/poses.yaml).
  void resetToPose(const std::string& pose_name);

  // qpos / qvel addresses of the link-side hinges of one arm, s0 ... w2.
  std::array<int, kArmJoints> armQposAddresses(const std::string& side) const;
  std::array<int, kArmJoints> armDofAddresses(const std::string& side) const;
  // The same for the motor-side hinges (series elastic model only).
  std::array<int, kArmJoints> motorQposAddresses(const std::string& side) const;
  std::array<int, kArmJoints> motorDofAddresses(const std::string& side) const;
  // Actuator ids of one arm, s0 ... w2.
  std::array<int, kArmJoints> actuatorIds(const std::string& side) const;

  // Link-side joint positions of one arm.
  JointVector armPositions(const std::string& side) const;

  // The paper as an image in sheet coordinates: row 0 along the sheet's top
  // edge (most negative y), column 0 along its left edge, texture_px_per_mm
  // pixels per millimetre, BGR. Call paperChanged() after drawing into it.
  cv::Mat& paper() { return paper_; }
  // The region of paper() that changed (default: all of it); only changed
  // regions are sent to the renderer.
  void paperChanged(const cv::Rect& region = cv::Rect(0, 0, 1 << 30, 1 << 30));
  // Pixel of the paper image that contains a sheet point (metres).
  cv::Point2d paperPixel(const Eigen::Vector2d& sheet_point) const;

  // Renders the left hand camera with the configured intrinsics (BGR).
  cv::Mat renderLeftHandCamera();
  // The intrinsics the left hand camera renders with from now on (another
  // window of its sensor); at most the model's offscreen buffer.
  void setLeftHandCameraIntrinsics(const CameraIntrinsics& intrinsics) {
    options_.mjcf.scene.left_hand_camera = intrinsics;
  }
  const CameraIntrinsics& leftHandCameraIntrinsics() const { return options_.mjcf.scene.left_hand_camera; }
  // The same in two steps (OffscreenRenderer::prepareCamera, drawPrepared):
  // the scene of this instant, then the picture, which may be drawn in
  // another thread while the simulation steps on. Nothing of the scene may
  // be prepared or rendered again before the drawing is done.
  void prepareLeftHandCamera();
  // Any camera of the model by name (kLeftHandCameraName, ...), with these
  // intrinsics.
  void prepareCamera(const std::string& camera_name, const CameraIntrinsics& intrinsics);
  cv::Mat drawPreparedCamera();
  // Renders the overview camera at the given size (BGR).
  cv::Mat renderOverview(int width, int height);

 private:
  struct RendererStart;
  void startRenderer();
  void continueRenderer();
  OffscreenRenderer& renderer();
  void paintPaper();
  // Copies the changed part of paper() into the model's texture; returns
  // that rectangle in the texture's pixels (empty when nothing changed).
  cv::Rect copyPaperToModel();

  TwinSceneOptions options_;
  RobotModel robot_;
  JointPoses poses_;
  std::string mjcf_;
  std::vector<std::string> warnings_;
  MjModelPtr model_;
  MjDataPtr data_;
  cv::Mat paper_;
  cv::Rect paper_dirty_;  // of paper_, not yet in the model's texture
  int paper_texture_ = -1;
  std::unique_ptr<OffscreenRenderer> renderer_;
  // The renderer being created in the background (destroying the future
  // waits for its thread), and what its thread waits for once it has the
  // OpenGL context. Declared last, the promise goes first when a
  // constructor throws: the thread then ends instead of waiting.
  std::future<std::unique_ptr<OffscreenRenderer>> renderer_job_;
  std::promise<std::unique_ptr<RendererStart>> renderer_start_;
};

}  // namespace baxter
