// Builds the MuJoCo model (MJCF text) of Baxter, its pen, the table and the
// sheet from the project's URDF and a scene description, so that no figure
// of the robot is typed twice.
#pragma once

#include <array>
#include <string>

#include "backend/twin_config.h"
#include "model/joint_poses.h"
#include "model/scene_config.h"

namespace baxter {

// What to put in the generated model.
struct MjcfOptions {
  // Series elastic actuators (motor side, spring, link side) on every arm
  // joint; false gives the rigid arm used by the parity tests.
  bool series_elastic = true;
  // Table, drawing board, sheet, lights and cameras.
  bool include_scene = true;
  // With the scene: the table, the drawing board and the sheet (false: the
  // floor alone, nothing within the arms' reach).
  bool include_workspace = true;
  double timestep = 0.001;  // s
  // The scene as it truly is; its camera intrinsics set the camera's fovy.
  SceneConfig scene;
  SeriesElasticConfig actuators;
  // Where the real hand camera sits in its nominal frame (mounting error).
  Eigen::Isometry3d camera_mount_error = Eigen::Isometry3d::Identity();
  // m, where the real pen sits in its nominal frame (right_pen): the pen
  // held off its model in the gripper.
  Eigen::Vector3d pen_mount_error = Eigen::Vector3d::Zero();
  // Sliding friction of the felt tip on the paper.
  double pen_friction = 0.3;
  PenContactConfig pen_contact;
};

// MJCF text for MuJoCo 2.2 from a URDF file, with the named poses written as
// keyframes; throws naming the file on any error.
std::string buildMjcf(const std::string& urdf_path, const JointPoses& poses, const MjcfOptions& options);

// The paper texture's width and height in pixels, {0, 0} when the scene
// has no sheet (known before the model is built).
std::array<int, 2> paperTextureSize(const MjcfOptions& options);

// MJCF text of the contact fixture: the right hand's pen, its felt tip and
// its contact exactly as buildMjcf writes them, the table and the sheet of
// options.scene, but no robot: the pen hangs from a carrier of carrier_mass
// (kg) on two slide joints along the sheet's x and z (z into the paper),
// each driven by a force actuator of the same name; no gravity.
std::string buildPenOnPaperMjcf(const std::string& urdf_path, const MjcfOptions& options,
                                double carrier_mass);

// Names of the fixture's carrier body and its slide joints.
inline constexpr const char* kPenCarrierName = "pen_carrier";
inline constexpr const char* kPenCarrierSlideX = "pen_carrier_x";
inline constexpr const char* kPenCarrierSlideZ = "pen_carrier_z";

// Name of the sheet's texture in the generated model.
inline constexpr const char* kPaperTextureName = "paper";
// Names of Baxter's three cameras and of the overview camera in the
// generated model (a camera takes its URDF link's name).
inline constexpr const char* kLeftHandCameraName = "left_hand_camera";
inline constexpr const char* kRightPenName = "right_pen";
inline constexpr const char* kRightHandCameraName = "right_hand_camera";
inline constexpr const char* kHeadCameraName = "head_camera";
inline constexpr const char* kOverviewCameraName = "overview";
// Suffix of the motor-side hinge and of the spring tendon of an arm joint.
inline constexpr const char* kMotorJointSuffix = "_motor";
inline constexpr const char* kSpringTendonSuffix = "_spring";

}  // namespace baxter
