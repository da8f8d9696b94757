#include "mujoco_twin.h"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "model/model_files.h"

namespace baxter {

namespace {

// Ink colour on the paper: a dark blue-black felt tip (BGR).
const cv::Scalar kInkColour(60, 25, 20);

double clampValue(double value, double low, double high) { return std::min(std::max(value, low), high); }

Eigen::Isometry3d mountError(const Perturbations& p) {
  const Eigen::Vector3d r = p.camera_rotation_deg * M_PI / 180.0;
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  error.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  error.translation() = p.camera_offset_mm / 1000.0;
  return error;
}

void checkConfig(const TwinConfig& c) {
  auto require = [](bool ok, const std::string& field, double value, const std::string& rule) {
    if (!ok)
      throw std::runtime_error("twin configuration: " + field + " = " + std::to_string(value) + ": " + rule);
  };
  require(c.physics_timestep > 0 && c.physics_timestep <= 0.001, "physics_timestep", c.physics_timestep,
          "must be in (0, 0.001] s");
  const double ratio = c.control_period / c.physics_timestep;
  require(c.control_period > 0 && std::abs(ratio - std::round(ratio)) < 1e-9, "control_period",
          c.control_period, "must be a whole number of physics steps");
  require(c.command_timeout > 0, "command_timeout", c.command_timeout, "must be positive");
  require(c.position_speed_ratio >= 0 && c.position_speed_ratio <= 1, "position_speed_ratio",
          c.position_speed_ratio, "must be in [0, 1]");
  require(c.perturbations.spring_stiffness_scale > 0, "perturbations.spring_stiffness_scale",
          c.perturbations.spring_stiffness_scale, "must be positive");
  require(c.perturbations.gravity_model_mass_error >= 0 && c.perturbations.gravity_model_mass_error < 1,
          "perturbations.gravity_model_mass_error", c.perturbations.gravity_model_mass_error,
          "must be in [0, 1)");
  require(c.ink.force_threshold > 0, "ink.force_threshold", c.ink.force_threshold, "must be positive");
  require(c.ink.full_force > c.ink.force_threshold, "ink.full_force", c.ink.full_force,
          "must exceed ink.force_threshold");
}

// A moving reference waits for a link that lags it by more than limit
// (rad) in the direction of the move: Baxter's joints do not run above the
// speed they were given to catch up a lag, as a pure position loop on a
// spring would (the link overshot its velocity limit by a third). The
// reference never moves back, so a load still meets the full position loop.
void holdLead(JointVector& step, const JointVector& lead, double limit) {
  if (limit <= 0) return;
  for (int i = 0; i < kArmJoints; ++i) {
    if (step[i] > 0) {
      step[i] = std::max(0.0, std::min(step[i], limit - lead[i]));
    } else if (step[i] < 0) {
      step[i] = std::min(0.0, std::max(step[i], -limit - lead[i]));
    }
  }
}

}  // namespace

// One arm's controller state and its addresses in the MuJoCo model.
struct MujocoTwin::Arm {
  ArmSide side;
  ArmChain nominal;   // the URDF's model
  ArmChain internal;  // the robot's own model, masses a little wrong
  std::array<double, kArmJoints> mass_scale;
  std::array<int, kArmJoints> link_qpos, link_dof, motor_qpos, motor_dof, actuator;
  JointVector stiffness;    // nominal spring stiffness, what the robot believes
  JointVector motor_limit;  // N·m
  ArmLimits limits;
  CommandMode mode = CommandMode::kPosition;
  JointVector command = JointVector::Zero();
  JointVector reference = JointVector::Zero();           // after the speed ratio
  JointVector reference_velocity = JointVector::Zero();  // velocity mode, after its lag
  JointVector integral = JointVector::Zero();
  JointVector gravity = JointVector::Zero();  // of the internal model, last tick
  // rad, the encoders' calibration error (Perturbations::joint_offset_mrad).
  JointVector joint_offset = JointVector::Zero();
  double last_command_time = 0.0;
  double speed_ratio = 0.3;
  bool commanded = false;
  bool powered = true;

  JointVector linkPositions(const mjData* d) const {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) q[i] = d->qpos[link_qpos[i]];
    return q;
  }
  // What the joint encoders read (and Baxter's own joint loops servo on):
  // the link positions plus the arm's calibration error.
  JointVector measuredPositions(const mjData* d) const { return linkPositions(d) + joint_offset; }
  JointVector linkVelocities(const mjData* d) const {
    JointVector v;
    for (int i = 0; i < kArmJoints; ++i) v[i] = d->qvel[link_dof[i]];
    return v;
  }
  JointVector springDeflection(const mjData* d) const {
    JointVector x;
    for (int i = 0; i < kArmJoints; ++i) x[i] = d->qpos[motor_qpos[i]] - d->qpos[link_qpos[i]];
    return x;
  }
  void holdCurrentPosition(const mjData* d) {
    mode = CommandMode::kPosition;
    command = measuredPositions(d);
    reference = command;
  }
};

MujocoTwin::MujocoTwin(const TwinConfig& config, const std::string& urdf_path, const std::string& poses_path,
                       TwinRendering rendering)
    : config_(config), sensor_rng_(config.seed), camera_rng_(config.seed ^ 0x9e3779b97f4a7c15ULL) {
  checkConfig(config_);
  TwinSceneOptions options;
  options.urdf_path = urdf_path;
  options.poses_path = poses_path;
  options.mjcf.series_elastic = true;
  options.mjcf.include_scene = true;
  options.mjcf.include_workspace = config_.workspace;
  options.mjcf.timestep = config_.physics_timestep;
  options.mjcf.scene = config_.scene;
  // The camera as it truly is: the rendering follows the true intrinsics,
  // the robot reports the nominal ones.
  const Perturbations& p = config_.perturbations;
  CameraIntrinsics& truth = options.mjcf.scene.left_hand_camera;
  truth.fx *= p.focal_length_scale;
  truth.fy *= p.focal_length_scale;
  truth.cx += p.principal_point_shift_x;
  truth.cy += p.principal_point_shift_y;
  options.mjcf.actuators = config_.actuators;
  for (double& k : options.mjcf.actuators.spring_stiffness) k *= p.spring_stiffness_scale;
  true_sensor_[0] = true_camera_[0] = truth;
  reported_sensor_[0] = reported_camera_[0] = config_.scene.left_hand_camera;
  // The right hand camera, a hand camera like the left one, nominal; the
  // head camera opens at its full sensor.
  true_sensor_[1] = reported_sensor_[1] = CameraIntrinsics{};
  true_camera_[1] = reported_camera_[1] = CameraIntrinsics{};
  true_sensor_[2] = reported_sensor_[2] = headCameraIntrinsics();
  true_camera_[2] = reported_camera_[2] = headCameraIntrinsics();
  options.mjcf.camera_mount_error = mountError(p);
  options.mjcf.pen_mount_error = p.pen_tip_offset_mm / 1000.0;
  options.mjcf.pen_friction = p.pen_friction;
  options.mjcf.pen_contact = config_.pen_contact;
  // The first picture is wanted a second or two of robot time after the
  // start: its renderer is made meanwhile, beside the simulation.
  options.background_renderer = rendering == TwinRendering::kInBackground;
  scene_ = std::make_unique<TwinScene>(options);

  steps_per_tick_ = static_cast<int>(std::lround(config_.control_period / config_.physics_timestep));
  sheet_pose_ = config_.scene.sheet.robotMsheet();
  robot_to_sheet_ = sheet_pose_.inverse();
  const mjModel* m = scene_->model();
  pen_geom_ = mujocoId(m, mjOBJ_GEOM, "right_pen_tip_contact");
  paper_geom_ = config_.workspace ? mujocoId(m, mjOBJ_GEOM, "paper") : -1;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (name && std::string(name).rfind(kRightPenName, 0) == 0) pen_geoms_.push_back(g);
  }
  if (!config_.pen_contact.solver_friction) {
    pen_friction_ = std::make_unique<PenFriction>(m, pen_geom_, p.pen_friction);
  }
  ink_ = cv::Mat::zeros(scene_->paper().size(), CV_8UC1);

  std::mt19937_64 model_rng(config_.seed * 7919 + 17);
  std::uniform_real_distribution<double> mass_error(-p.gravity_model_mass_error, p.gravity_model_mass_error);
  // A stream of its own: the mass errors of a seed stay what they were.
  std::mt19937_64 offset_rng(config_.seed * 104729 + 31);
  std::uniform_real_distribution<double> joint_offset(-p.joint_offset_mrad, p.joint_offset_mrad);
  auto makeArm = [&](ArmSide side) {
    auto arm = std::make_unique<Arm>();
    arm->side = side;
    const std::string name = sideName(side);
    arm->nominal = scene_->robot().armChain("base", name + "_hand");
    for (double& s : arm->mass_scale) s = 1.0 + mass_error(model_rng);
    for (int i = 0; i < kArmJoints; ++i) arm->joint_offset[i] = joint_offset(offset_rng) / 1000.0;
    arm->internal = arm->nominal.withMassScale(arm->mass_scale);
    arm->link_qpos = scene_->armQposAddresses(name);
    arm->link_dof = scene_->armDofAddresses(name);
    arm->motor_qpos = scene_->motorQposAddresses(name);
    arm->motor_dof = scene_->motorDofAddresses(name);
    arm->actuator = scene_->actuatorIds(name);
    for (int i = 0; i < kArmJoints; ++i) {
      arm->stiffness[i] = config_.actuators.spring_stiffness[i];
      arm->motor_limit[i] = config_.actuators.motor_torque_limit[i];
    }
    arm->limits = ArmLimits::of(arm->nominal);
    arm->speed_ratio = config_.position_speed_ratio;
    return arm;
  };
  left_ = makeArm(ArmSide::kLeft);
  right_ = makeArm(ArmSide::kRight);
  // The robot's model of the drawing arm out to the pen tip, with the same
  // mass errors as its gravity model.
  const ArmChain model_pen_chain = scene_->robot().armChain("base", "right_pen_tip");
  right_pen_chain_ = model_pen_chain.withMassScale(right_->mass_scale);
  // The tip frame turns with the pen's (right_pen_tip_joint has no
  // rotation): the offset, in the pen's frame, moves the tip by as much.
  true_pen_chain_ = model_pen_chain.withTip(
      "right_pen_tip", model_pen_chain.lastJointToTip() * Eigen::Translation3d(p.pen_tip_offset_mm / 1000.0));

  scene_->resetToPose(config_.initial_pose);
  mjData* d = scene_->data();
  left_->holdCurrentPosition(d);
  right_->holdCurrentPosition(d);
  updateGravityModels();
}

MujocoTwin::~MujocoTwin() = default;

std::string MujocoTwin::description() const {
  return "MuJoCo " + mujocoVersion() + " twin of Baxter (seed " + std::to_string(config_.seed) + ")";
}

double MujocoTwin::time() const { return scene_->data()->time; }

const ArmChain& MujocoTwin::internalModel(ArmSide arm) const {
  return arm == ArmSide::kLeft ? left_->internal : right_->internal;
}

void MujocoTwin::setPositionSpeedRatio(ArmSide arm, double ratio) {
  if (!std::isfinite(ratio)) return;
  (arm == ArmSide::kLeft ? *left_ : *right_).speed_ratio = clampValue(ratio, 0.0, 1.0);
}

void MujocoTwin::setArmPowered(ArmSide side, bool powered) {
  Arm& arm = side == ArmSide::kLeft ? *left_ : *right_;
  if (powered && !arm.powered) {
    arm.holdCurrentPosition(scene_->data());
    arm.integral.setZero();
    arm.commanded = false;
  }
  arm.powered = powered;
}

bool MujocoTwin::armPowered(ArmSide side) const {
  return (side == ArmSide::kLeft ? *left_ : *right_).powered;
}

void MujocoTwin::write(ArmSide side, const ArmCommand& command) {
  Arm& arm = side == ArmSide::kLeft ? *left_ : *right_;
  if (!arm.powered) return;                 // an unpowered arm takes no command
  if (!command.values.allFinite()) return;  // Baxter drops malformed commands
  const mjData* d = scene_->data();
  const bool mode_changed = command.mode != arm.mode;
  arm.mode = command.mode;
  arm.command = limitedCommand(command, arm.limits);
  // Position and velocity modes start from where the arm is.
  if (mode_changed && command.mode != CommandMode::kTorque) {
    arm.reference = arm.measuredPositions(d);
    arm.reference_velocity = arm.linkVelocities(d);
  }
  if (mode_changed) arm.integral.setZero();
  arm.last_command_time = d->time;
  arm.commanded = true;
}

void MujocoTwin::updateGravityModels() {
  const mjData* d = scene_->data();
  left_->gravity = left_->internal.gravityTorques(left_->measuredPositions(d));
  right_->gravity = right_->internal.gravityTorques(right_->measuredPositions(d));
}

void MujocoTwin::jointControlStep(Arm& arm) {
  mjData* d = scene_->data();
  const JointControllerGains& g = config_.gains;
  const double dt = config_.physics_timestep;
  if (!arm.powered) {
    // Only the back-driven gear train resists.
    for (int i = 0; i < kArmJoints; ++i) {
      d->ctrl[arm.actuator[i]] = -config_.actuators.backdrive_damping[i] * d->qvel[arm.motor_dof[i]];
    }
    return;
  }
  if (arm.commanded && arm.mode != CommandMode::kPosition &&
      d->time - arm.last_command_time > config_.command_timeout) {
    // Baxter leaves the mode and holds where the arm is.
    arm.holdCurrentPosition(d);
    arm.integral.setZero();
    arm.commanded = false;
  } else if (arm.commanded && arm.mode == CommandMode::kPosition &&
             d->time - arm.last_command_time > config_.command_timeout) {
    arm.commanded = false;  // keeps holding its last position command
  }
  const JointVector q_true = arm.linkPositions(d);
  const JointVector q = q_true + arm.joint_offset;  // as the encoders read it
  const JointVector dq = arm.linkVelocities(d);
  JointVector torque;
  if (arm.mode == CommandMode::kTorque) {
    // The series elastic actuator servoes its spring torque on the command
    // plus gravity: gear friction and the motor's inertia are inside the loop.
    for (int i = 0; i < kArmJoints; ++i) {
      const double deflection = d->qpos[arm.motor_qpos[i]] - q_true[i];
      const double deflection_rate = d->qvel[arm.motor_dof[i]] - dq[i];
      const double wanted = arm.command[i] + arm.gravity[i];
      const double spring = arm.stiffness[i] * deflection;
      torque[i] = wanted + g.torque_mode_spring_gain * (wanted - spring) -
                  g.torque_mode_spring_damping[i] * deflection_rate;
    }
  } else {
    JointVector feed_velocity = JointVector::Zero();
    if (arm.mode == CommandMode::kPosition) {
      const JointVector step_limit = arm.speed_ratio * arm.limits.velocity * dt;
      JointVector step = (arm.command - arm.reference).cwiseMax(-step_limit).cwiseMin(step_limit);
      feed_velocity = step / dt;
      holdLead(step, arm.reference - q, g.reference_lead_limit);
      arm.reference += step;
    } else if (arm.mode == CommandMode::kRawPosition) {
      arm.reference = arm.command;
    } else {  // velocity: the joint's velocity loop follows the command with a first-order lag
      const double follow = dt / (g.velocity_mode_time_constant + dt);
      arm.reference_velocity += follow * (arm.command - arm.reference_velocity);
      JointVector step = arm.reference_velocity * dt;
      holdLead(step, arm.reference - q, g.reference_lead_limit);
      arm.reference = (arm.reference + step).cwiseMax(arm.limits.lower).cwiseMin(arm.limits.upper);
      feed_velocity = arm.reference_velocity;
    }
    for (int i = 0; i < kArmJoints; ++i) {
      // Integrate only near the reference, so that lag during a move does
      // not wind the integral up.
      const double error = arm.reference[i] - q[i];
      if (std::abs(error) < g.link_integral_band) {
        arm.integral[i] = clampValue(arm.integral[i] + g.link_integral_gain * error * dt,
                                     -g.link_integral_limit, g.link_integral_limit);
      }
      const double motor_target = arm.reference[i] + arm.gravity[i] / arm.stiffness[i] + arm.integral[i] -
                                  g.link_damping[i] * (dq[i] - feed_velocity[i]) / arm.stiffness[i];
      // The motor's encoder shares the link's calibration error.
      const double motor = d->qpos[arm.motor_qpos[i]] + arm.joint_offset[i];
      torque[i] = g.motor_stiffness[i] * (motor_target - motor) +
                  g.motor_damping[i] * (feed_velocity[i] - d->qvel[arm.motor_dof[i]]) + arm.gravity[i];
    }
  }
  for (int i = 0; i < kArmJoints; ++i) {
    d->ctrl[arm.actuator[i]] = clampValue(torque[i], -arm.motor_limit[i], arm.motor_limit[i]);
  }
}

void MujocoTwin::waitForNextTick() {
  mjModel* m = scene_->model();
  mjData* d = scene_->data();
  updateGravityModels();
  for (int s = 0; s < steps_per_tick_; ++s) {
    jointControlStep(*left_);
    jointControlStep(*right_);
    if (torque_sink_) torque_sink_->insert(torque_sink_->end(), d->ctrl, d->ctrl + m->nu);
    if (pen_friction_) {
      pen_friction_->step(m, d);
    } else {
      mj_step(m, d);
    }
  }
  updateInk();
  // The scenario's sheet move, once, with the pen off the paper.
  const Perturbations& p = config_.perturbations;
  if (!sheet_moved_ && p.sheet_move_time_s > 0 && d->time >= p.sheet_move_time_s && config_.workspace &&
      truePenForce() == 0.0) {
    sheet_moved_ = true;
    moveSheetInPlane(Eigen::Vector2d(p.sheet_move_mm[0], p.sheet_move_mm[1]) / 1000.0,
                     p.sheet_move_deg * M_PI / 180.0);
  }
  // The scenario's pen slip, once, with the pen pressing on the paper.
  if (!pen_slipped_ && p.pen_slip_time_s > 0 && d->time >= p.pen_slip_time_s && truePenForce() > 0.0) {
    pen_slipped_ = true;
    slipPen(p.pen_slip_mm / 1000.0);
  }
}

void MujocoTwin::slipPen(double along) {
  mjModel* m = scene_->model();
  // The pen's axis in the body that holds it: the tip contact's z (the tip
  // frame is the pen's, turned by nothing; +z away from the gripper).
  mjtNum axis[3];
  const mjtNum z[3] = {0, 0, 1};
  mju_rotVecQuat(axis, z, m->geom_quat + 4 * pen_geom_);
  for (int g : pen_geoms_) {
    for (int i = 0; i < 3; ++i) m->geom_pos[3 * g + i] += axis[i] * along;
  }
  pen_slip_ += along;
  const ArmChain model_pen_chain = scene_->robot().armChain("base", "right_pen_tip");
  true_pen_chain_ = model_pen_chain.withTip(
      "right_pen_tip", model_pen_chain.lastJointToTip() * Eigen::Translation3d(truePenTipOffset()));
  mj_forward(m, scene_->data());
}

void MujocoTwin::read(RobotState& state) {
  const mjData* d = scene_->data();
  state.time = d->time;
  state.enabled = true;
  std::normal_distribution<double> effort_noise(0.0, config_.perturbations.effort_noise_sigma);
  std::normal_distribution<double> position_noise(0.0, config_.perturbations.position_noise_sigma);
  const bool noisy_effort = config_.perturbations.effort_noise_sigma > 0;
  const bool noisy_position = config_.perturbations.position_noise_sigma > 0;
  for (Arm* arm : {left_.get(), right_.get()}) {
    ArmJointState& out = arm->side == ArmSide::kLeft ? state.left : state.right;
    out.position = arm->measuredPositions(d);
    out.velocity = arm->linkVelocities(d);
    // The sensor measures the deflection; the robot turns it into torque
    // with the stiffness it believes.
    out.effort = arm->stiffness.cwiseProduct(arm->springDeflection(d));
    const double step = config_.perturbations.position_resolution;
    for (int i = 0; i < kArmJoints; ++i) {
      if (noisy_position) out.position[i] += position_noise(sensor_rng_);
      if (step > 0) out.position[i] = step * std::round(out.position[i] / step);
      if (noisy_effort) out.effort[i] += effort_noise(sensor_rng_);
    }
  }
  state.left_mode = left_->mode;
  state.right_mode = right_->mode;

  // endpoint_state from the robot's own model, at the pen tip.
  state.endpoint = estimateEndpoint(right_pen_chain_, state.right, right_->gravity);
}

const char* cameraName(TwinCamera camera) {
  switch (camera) {
    case TwinCamera::kLeftHand:
      return kLeftHandCameraName;
    case TwinCamera::kRightHand:
      return kRightHandCameraName;
    case TwinCamera::kHead:
      return kHeadCameraName;
  }
  return kLeftHandCameraName;
}

void MujocoTwin::prepareCameraPicture(TwinCamera camera) {
  mjModel* m = scene_->model();
  mjData* d = scene_->data();
  // After mj_step the poses in mjData lag the positions by one step.
  mj_kinematics(m, d);
  mj_camlight(m, d);
  scene_->prepareCamera(cameraName(camera), true_camera_[static_cast<int>(camera)]);
}

cv::Mat MujocoTwin::drawCameraPicture(TwinCamera camera) {
  cv::Mat image = scene_->drawPreparedCamera();
  if (camera == TwinCamera::kLeftHand) {
    // The lens, before the sensor's blur and noise.
    cv::Mat seen;
    through_lens_.apply(image, seen, true_camera_[static_cast<int>(camera)],
                        config_.perturbations.lens_distortion);
    image = seen;
  }
  const CameraEffects& e = config_.camera_effects;
  if (e.exposure != 1.0) image.convertTo(image, -1, e.exposure, 0);
  if (e.blur_sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), e.blur_sigma);
  if (e.noise_sigma > 0) {
    cv::Mat noise(image.size(), CV_32FC3);
    std::normal_distribution<float> gauss(0.0f, static_cast<float>(e.noise_sigma));
    for (auto it = noise.begin<cv::Vec3f>(); it != noise.end<cv::Vec3f>(); ++it) {
      *it = cv::Vec3f(gauss(camera_rng_), gauss(camera_rng_), gauss(camera_rng_));
    }
    cv::Mat noisy;
    image.convertTo(noisy, CV_32FC3);
    noisy += noise;
    noisy.convertTo(image, CV_8UC3);
  }
  return image;
}

bool MujocoTwin::grabLeftHandImage(CameraFrame& frame) {
  frame = cameraImage(TwinCamera::kLeftHand);
  // The core's camera is a pinhole: what the camera reports of its lens is
  // taken out here, as the ROS backend does.
  cv::Mat straight;
  out_of_lens_.apply(frame.image, straight, frame.intrinsics, reportedLensDistortion(TwinCamera::kLeftHand));
  frame.image = straight;
  return true;
}

LensCoefficients MujocoTwin::reportedLensDistortion(TwinCamera camera) const {
  const Perturbations& p = config_.perturbations;
  if (camera != TwinCamera::kLeftHand || !p.lens_distortion_reported) return {};
  return p.lens_distortion;
}

CameraFrame MujocoTwin::cameraImage(TwinCamera camera) {
  if (camera_job_.valid()) camera_job_.wait();  // one picture at a time
  camera_job_ = {};
  prepareCameraPicture(camera);
  CameraFrame frame;
  frame.image = drawCameraPicture(camera);
  frame.intrinsics = reported_camera_[static_cast<int>(camera)];
  frame.time = scene_->data()->time;
  return frame;
}

void MujocoTwin::setLeftHandCameraResolution(int width, int height) {
  setCameraResolution(TwinCamera::kLeftHand, width, height);
}

void MujocoTwin::setCameraResolution(TwinCamera camera, int width, int height) {
  const int c = static_cast<int>(camera);
  if (!isBaxterCameraMode(width, height)) {
    throw std::runtime_error(std::string("the ") + cameraName(camera) + " has no " + std::to_string(width) +
                             "x" + std::to_string(height) +
                             " mode (Baxter's: 1280x800, 960x600, 640x400, 480x300, 384x240, 320x200)");
  }
  if (camera_job_.valid() && camera_job_camera_ == camera) {
    camera_job_.wait();  // a picture in the old window is dropped
    camera_job_ = {};
  }
  true_camera_[c] = true_sensor_[c].window(width, height);
  reported_camera_[c] = reported_sensor_[c].window(width, height);
  if (camera == TwinCamera::kLeftHand) scene_->setLeftHandCameraIntrinsics(true_camera_[c]);
}

bool MujocoTwin::startCameraImage(TwinCamera camera) {
  if (camera_job_.valid()) return false;
  prepareCameraPicture(camera);
  camera_job_time_ = scene_->data()->time;
  camera_job_intrinsics_ = reported_camera_[static_cast<int>(camera)];
  camera_job_camera_ = camera;
  camera_job_ = std::async(std::launch::async, [this, camera] { return drawCameraPicture(camera); });
  return true;
}

bool MujocoTwin::takeCameraImage(CameraFrame& frame, TwinCamera* camera) {
  if (!camera_job_.valid() || camera_job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    return false;
  }
  frame.image = camera_job_.get();
  frame.intrinsics = camera_job_intrinsics_;
  frame.time = camera_job_time_;
  if (camera) *camera = camera_job_camera_;
  return true;
}

Eigen::Isometry3d MujocoTwin::trueSheetPose() const { return sheet_pose_; }

Eigen::Isometry3d MujocoTwin::trueHandCameraMount() const {
  const RobotModel& robot = scene_->robot();
  return robot.joint(robot.link(kLeftHandCameraName).parent_joint).parent_to_joint *
         mountError(config_.perturbations);
}

Eigen::Vector3d MujocoTwin::truePenTipOffset() const {
  return config_.perturbations.pen_tip_offset_mm / 1000.0 + Eigen::Vector3d(0, 0, pen_slip_);
}

Eigen::Vector3d MujocoTwin::truePenTip() const {
  return true_pen_chain_.tipPose(right_->linkPositions(scene_->data())).translation();
}

Eigen::Vector3d MujocoTwin::truePenTipInSheet() const { return robot_to_sheet_ * truePenTip(); }

double MujocoTwin::inkPixelsPerMetre() const { return config_.scene.sheet.texture_px_per_mm * 1000.0; }

void MujocoTwin::inkSegment(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double width) {
  constexpr int kShift = 3;
  const cv::Point2d a = scene_->paperPixel(from), b = scene_->paperPixel(to);
  const cv::Point pa(cvRound(a.x * (1 << kShift)), cvRound(a.y * (1 << kShift)));
  const cv::Point pb(cvRound(b.x * (1 << kShift)), cvRound(b.y * (1 << kShift)));
  const int thickness = std::max(1, static_cast<int>(std::lround(width * inkPixelsPerMetre())));
  cv::line(scene_->paper(), pa, pb, kInkColour, thickness, cv::LINE_8, kShift);
  cv::line(ink_, pa, pb, cv::Scalar(255), thickness, cv::LINE_8, kShift);
  const int margin = thickness + 2;
  const cv::Rect region(cv::Point(static_cast<int>(std::floor(std::min(a.x, b.x))) - margin,
                                  static_cast<int>(std::floor(std::min(a.y, b.y))) - margin),
                        cv::Point(static_cast<int>(std::ceil(std::max(a.x, b.x))) + margin + 1,
                                  static_cast<int>(std::ceil(std::max(a.y, b.y))) + margin + 1));
  scene_->paperChanged(region);
}

void MujocoTwin::updateInk() {
  const mjModel* m = scene_->model();
  mjData* d = scene_->data();
  double force = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!((c.geom1 == pen_geom_ && c.geom2 == paper_geom_) ||
          (c.geom2 == pen_geom_ && c.geom1 == paper_geom_))) {
      continue;
    }
    mjtNum wrench[6];
    mj_contactForce(m, d, i, wrench);
    if (wrench[0] > force) {
      force = wrench[0];
      point = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    }
  }
  pen_force_ = force;
  const double t = d->time;
  if (force > 0) {
    if (!in_contact_) contacts_.push_back({t, t, force});
    contacts_.back().end_time = t;
    contacts_.back().max_force = std::max(contacts_.back().max_force, force);
  }
  in_contact_ = force > 0;

  const InkConfig& ink = config_.ink;
  if (force < ink.force_threshold) {
    inking_ = false;
    return;
  }
  const Eigen::Vector2d here = (robot_to_sheet_ * point).head<2>();
  const double share =
      clampValue((force - ink.force_threshold) / (ink.full_force - ink.force_threshold), 0.0, 1.0);
  const double width = ink.width_at_threshold + share * (ink.width_at_full_force - ink.width_at_threshold);
  inkSegment(inking_ ? last_ink_point_ : here, here, width);
  last_ink_point_ = here;
  inking_ = true;
}

cv::Point2d MujocoTwin::inkPixel(const Eigen::Vector2d& sheet_point) const {
  return scene_->paperPixel(sheet_point);
}

void MujocoTwin::addInk(const cv::Mat& mask) {
  if (!config_.workspace) throw std::logic_error("addInk: the scene has no sheet");
  if (mask.type() != CV_8UC1 || mask.size() != ink_.size()) {
    throw std::invalid_argument("addInk: the mask must be 8-bit and the size of the ink image");
  }
  cv::Mat& paper = scene_->paper();
  for (int r = 0; r < mask.rows; ++r) {
    const unsigned char* a = mask.ptr<unsigned char>(r);
    cv::Vec3b* p = paper.ptr<cv::Vec3b>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (a[c] == 0) continue;
      const double share = a[c] / 255.0;
      for (int k = 0; k < 3; ++k)
        p[c][k] = cv::saturate_cast<unsigned char>(p[c][k] * (1 - share) + kInkColour[k] * share);
    }
  }
  cv::Mat dark;
  cv::threshold(mask, dark, 127, 255, cv::THRESH_BINARY);
  cv::bitwise_or(ink_, dark, ink_);
  scene_->paperChanged();
}

void MujocoTwin::moveSheetInPlane(const Eigen::Vector2d& shift, double rotation) {
  if (!config_.workspace) throw std::logic_error("moveSheetInPlane: the scene has no sheet");
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.translation() = Eigen::Vector3d(shift.x(), shift.y(), 0.0);
  move.linear() = Eigen::AngleAxisd(rotation, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sheet_pose_ = sheet_pose_ * move;
  robot_to_sheet_ = sheet_pose_.inverse();
  // The sheet is a fixed body of the world: its pose is model data.
  mjModel* m = scene_->model();
  const int body = mujocoId(m, mjOBJ_BODY, "sheet");
  const Eigen::Quaterniond q(sheet_pose_.linear());
  for (int k = 0; k < 3; ++k) m->body_pos[3 * body + k] = sheet_pose_.translation()[k];
  m->body_quat[4 * body + 0] = q.w();
  m->body_quat[4 * body + 1] = q.x();
  m->body_quat[4 * body + 2] = q.y();
  m->body_quat[4 * body + 3] = q.z();
  mj_kinematics(m, scene_->data());
  inking_ = false;
}

}  // namespace baxter
