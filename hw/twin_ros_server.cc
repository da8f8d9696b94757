#include "twin_ros_server.h"

#include <baxter_core_msgs/AssemblyState.h>
#include <baxter_core_msgs/CameraControl.h>
#include <baxter_core_msgs/CloseCamera.h>
#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/JointCommand.h>
#include <baxter_core_msgs/ListCameras.h>
#include <baxter_core_msgs/OpenCamera.h>
#include <baxter_core_msgs/SEAJointState.h>
#include <baxter_core_msgs/SolvePositionIK.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt16.h>
#include <std_srvs/Empty.h>
#include <tf2_msgs/TFMessage.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include "backend/truth_snapshot.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "model/joint_poses.h"
#include "model/model_files.h"
#include "mujoco_twin.h"
#include "ros_conversions.h"
#include "ros_runtime.h"
#include "scenario/scenario.h"
#include "twin_peripherals.h"
#include "twin_pose_ik.h"

namespace baxter {

namespace {

using Clock = std::chrono::steady_clock;
using AssemblyState = baxter_core_msgs::AssemblyState;

// /robot/joint_states as the robot sends it: 17 names in alphabetical order.
const std::vector<std::string>& jointStateNames() {
  static const std::vector<std::string> names{"head_nod", "head_pan", "left_e0",  "left_e1",  "left_s0",
                                              "left_s1",  "left_w0",  "left_w1",  "left_w2",  "right_e0",
                                              "right_e1", "right_s0", "right_s1", "right_w0", "right_w1",
                                              "right_w2", "torso_t0"};
  return names;
}

// The longest joint_command_timeout taken, s. Baxter's default is 0.2 s;
// with a longer one a single velocity or torque command drives the arm on
// for that long after its sender is gone. The SDK documents no bound that
// this project could check, so a conservative one: longer asks are clamped.
constexpr double kMaxCommandTimeout = 5.0;

// The robot software version the SDK's version check reads
// (baxter_interface RobotEnable.version_check: SDK 1.2.0 accepts 1.2.0).
constexpr const char* kSoftwareVersion = "1.2.0";

// Rates, Hz. Baxter's joint states come at 100 Hz by default; /tf follows
// them at the same default rate (BAXTER.md gives no /tf figure of its own).
constexpr double kTfRate = 100.0;
constexpr double kPeripheralStateRate = 100.0;
constexpr double kSlowStateRate = 10.0;

// Baxter powers at most two of its three cameras at once ("Due to limited
// bandwidth capabilities only two cameras can be operating simultaneously.
// Starting a camera while both of the other cameras are in operation will
// result in an error, and the camera will not open": Rethink's Camera
// Control Example); the two hand cameras are the ones open after boot
// (baxter_interface pull request 62). The error code is not published:
// EBUSY is this twin's. Frame rates above 30 Hz are taken as 30 (the
// simulator's camera; the robot's maximum is not published either).
constexpr int kMostOpenCameras = 2;
constexpr double kMostCameraFps = 30.0;

// Says why an input was dropped or changed, at most once a second per
// cause, with how many times it happened since it last said so: a sender
// that gets a field wrong learns it without the log filling up at 1 kHz.
class ThrottledReport {
 public:
  void say(const std::string& cause, const std::string& detail) {
    Entry& entry = entries_[cause];
    ++entry.count;
    const auto now = Clock::now();
    if (entry.reported && now - entry.last < std::chrono::seconds(1)) return;
    const std::string times =
        entry.count > 1 ? " (" + std::to_string(entry.count) + " times since the last report of it)" : "";
    ROS_WARN("baxter-twin-ros: %s: %s%s", cause.c_str(), detail.c_str(), times.c_str());
    entry.reported = true;
    entry.last = now;
    entry.count = 0;
  }

 private:
  struct Entry {
    bool reported = false;
    Clock::time_point last;
    long count = 0;
  };
  std::map<std::string, Entry> entries_;
};

std::string numberText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

class Server {
 public:
  explicit Server(const TwinRosOptions& options) : options_(options) {
    Scenario scenario;
    TwinConfig config;
    if (!options.scenario_path.empty()) {
      scenario = loadScenario(options.scenario_path);
      config = scenario.twin;
    }
    if (options.seed) config.seed = *options.seed;
    config.workspace = !options.empty_scene;
    if (!options.truth_out.empty()) {
      if (options.empty_scene) throw std::runtime_error("--truth-out: the empty scene has no sheet to judge");
      // Checked now, written when the twin stops.
      truth_folder_ = std::make_unique<ResultFolder>(options.truth_out);
    }
    if (!options.start_pose.empty()) {
      const JointPoses poses = JointPoses::load(defaultPosesPath());
      const std::vector<std::string>& names = poses.names();
      if (std::find(names.begin(), names.end(), options.start_pose) == names.end()) {
        std::string known;
        for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
        throw std::runtime_error("--start-pose " + options.start_pose + ": no such pose in " +
                                 defaultPosesPath() + " (" + known + ")");
      }
      config.initial_pose = options.start_pose;
    }
    // Baxter's own loop runs at 1 kHz: so does the served twin's tick.
    config.control_period = config.physics_timestep;
    twin_ = std::make_unique<MujocoTwin>(config);
    // Baxter's own loop does not wait for other work on its computer.
    realtime_ = requestRealtimeScheduling(20);
    master_ = startRos("baxter_twin", options.master_uri, 4.0, false);
    node_ = std::make_unique<ros::NodeHandle>();
    ros::NodeHandle& n = *node_;
    n.setParam(topic::kRobotDescription, readTextFile(defaultUrdfPath(), "robot description"));
    n.setParam("/rethink/software_version", kSoftwareVersion);

    const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
    joint_pub_ = n.advertise<sensor_msgs::JointState>(topic::kJointStates, 10);
    state_pub_ = n.advertise<AssemblyState>(topic::kRobotState, 1, true);
    subs_.push_back(n.subscribe(topic::kEnable, 10, &Server::onEnable, this));
    subs_.push_back(n.subscribe(topic::kReset, 10, &Server::onReset, this));
    subs_.push_back(n.subscribe(topic::kStop, 10, &Server::onStop, this));
    subs_.push_back(n.subscribe(topic::kJointStatePublishRate, 10, &Server::onPublishRate, this));
    services_.push_back(n.advertiseService(topic::kOpenCamera, &Server::onOpenCamera, this));
    services_.push_back(n.advertiseService(topic::kCloseCamera, &Server::onCloseCamera, this));
    services_.push_back(n.advertiseService(topic::kListCameras, &Server::onListCameras, this));
    services_.push_back(n.advertiseService("/cameras/reset", &Server::onResetCameras, this));
    for (int c = 0; c < kTwinCameras; ++c) cameras_[c].id = static_cast<TwinCamera>(c);
    bootCameras();
    const RobotModel& robot = twin_->scene().robot();
    // The IK service answers on a thread of its own: a solve takes
    // milliseconds, which the 1 kHz loop cannot give.
    ik_node_ = std::make_unique<ros::NodeHandle>();
    ik_node_->setCallbackQueue(&ik_queue_);
    for (int s = 0; s < 2; ++s) {
      const ArmSide side = s == 0 ? ArmSide::kLeft : ArmSide::kRight;
      endpoint_pub_[s] = n.advertise<baxter_core_msgs::EndpointState>(limbTopic(side, "endpoint_state"), 10);
      gravity_pub_[s] =
          n.advertise<baxter_core_msgs::SEAJointState>(limbTopic(side, "gravity_compensation_torques"), 10);
      subs_.push_back(n.subscribe<baxter_core_msgs::JointCommand>(
          limbTopic(side, "joint_command"), 20,
          [this, side](const baxter_core_msgs::JointCommand::ConstPtr& m) { onCommand(side, *m); }, {},
          fast));
      subs_.push_back(n.subscribe<std_msgs::Float64>(
          limbTopic(side, "joint_command_timeout"), 10,
          [this, side](const std_msgs::Float64::ConstPtr& m) { onCommandTimeout(side, m->data); }));
      subs_.push_back(n.subscribe<std_msgs::Float64>(limbTopic(side, "set_speed_ratio"), 10,
                                                     [this, side](const std_msgs::Float64::ConstPtr& m) {
                                                       twin_->setPositionSpeedRatio(side, m->data);
                                                     }));
      gripper_chain_[s].emplace(robot.armChain("base", std::string(sideName(side)) + "_gripper"));
      joint_index_[s] = {};
      ik_services_.push_back(ik_node_->advertiseService<baxter_core_msgs::SolvePositionIK::Request,
                                                        baxter_core_msgs::SolvePositionIK::Response>(
          std::string("/ExternalTools/") + sideName(side) + "/PositionKinematicsNode/IKService",
          [this, side](baxter_core_msgs::SolvePositionIK::Request& request,
                       baxter_core_msgs::SolvePositionIK::Response& response) {
            return onSolveIk(side, request, response);
          }));
    }
    neutral_ = JointPoses::load(defaultPosesPath()).get("neutral");
    peripherals_ = std::make_unique<TwinPeripherals>(n, true);
    tf_pub_ = n.advertise<tf2_msgs::TFMessage>("/tf", 10);
    tf_static_pub_ = n.advertise<tf2_msgs::TFMessage>("/tf_static", 1, true);
    publishStaticTransforms(robot);
    ik_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &ik_queue_);
    ik_spinner_->start();
    state_.enabled = options.start_enabled && !options.estop;
    state_.ready = state_.enabled;
    if (options.estop) {
      state_.stopped = true;
      state_.estop_button = AssemblyState::ESTOP_BUTTON_PRESSED;
      state_.estop_source = AssemblyState::ESTOP_SOURCE_USER;
    }
    rate_ = options.joint_state_rate;
    joint_message_.name = jointStateNames();
    joint_message_.position.assign(joint_message_.name.size(), 0.0);
    joint_message_.velocity.assign(joint_message_.name.size(), 0.0);
    joint_message_.effort.assign(joint_message_.name.size(), 0.0);
    for (int s = 0; s < 2; ++s)
      findArmJoints(joint_message_.name, s == 0 ? ArmSide::kLeft : ArmSide::kRight, joint_index_[s]);
    head_pan_index_ =
        static_cast<size_t>(std::find(joint_message_.name.begin(), joint_message_.name.end(), "head_pan") -
                            joint_message_.name.begin());
  }

  int run() {
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(twin_->controlPeriod()));
    const double dt = twin_->controlPeriod();
    auto next = Clock::now();
    const auto start = next;
    publishState();
    if (!options_.quiet) {
      std::cerr << "baxter-twin-ros: " << twin_->description() << " serving Baxter's topics on " << master_
                << " (robot " << (state_.enabled ? "enabled" : "disabled") << ", joint states at " << rate_
                << " Hz, camera " << (options_.camera ? std::to_string(options_.camera_fps) + " Hz" : "off")
                << (realtime_ ? ", real-time scheduling" : ", normal scheduling") << "); Ctrl-C stops"
                << std::endl;
    }
    long tick = 0, late = 0;
    double next_joint = 0, next_slow = 0, next_state = 0, next_tf = 0, next_parts = 0, next_slow_parts = 0;
    while (ros::ok() && !stopRequested()) {
      ros::spinOnce();
      twin_->waitForNextTick();
      ++tick;
      const double t = tick * dt;
      peripherals_->advance(dt);
      if (t + 1e-9 >= next_joint) {
        publishJointStates();
        next_joint += 1.0 / std::max(1, rate_);
        if (next_joint < t) next_joint = t;
      }
      if (t + 1e-9 >= next_slow) {
        publishEndpointsAndGravity();
        next_slow += 0.01;
      }
      if (t + 1e-9 >= next_state) {
        publishState();
        next_state += 0.1;
      }
      if (t + 1e-9 >= next_tf) {
        publishTransforms();
        next_tf += 1.0 / kTfRate;
      }
      if (t + 1e-9 >= next_parts) {
        peripherals_->publishStates();
        next_parts += 1.0 / kPeripheralStateRate;
      }
      if (t + 1e-9 >= next_slow_parts) {
        peripherals_->publishSlowStates();
        next_slow_parts += 1.0 / kSlowStateRate;
      }
      publishCamera();  // the picture started earlier, once drawn
      startCameras(t);
      if (options_.duration > 0 && t >= options_.duration) break;
      next += period;
      const auto now = Clock::now();
      if (now > next + std::chrono::milliseconds(50)) {
        ++late;  // far behind (a slow picture): no catching up in a burst
        next = now;
      } else if (now < next) {
        std::this_thread::sleep_until(next);
      }
    }
    if (!options_.quiet) {
      const double wall = std::chrono::duration<double>(Clock::now() - start).count();
      std::cerr << "baxter-twin-ros: stopped after " << tick * dt << " s of robot time in " << wall << " s ("
                << late << " times more than 50 ms behind)" << std::endl;
    }
    ik_spinner_->stop();
    if (truth_folder_) {
      saveTruthSnapshot(truth_folder_->path(), *twin_, twin_->time());
      truth_folder_->finish();
      if (!options_.quiet)
        std::cerr << "baxter-twin-ros: the twin's truth is in " << truth_folder_->target() << std::endl;
    }
    return 0;
  }

 private:
  // A timeout that is not a positive number of seconds is refused (an
  // infinite one would let one velocity command drive the arm forever); one
  // above kMaxCommandTimeout is clamped to it.
  void onCommandTimeout(ArmSide side, double seconds) {
    const std::string topic = limbTopic(side, "joint_command_timeout");
    const std::string keeps = "; the timeout stays " + numberText(twin_->config().command_timeout) + " s";
    if (!std::isfinite(seconds)) {
      reports_.say(topic + " not finite", numberText(seconds) + " is not a number of seconds" + keeps);
    } else if (seconds <= 0) {
      reports_.say(topic + " not positive", numberText(seconds) + " s is not a timeout" + keeps);
    } else if (seconds > kMaxCommandTimeout) {
      reports_.say(topic + " too long", numberText(seconds) + " s clamped to " +
                                            numberText(kMaxCommandTimeout) +
                                            " s (a command must not outlive its sender for longer)");
      twin_->setCommandTimeout(kMaxCommandTimeout);
    } else {
      twin_->setCommandTimeout(seconds);
    }
  }

  // Why a joint command cannot be followed (empty: it can).
  static std::pair<std::string, std::string> commandProblem(
      const baxter_core_msgs::JointCommand& m, const std::array<std::string, kArmJoints>& names) {
    if (m.mode < 1 || m.mode > 4) {
      return {"unknown mode",
              "mode " + std::to_string(m.mode) + " (1 position, 2 velocity, 3 torque, 4 raw position)"};
    }
    if (m.command.size() != m.names.size()) {
      return {"names and commands of different lengths",
              std::to_string(m.names.size()) + " names, " + std::to_string(m.command.size()) + " commands"};
    }
    for (size_t i = 0; i < m.names.size(); ++i) {
      if (std::find(names.begin(), names.end(), m.names[i]) == names.end()) {
        return {"unknown joint",
                "'" + m.names[i] + "' is not one of " + names.front() + " ... " + names.back()};
      }
      if (std::find(m.names.begin(), m.names.begin() + i, m.names[i]) != m.names.begin() + i) {
        return {"joint named twice", "'" + m.names[i] + "'"};
      }
      if (!std::isfinite(m.command[i])) {
        return {"value not finite", "'" + m.names[i] + "' " + numberText(m.command[i])};
      }
    }
    return {};
  }

  void onCommand(ArmSide side, const baxter_core_msgs::JointCommand& m) {
    const std::array<std::string, kArmJoints>& names = armJointNames(side);
    const auto [cause, detail] = commandProblem(m, names);
    if (!cause.empty()) {
      reports_.say(limbTopic(side, "joint_command") + " " + cause, detail + "; the command is dropped");
      return;
    }
    if (!state_.enabled) return;  // a disabled robot ignores commands
    ArmCommand command;
    command.mode = static_cast<CommandMode>(m.mode);
    // Joints left out of a position command keep their place; of a velocity
    // or torque command, get zero. (Where the arm is comes from the scene: a
    // full read would compute the end point and draw sensor noise for every
    // command.)
    command.values = command.mode == CommandMode::kPosition || command.mode == CommandMode::kRawPosition
                         ? twin_->scene().armPositions(sideName(side))
                         : JointVector::Zero();
    for (size_t i = 0; i < m.names.size(); ++i) {
      for (int j = 0; j < kArmJoints; ++j) {
        if (m.names[i] == names[j]) command.values[j] = m.command[i];
      }
    }
    if (command.mode == CommandMode::kVelocity) {
      // Baxter holds a velocity command to each joint's velocity limit
      // (the URDF's); the rest of the twin follows what it is given.
      const ArmChain& chain = *gripper_chain_[side == ArmSide::kLeft ? 0 : 1];
      bool clamped = false;
      for (int j = 0; j < kArmJoints; ++j) {
        const double limit = chain.joint(j).velocity_limit;
        if (limit > 0 && std::abs(command.values[j]) > limit) {
          command.values[j] = std::copysign(limit, command.values[j]);
          clamped = true;
        }
      }
      if (clamped) {
        reports_.say(limbTopic(side, "joint_command") + " velocity above the limit",
                     "held to each joint's velocity limit");
      }
    }
    twin_->write(side, command);
  }

  // Baxter disabled or stopped: "Power to motors is OFF", and the arms
  // sink until they rest. At boot, before the first enable, they stay
  // where the scene puts them (a real arm would have sunk to rest before).
  void powerArms(bool powered) {
    twin_->setArmPowered(ArmSide::kLeft, powered);
    twin_->setArmPowered(ArmSide::kRight, powered);
  }

  void onEnable(const std_msgs::Bool::ConstPtr& m) {
    if (m->data && (state_.stopped || state_.error)) return;  // an e-stopped robot stays disabled
    if (state_.enabled != m->data) powerArms(m->data);
    state_.enabled = m->data;
    state_.ready = m->data;
    publishState();
  }

  void onReset(const std_msgs::Empty::ConstPtr&) {
    if (options_.estop) return;  // the button is still pressed
    if (state_.enabled) powerArms(false);
    state_ = AssemblyState();
    publishState();
  }

  void onStop(const std_msgs::Empty::ConstPtr&) {
    powerArms(false);
    state_.enabled = state_.ready = false;
    state_.stopped = true;
    state_.estop_button = AssemblyState::ESTOP_BUTTON_UNKNOWN;
    state_.estop_source = AssemblyState::ESTOP_SOURCE_UNKNOWN;
    publishState();
  }

  void onPublishRate(const std_msgs::UInt16::ConstPtr& m) {
    // The twin's loop runs at 1 kHz: no faster. Senders repeat this message
    // at their own rate (the SDK's examples do, at 100 Hz and more): only a
    // change is reported.
    const int rate = std::clamp<int>(m->data, 1, 1000);
    if (rate == rate_) return;
    rate_ = rate;
    if (!options_.quiet) std::cerr << "baxter-twin-ros: joint states at " << rate_ << " Hz" << std::endl;
  }

  void publishState() { state_pub_.publish(state_); }

  void publishJointStates() {
    RobotState s;
    twin_->read(s);
    last_ = s;
    joint_message_.header.stamp = ros::Time::now();
    joint_message_.header.seq = ++joint_seq_;
    for (int side = 0; side < 2; ++side) {
      const ArmJointState& arm = side == 0 ? s.left : s.right;
      for (int j = 0; j < kArmJoints; ++j) {
        const size_t i = static_cast<size_t>(joint_index_[side][j]);
        joint_message_.position[i] = arm.position[j];
        joint_message_.velocity[i] = arm.velocity[j];
        joint_message_.effort[i] = arm.effort[j];
      }
    }
    joint_message_.position[head_pan_index_] = peripherals_->headPan();
    {
      std::lock_guard<std::mutex> lock(ik_mutex_);
      ik_current_[0] = s.left.position;
      ik_current_[1] = s.right.position;
    }
    joint_pub_.publish(joint_message_);
  }

  void publishEndpointsAndGravity() {
    const ros::Time stamp = ros::Time::now();
    for (int s = 0; s < 2; ++s) {
      const ArmSide side = s == 0 ? ArmSide::kLeft : ArmSide::kRight;
      const ArmJointState& arm = last_.arm(side);
      const JointVector gravity = twin_->internalModel(side).gravityTorques(arm.position);
      const EndpointState endpoint = estimateEndpoint(*gripper_chain_[s], arm, gravity);
      baxter_core_msgs::EndpointState e;
      e.header.stamp = stamp;
      e.header.frame_id = "base";
      toPose(endpoint.pose, e.pose);
      toTwist(endpoint.twist, e.twist);
      toWrench(endpoint.wrench, e.wrench);
      endpoint_pub_[s].publish(e);

      baxter_core_msgs::SEAJointState g;
      g.header.stamp = stamp;
      const auto& names = armJointNames(side);
      g.name.assign(names.begin(), names.end());
      g.actual_position.assign(arm.position.data(), arm.position.data() + kArmJoints);
      g.actual_velocity.assign(arm.velocity.data(), arm.velocity.data() + kArmJoints);
      g.actual_effort.assign(arm.effort.data(), arm.effort.data() + kArmJoints);
      g.gravity_model_effort.assign(gravity.data(), gravity.data() + kArmJoints);
      g.gravity_only = g.gravity_model_effort;
      gravity_pub_[s].publish(g);
    }
  }

  // One of Baxter's cameras as the server keeps it: open (powered, its
  // topics advertised) or closed, its rate and picture controls.
  struct ServedCamera {
    TwinCamera id = TwinCamera::kLeftHand;
    bool open = false;
    double fps = 20.0;
    bool flip = false, mirror = false;
    double next = 0.0;  // s of robot time of its next picture
    std::uint32_t seq = 0;
    ros::Publisher image, info, info_std;
  };

  static std::string cameraTopic(TwinCamera camera, const std::string& leaf) {
    return std::string("/cameras/") + cameraName(camera) + "/" + leaf;
  }

  ServedCamera* findCamera(const std::string& name) {
    for (ServedCamera& c : cameras_)
      if (name == cameraName(c.id)) return &c;
    return nullptr;
  }

  int openCameras() const {
    return static_cast<int>(std::count_if(std::begin(cameras_), std::end(cameras_),
                                          [](const ServedCamera& c) { return c.open; }));
  }

  // Powers a camera: its image and camera_info topics appear, as the SDK's
  // camera_control.py tells an open camera by its advertised image topic.
  void powerCamera(ServedCamera& camera) {
    if (!camera.open) {
      camera.image = node_->advertise<sensor_msgs::Image>(cameraTopic(camera.id, "image"), 2);
      camera.info = node_->advertise<sensor_msgs::CameraInfo>(cameraTopic(camera.id, "camera_info"), 2);
      camera.info_std =
          node_->advertise<sensor_msgs::CameraInfo>(cameraTopic(camera.id, "camera_info_std"), 2);
    }
    camera.open = true;
    camera.next = twin_->time();
  }

  void unpowerCamera(ServedCamera& camera) {
    camera.open = false;
    camera.image.shutdown();
    camera.info.shutdown();
    camera.info_std.shutdown();
  }

  // After boot both hand cameras are open, the right one at 640x400, the
  // left one in the scenario's window at the rate asked on the command line;
  // the head camera is closed. A silent camera (--no-camera) opens nothing.
  void bootCameras() {
    for (ServedCamera& c : cameras_) {
      if (c.open) unpowerCamera(c);
      c.flip = c.mirror = false;
      c.fps = 20.0;
      if (c.id == TwinCamera::kRightHand) twin_->setCameraResolution(c.id, 640, 400);
    }
    // The left hand camera in the scenario's window (640x400 by default).
    const CameraIntrinsics& left = twin_->config().scene.left_hand_camera;
    if (isBaxterCameraMode(left.width, left.height)) {
      twin_->setCameraResolution(TwinCamera::kLeftHand, left.width, left.height);
    }
    cameras_[0].fps = std::min(options_.camera_fps, kMostCameraFps);
    if (!options_.camera) return;
    powerCamera(cameras_[static_cast<int>(TwinCamera::kLeftHand)]);
    powerCamera(cameras_[static_cast<int>(TwinCamera::kRightHand)]);
  }

  // Baxter's camera services (baxter_interface's CameraController): any of
  // the three cameras in any of Baxter's modes, at most two open; errors are
  // errno codes.
  bool onOpenCamera(baxter_core_msgs::OpenCamera::Request& request,
                    baxter_core_msgs::OpenCamera::Response& response) {
    using Control = baxter_core_msgs::CameraControl;
    ServedCamera* camera = findCamera(request.name);
    if (!camera) {
      reports_.say("camera",
                   "no camera '" + request.name + "' (left_hand_camera, right_hand_camera, head_camera)");
      response.err = ENODEV;
      return true;
    }
    if (!options_.camera) {
      response.err = EIO;  // a silent camera, as the options asked
      return true;
    }
    if (!camera->open && openCameras() >= kMostOpenCameras) {
      reports_.say("camera", request.name + " not opened: two cameras are open, close one first");
      response.err = EBUSY;
      return true;
    }
    bool flip = false, mirror = false;
    for (const Control& control : request.settings.controls) {
      if (control.id == Control::CAMERA_CONTROL_FLIP) flip = control.value != 0;
      if (control.id == Control::CAMERA_CONTROL_MIRROR) mirror = control.value != 0;
      if (control.id == Control::CAMERA_CONTROL_RESOLUTION_HALF && control.value != 0) {
        reports_.say("camera", "half resolution (2x2 binning) is not simulated");
        response.err = EINVAL;
        return true;
      }
      const bool window_x = control.id == Control::CAMERA_CONTROL_WINDOW_X;
      const int centred =
          window_x ? (1280 - request.settings.width) / 2 : (800 - request.settings.height) / 2;
      if ((window_x || control.id == Control::CAMERA_CONTROL_WINDOW_Y) && control.value >= 0 &&
          control.value != centred) {
        reports_.say("camera", "only centred windows are simulated (window " + std::to_string(control.value) +
                                   ", centred " + std::to_string(centred) + ")");
        response.err = EINVAL;
        return true;
      }
      // Exposure, gain and white balance are taken and have no effect.
    }
    try {
      twin_->setCameraResolution(camera->id, request.settings.width, request.settings.height);
    } catch (const std::runtime_error& e) {
      reports_.say("camera", e.what());
      response.err = EINVAL;
      return true;
    }
    if (request.settings.fps > 0) camera->fps = std::min<double>(request.settings.fps, kMostCameraFps);
    camera->flip = flip;
    camera->mirror = mirror;
    powerCamera(*camera);
    response.err = 0;
    return true;
  }

  bool onCloseCamera(baxter_core_msgs::CloseCamera::Request& request,
                     baxter_core_msgs::CloseCamera::Response& response) {
    ServedCamera* camera = findCamera(request.name);
    if (!camera || !camera->open) {
      response.err = EINVAL;  // not open (the SDK takes this as closed)
      return true;
    }
    unpowerCamera(*camera);
    response.err = 0;
    return true;
  }

  // Only powered cameras can be listed (baxter_interface pull request 43).
  bool onListCameras(baxter_core_msgs::ListCameras::Request&,
                     baxter_core_msgs::ListCameras::Response& response) {
    for (const ServedCamera& c : cameras_)
      if (c.open) response.cameras.push_back(cameraName(c.id));
    return true;
  }

  // baxter_tools' "clear and re-enumerate": the cameras as after boot.
  bool onResetCameras(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    bootCameras();
    return true;
  }

  // Baxter's IK service: each pose (in base) solved from the seeds the
  // request allows, in the SDK's order (the user's, then the current
  // angles, then the neutral pose standing in for Baxter's null-space map).
  bool onSolveIk(ArmSide side, baxter_core_msgs::SolvePositionIK::Request& request,
                 baxter_core_msgs::SolvePositionIK::Response& response) {
    using Request = baxter_core_msgs::SolvePositionIK::Request;
    const int s = side == ArmSide::kLeft ? 0 : 1;
    const auto& names = armJointNames(side);
    JointVector current;
    {
      std::lock_guard<std::mutex> lock(ik_mutex_);
      current = ik_current_[s];
    }
    for (size_t p = 0; p < request.pose_stamp.size(); ++p) {
      const geometry_msgs::PoseStamped& asked = request.pose_stamp[p];
      sensor_msgs::JointState answer;
      answer.header.stamp = ros::Time::now();
      std::uint8_t result = response.RESULT_INVALID;
      const std::string& frame = asked.header.frame_id;
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      const auto& o = asked.pose.orientation;
      const Eigen::Quaterniond rotation(o.w, o.x, o.y, o.z);
      const bool usable = (frame.empty() || frame == "base" || frame == "/base") && rotation.norm() > 0.5;
      if (!usable) {
        ROS_WARN_THROTTLE(
            1.0,
            "baxter-twin-ros: IK service: frame '%s' or its quaternion is not usable (poses are in 'base')",
            frame.c_str());
      }
      target.linear() = rotation.normalized().toRotationMatrix();
      target.translation() << asked.pose.position.x, asked.pose.position.y, asked.pose.position.z;
      // The seeds to try, each with the result type it reports.
      std::vector<std::pair<std::uint8_t, JointVector>> seeds;
      const bool auto_mode = request.seed_mode == Request::SEED_AUTO;
      if ((auto_mode || request.seed_mode == Request::SEED_USER) && p < request.seed_angles.size()) {
        const sensor_msgs::JointState& given = request.seed_angles[p];
        JointVector seed = current;
        bool any = false;
        for (size_t i = 0; i < given.name.size() && i < given.position.size(); ++i) {
          for (int j = 0; j < kArmJoints; ++j) {
            if (given.name[i] == names[j] && std::isfinite(given.position[i])) {
              seed[j] = given.position[i];
              any = true;
            }
          }
        }
        if (any) seeds.emplace_back(Request::SEED_USER, seed);
      }
      if (auto_mode || request.seed_mode == Request::SEED_CURRENT)
        seeds.emplace_back(Request::SEED_CURRENT, current);
      if (auto_mode || request.seed_mode == Request::SEED_NS_MAP) {
        seeds.emplace_back(Request::SEED_NS_MAP, side == ArmSide::kLeft ? neutral_.left : neutral_.right);
      }
      for (const auto& [type, seed] : seeds) {
        if (!usable) break;
        const std::optional<JointVector> q = solvePoseIk(*gripper_chain_[s], target, seed);
        if (!q) continue;
        answer.name.assign(names.begin(), names.end());
        answer.position.assign(q->data(), q->data() + kArmJoints);
        result = type;
        break;
      }
      response.joints.push_back(answer);
      response.isValid.push_back(result != response.RESULT_INVALID);
      response.result_type.push_back(result);
    }
    return true;
  }

  static geometry_msgs::TransformStamped transformMessage(const std::string& parent, const std::string& child,
                                                          const Eigen::Isometry3d& pose,
                                                          const ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = parent;
    t.child_frame_id = child;
    t.transform.translation.x = pose.translation().x();
    t.transform.translation.y = pose.translation().y();
    t.transform.translation.z = pose.translation().z();
    const Eigen::Quaterniond q(pose.linear());
    t.transform.rotation.x = q.x();
    t.transform.rotation.y = q.y();
    t.transform.rotation.z = q.z();
    t.transform.rotation.w = q.w();
    return t;
  }

  // Every fixed joint of the URDF once, latched; the moving ones on /tf.
  void publishStaticTransforms(const RobotModel& robot) {
    tf2_msgs::TFMessage fixed;
    const ros::Time stamp = ros::Time::now();
    for (const std::string& name : robot.jointNames()) {
      const JointDescription& joint = robot.joint(name);
      if (joint.type == JointType::kFixed) {
        fixed.transforms.push_back(
            transformMessage(joint.parent_link, joint.child_link, joint.parent_to_joint, stamp));
      } else {
        moving_joints_.push_back(joint);
      }
    }
    tf_static_pub_.publish(fixed);
  }

  void publishTransforms() {
    tf2_msgs::TFMessage message;
    const ros::Time stamp = ros::Time::now();
    for (const JointDescription& joint : moving_joints_) {
      double value = 0.0;
      if (joint.name == "head_pan") {
        value = peripherals_->headPan();
      } else {
        for (int s = 0; s < 2; ++s) {
          const ArmSide side = s == 0 ? ArmSide::kLeft : ArmSide::kRight;
          const auto& names = armJointNames(side);
          for (int j = 0; j < kArmJoints; ++j) {
            if (names[j] == joint.name) value = last_.arm(side).position[j];
          }
        }
      }
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (joint.type == JointType::kPrismatic) {
        motion.translation() = joint.axis * value;
      } else {
        motion.linear() = Eigen::AngleAxisd(value, joint.axis.normalized()).toRotationMatrix();
      }
      message.transforms.push_back(
          transformMessage(joint.parent_link, joint.child_link, joint.parent_to_joint * motion, stamp));
    }
    tf_pub_.publish(message);
  }

  // Drawn beside the physics, one picture at a time (a picture takes
  // milliseconds, the loop may not): the open camera that is due, taking
  // turns, and only open ones.
  void startCameras(double t) {
    for (int k = 1; k <= kTwinCameras; ++k) {
      ServedCamera& c = cameras_[(last_camera_ + k) % kTwinCameras];
      if (!c.open || t + 1e-9 < c.next) continue;
      if (!twin_->startCameraImage(c.id)) return;  // still drawing the last one
      c.next += 1.0 / c.fps;
      if (c.next < t) c.next = t;
      last_camera_ = static_cast<int>(c.id);
      return;
    }
  }

  void publishCamera() {
    CameraFrame frame;
    TwinCamera id;
    if (!twin_->takeCameraImage(frame, &id)) return;
    ServedCamera& camera = cameras_[static_cast<int>(id)];
    if (!camera.open) return;  // closed while it was drawn
    if (camera.flip && camera.mirror) {
      cv::flip(frame.image, frame.image, -1);
    } else if (camera.flip) {
      cv::flip(frame.image, frame.image, 0);
    } else if (camera.mirror) {
      cv::flip(frame.image, frame.image, 1);
    }
    sensor_msgs::Image image;
    bgrToImage(frame.image, image);
    image.header.stamp = ros::Time::now();
    image.header.frame_id = cameraName(id);
    image.header.seq = ++camera.seq;
    sensor_msgs::CameraInfo info;
    cameraInfoFromIntrinsics(frame.intrinsics, info);
    const LensCoefficients lens = twin_->reportedLensDistortion(id);
    info.D.assign(lens.begin(), lens.end());
    info.header = image.header;
    camera.image.publish(image);
    camera.info.publish(info);
    camera.info_std.publish(info);
  }

  TwinRosOptions options_;
  ThrottledReport reports_;
  std::unique_ptr<MujocoTwin> twin_;
  std::unique_ptr<ResultFolder> truth_folder_;  // --truth-out
  std::string master_;
  std::unique_ptr<ros::NodeHandle> node_;
  ros::Publisher joint_pub_, state_pub_, endpoint_pub_[2], gravity_pub_[2];
  std::vector<ros::Subscriber> subs_;
  std::vector<ros::ServiceServer> services_;
  ServedCamera cameras_[kTwinCameras];
  int last_camera_ = 0;
  std::unique_ptr<ros::NodeHandle> ik_node_;
  ros::CallbackQueue ik_queue_;
  std::unique_ptr<ros::AsyncSpinner> ik_spinner_;
  std::mutex ik_mutex_;
  JointVector ik_current_[2] = {JointVector::Zero(), JointVector::Zero()};
  std::vector<ros::ServiceServer> ik_services_;
  std::unique_ptr<TwinPeripherals> peripherals_;
  ros::Publisher tf_pub_, tf_static_pub_;
  std::vector<JointDescription> moving_joints_;
  BothArms neutral_;
  size_t head_pan_index_ = 1;
  std::optional<ArmChain> gripper_chain_[2];
  std::array<int, kArmJoints> joint_index_[2];
  AssemblyState state_;
  int rate_ = 100;
  bool realtime_ = false;
  sensor_msgs::JointState joint_message_;
  std::uint32_t joint_seq_ = 0;
  RobotState last_;
};

}  // namespace

int serveTwinOverRos(const TwinRosOptions& options) {
  Server server(options);
  const int status = server.run();
  stopRos();
  return status;
}

}  // namespace baxter
