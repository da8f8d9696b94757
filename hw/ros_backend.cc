#include "ros_backend.h"

#include <baxter_core_msgs/AssemblyState.h>
#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/JointCommand.h>
#include <baxter_core_msgs/OpenCamera.h>
#include <baxter_core_msgs/SEAJointState.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt16.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "model/model_files.h"
#include "ros_conversions.h"
#include "ros_runtime.h"
#include "vision/lens_distortion.h"

namespace baxter {

namespace {

using Clock = std::chrono::steady_clock;

// The frames the drawing needs, and where they hang on the robot.
const char* const kNeededFrames[] = {"right_pen_tip", "left_hand_camera"};

std::string urdfOrigin(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d ypr = pose.linear().eulerAngles(2, 1, 0);  // URDF rpy: R = Rz(y) Ry(p) Rx(r)
  std::ostringstream out;
  out.precision(17);
  out << "<origin xyz=\"" << pose.translation().x() << " " << pose.translation().y() << " "
      << pose.translation().z() << "\" rpy=\"" << ypr[2] << " " << ypr[1] << " " << ypr[0] << "\"/>";
  return out.str();
}

}  // namespace

std::string withProjectFrames(const std::string& robot_xml, const RobotModel& robot,
                              const RobotModel& project, std::vector<std::string>& grafted) {
  std::string extra;
  for (const char* frame : kNeededFrames) {
    if (robot.hasLink(frame)) continue;
    if (!project.hasLink(frame)) throw std::runtime_error(std::string("models/: no frame ") + frame);
    std::string ancestor = frame;
    while (!robot.hasLink(ancestor)) {
      const std::string& joint = project.link(ancestor).parent_joint;
      if (joint.empty())
        throw std::runtime_error(std::string("the robot's description has no ancestor of ") + frame);
      ancestor = project.joint(joint).parent_link;
    }
    const Eigen::Isometry3d offset = project.linkPose(ancestor).inverse() * project.linkPose(frame);
    extra += std::string("  <link name=\"") + frame + "\"/>\n  <joint name=\"" + frame +
             "_baxter_draw_joint\" type=\"fixed\">\n    <parent link=\"" + ancestor +
             "\"/>\n    <child link=\"" + frame + "\"/>\n    " + urdfOrigin(offset) + "\n  </joint>\n";
    grafted.push_back(std::string(frame) + " (on " + ancestor + ")");
  }
  if (extra.empty()) return robot_xml;
  const size_t end = robot_xml.rfind("</robot>");
  if (end == std::string::npos) throw std::runtime_error("/robot_description: no </robot>");
  return robot_xml.substr(0, end) + extra + robot_xml.substr(end);
}

struct RosBaxter::Impl {
  RosBackendOptions options;
  std::string master;
  Clock::time_point start = Clock::now();
  std::unique_ptr<ros::NodeHandle> node;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  ros::Subscriber joint_sub, state_sub, image_sub, info_sub, gravity_sub, endpoint_sub;
  ros::Publisher command_pub[2], timeout_pub[2], speed_pub[2], enable_pub, rate_pub;

  std::optional<RobotModel> model;
  std::string model_source;
  LensRemap undistortion{LensRemap::Direction::kOutOfLens};
  std::optional<ArmChain> pen_chain;
  ArmLimits limits[2];

  // Written by the callbacks (spinner thread), read by the control thread.
  mutable std::mutex mutex;
  ArmJointState arms[2];
  bool have_arm[2] = {false, false};
  double joint_state_time = -1.0;  // s on time()
  std::array<int, kArmJoints> index[2];
  size_t index_names = 0;
  JointVector gravity = JointVector::Zero();
  double gravity_time = -1.0;
  baxter_core_msgs::AssemblyState robot_state;
  bool have_robot_state = false;
  sensor_msgs::ImageConstPtr image;
  double image_time = -1.0;
  sensor_msgs::CameraInfo camera_info;
  bool have_camera_info = false;
  CommandMode mode[2] = {CommandMode::kPosition, CommandMode::kPosition};

  std::atomic<bool> fault{false};
  std::string fault_message;  // under mutex
  bool enabled_by_us = false;
  bool commanding = false;  // sent a command since the last exit from control

  Clock::time_point next_tick;
  bool ticking = false;
  Clock::time_point last_tick;
  RosLoopFigures figures;
  baxter_core_msgs::JointCommand command[2];

  std::mutex bag_mutex;
  rosbag::Bag bag;
  bool recording = false;

  double now() const { return std::chrono::duration<double>(Clock::now() - start).count(); }

  template <typename M>
  void record(const std::string& topic, const M& message) {
    if (!recording) return;
    std::lock_guard<std::mutex> lock(bag_mutex);
    if (recording) bag.write(topic, ros::Time::now(), message);
  }

  void onJointStates(const sensor_msgs::JointState::ConstPtr& m) {
    record(topic::kJointStates, *m);
    std::lock_guard<std::mutex> lock(mutex);
    bool updated = false;
    for (int s = 0; s < 2; ++s) {
      const ArmSide side = s == 0 ? ArmSide::kLeft : ArmSide::kRight;
      std::array<int, kArmJoints>& at = index[s];
      const bool cached = index_names == m->name.size() && at[0] >= 0 &&
                          static_cast<size_t>(at[0]) < m->name.size() &&
                          m->name[at[0]] == armJointNames(side)[0];
      if (!cached && !findArmJoints(m->name, side, at)) continue;  // a gripper's message
      ArmJointState& arm = arms[s];
      for (int j = 0; j < kArmJoints; ++j) {
        const size_t i = static_cast<size_t>(at[j]);
        arm.position[j] = i < m->position.size() ? m->position[i] : 0.0;
        arm.velocity[j] = i < m->velocity.size() ? m->velocity[i] : 0.0;
        arm.effort[j] = i < m->effort.size() ? m->effort[i] : 0.0;
      }
      have_arm[s] = true;
      updated = true;
    }
    if (updated) {
      index_names = m->name.size();
      joint_state_time = now();
    }
  }

  void onRobotState(const baxter_core_msgs::AssemblyState::ConstPtr& m) {
    record(topic::kRobotState, *m);
    std::lock_guard<std::mutex> lock(mutex);
    robot_state = *m;
    have_robot_state = true;
  }

  void onGravity(const baxter_core_msgs::SEAJointState::ConstPtr& m) {
    record(limbTopic(ArmSide::kRight, "gravity_compensation_torques"), *m);
    std::array<int, kArmJoints> at;
    if (!findArmJoints(m->name, ArmSide::kRight, at)) return;
    std::lock_guard<std::mutex> lock(mutex);
    for (int j = 0; j < kArmJoints; ++j) {
      const size_t i = static_cast<size_t>(at[j]);
      if (i >= m->gravity_only.size()) return;
      gravity[j] = m->gravity_only[i];
    }
    gravity_time = now();
  }

  void onImage(const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    image = m;
    image_time = now();
  }

  void onCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!have_camera_info) record(topic::kLeftHandCameraInfo, *m);
    camera_info = *m;
    have_camera_info = true;
  }

  void publishCommand(int s) {
    if (options.dry_run) return;
    command_pub[s].publish(command[s]);
    record(command_pub[s].getTopic(), command[s]);
  }

  void exitControlMode() {
    if (options.dry_run) return;
    ArmJointState hold[2];
    bool have[2];
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (int s = 0; s < 2; ++s) {
        hold[s] = arms[s];
        have[s] = have_arm[s];
      }
    }
    std_msgs::Float64 timeout;
    timeout.data = 0.2;
    for (int s = 0; s < 2; ++s) {
      timeout_pub[s].publish(timeout);
      if (!have[s] || !commanding) continue;
      command[s].mode = baxter_core_msgs::JointCommand::POSITION_MODE;
      for (int j = 0; j < kArmJoints; ++j) command[s].command[j] = hold[s].position[j];
      publishCommand(s);
      mode[s] = CommandMode::kPosition;
    }
    commanding = false;
  }

  void stop(const std::string& reason) {
    if (fault.exchange(true)) return;
    {
      std::lock_guard<std::mutex> lock(mutex);
      fault_message = reason;
    }
    exitControlMode();
  }

  // The watchdog: every reason to stop.
  void check() {
    if (fault) return;
    const double t = now();
    std::ostringstream reason;
    reason.precision(2);
    reason << std::fixed;
    if (stopRequested()) {
      stop("interrupted (Ctrl-C): position hold where the arms are");
      return;
    }
    if (!ros::ok()) {
      stop("the ROS connection was shut down");
      return;
    }
    double state_age, camera_age;
    baxter_core_msgs::AssemblyState robot;
    {
      std::lock_guard<std::mutex> lock(mutex);
      state_age = t - joint_state_time;
      camera_age = t - (image_time >= 0 ? image_time : 0.0);
      robot = robot_state;
    }
    if (state_age > options.stale_after) {
      reason << "no joint states on " << topic::kJointStates << " for " << state_age << " s (more than "
             << options.stale_after << " s): the robot or its driver stopped";
      stop(reason.str());
    } else if (camera_age > options.camera_silent_after) {
      reason << "no picture on " << topic::kLeftHandImage << " for " << camera_age << " s (more than "
             << options.camera_silent_after << " s): the hand camera is silent";
      stop(reason.str());
    } else if (robot.stopped) {
      stop("the robot is e-stopped (" + estopText(robot) + ")");
    } else if (robot.error) {
      stop("the robot reports an error on " + std::string(topic::kRobotState));
    } else if (enabled_by_us && !robot.enabled) {
      stop("the robot was disabled");
    }
  }

  static std::string estopText(const baxter_core_msgs::AssemblyState& s) {
    static const char* buttons[] = {"button unpressed", "button pressed", "button unknown",
                                    "button released"};
    static const char* sources[] = {"no source", "user", "unknown source", "joint fault",
                                    "brain heartbeat lost"};
    std::string text = s.estop_button < 4 ? buttons[s.estop_button] : "button ?";
    text += std::string(", ") + (s.estop_source < 5 ? sources[s.estop_source] : "source ?");
    return text;
  }
};

RosBaxter::RosBaxter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<RosBaxter> RosBaxter::connect(const RosBackendOptions& options) {
  auto impl = std::make_unique<Impl>();
  Impl& r = *impl;
  r.options = options;
  // Before roscpp starts its threads, so that they share the priority.
  r.figures.realtime = requestRealtimeScheduling(options.realtime_priority);
  r.master = startRos(options.node_name, options.master_uri, options.master_timeout);
  r.node = std::make_unique<ros::NodeHandle>();
  ros::NodeHandle& n = *r.node;
  const ros::TransportHints fast = ros::TransportHints().tcpNoDelay();
  r.joint_sub = n.subscribe(topic::kJointStates, 10, &Impl::onJointStates, &r, fast);
  r.state_sub = n.subscribe(topic::kRobotState, 10, &Impl::onRobotState, &r);
  r.gravity_sub =
      n.subscribe(limbTopic(ArmSide::kRight, "gravity_compensation_torques"), 10, &Impl::onGravity, &r, fast);
  r.image_sub = n.subscribe(topic::kLeftHandImage, 2, &Impl::onImage, &r);
  r.info_sub = n.subscribe(topic::kLeftHandCameraInfo, 2, &Impl::onCameraInfo, &r);
  r.endpoint_sub = n.subscribe<baxter_core_msgs::EndpointState>(
      limbTopic(ArmSide::kRight, "endpoint_state"), 10,
      [&r](const baxter_core_msgs::EndpointState::ConstPtr& m) {
        r.record(limbTopic(ArmSide::kRight, "endpoint_state"), *m);
      });
  for (int s = 0; s < 2; ++s) {
    const ArmSide side = s == 0 ? ArmSide::kLeft : ArmSide::kRight;
    r.command_pub[s] = n.advertise<baxter_core_msgs::JointCommand>(limbTopic(side, "joint_command"), 10);
    r.timeout_pub[s] = n.advertise<std_msgs::Float64>(limbTopic(side, "joint_command_timeout"), 1, true);
    r.speed_pub[s] = n.advertise<std_msgs::Float64>(limbTopic(side, "set_speed_ratio"), 1, true);
    r.command[s].command.assign(kArmJoints, 0.0);
    r.command[s].names.assign(armJointNames(side).begin(), armJointNames(side).end());
    r.index[s].fill(-1);
  }
  r.enable_pub = n.advertise<std_msgs::Bool>(topic::kEnable, 1, true);
  r.rate_pub = n.advertise<std_msgs::UInt16>(topic::kJointStatePublishRate, 1, true);
  r.spinner = std::make_unique<ros::AsyncSpinner>(1);
  r.spinner->start();

  // The robot's joint states at the control rate (the SDK's examples do the
  // same); it changes nothing else.
  std_msgs::UInt16 rate;
  rate.data = static_cast<std::uint16_t>(options.joint_state_rate);
  r.rate_pub.publish(rate);

  // The first states.
  const auto deadline = Clock::now() + std::chrono::duration<double>(options.state_timeout);
  bool have_joints = false, have_state = false;
  while (Clock::now() < deadline && !stopRequested()) {
    {
      std::lock_guard<std::mutex> lock(r.mutex);
      have_joints = r.have_arm[0] && r.have_arm[1];
      have_state = r.have_robot_state;
    }
    if (have_joints && have_state) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::ostringstream where;
  where << " within " << options.state_timeout << " s from the master at " << r.master;
  if (!have_joints) {
    throw std::runtime_error(std::string("no joint states of both arms on ") + topic::kJointStates +
                             where.str() + " (is the robot, or baxter-twin-ros, running?)");
  }
  if (!have_state)
    throw std::runtime_error(std::string("no robot state on ") + topic::kRobotState + where.str());

  // The robot's own description, with this project's frames added.
  const RobotModel project =
      RobotModel::fromUrdfFile(options.fallback_urdf.empty() ? defaultUrdfPath() : options.fallback_urdf);
  std::string xml;
  if (n.getParam(topic::kRobotDescription, xml) && !xml.empty()) {
    const RobotModel robot = RobotModel::fromUrdfString(xml, topic::kRobotDescription);
    std::vector<std::string> grafted;
    const std::string full = withProjectFrames(xml, robot, project, grafted);
    r.model.emplace(RobotModel::fromUrdfString(full, topic::kRobotDescription));
    r.model_source = topic::kRobotDescription;
    for (const std::string& g : grafted) r.model_source += ", " + g + " from models/";
  } else {
    r.model.emplace(project);
    r.model_source = project.source() + " (the robot has no /robot_description)";
  }
  r.pen_chain.emplace(r.model->armChain("base", "right_pen_tip"));
  for (int s = 0; s < 2; ++s) {
    r.limits[s] = ArmLimits::of(r.model->armChain("base", s == 0 ? "left_hand_camera" : "right_pen_tip"));
  }

  if (!options.bag_path.empty()) {
    std::lock_guard<std::mutex> lock(r.bag_mutex);
    try {
      r.bag.open(options.bag_path, rosbag::bagmode::Write);
      // LZ4: chunks compressed as they are written, fast enough for the
      // 1 kHz command stream (bz2 is smaller but several times slower).
      r.bag.setCompression(rosbag::compression::LZ4);
    } catch (const std::exception& e) {
      throw std::runtime_error(options.bag_path + ": cannot write the bag (" + e.what() + ")");
    }
    r.recording = true;
  }
  {
    // The camera watchdog counts from now.
    std::lock_guard<std::mutex> lock(r.mutex);
    if (r.image_time < 0) r.image_time = r.now();
  }
  return std::unique_ptr<RosBaxter>(new RosBaxter(std::move(impl)));
}

RosBaxter::~RosBaxter() {
  if (!impl_->fault) impl_->exitControlMode();
  stopRecording();
  // Let the last commands leave before the node goes.
  ros::WallDuration(0.05).sleep();
  impl_->spinner->stop();
}

const RobotModel& RosBaxter::model() const { return *impl_->model; }
const std::string& RosBaxter::modelSource() const { return impl_->model_source; }

void RosBaxter::enable() {
  Impl& r = *impl_;
  auto snapshot = [&r] {
    std::lock_guard<std::mutex> lock(r.mutex);
    return r.robot_state;
  };
  baxter_core_msgs::AssemblyState state = snapshot();
  if (state.stopped) {
    throw std::runtime_error("the robot is e-stopped (" + Impl::estopText(state) +
                             "): release the e-stop and reset the robot first");
  }
  if (state.error) throw std::runtime_error("the robot reports an error on /robot/state: reset it first");
  if (!state.enabled && r.options.dry_run) {
    throw std::runtime_error("the robot is not enabled, and a dry run does not enable it");
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(r.options.enable_timeout);
  std_msgs::Bool on;
  on.data = true;
  while (!state.enabled) {
    if (Clock::now() > deadline || stopRequested()) {
      std::ostringstream message;
      message << "the robot did not enable within " << r.options.enable_timeout
              << " s (/robot/state: enabled " << int(state.enabled) << ", stopped " << int(state.stopped)
              << ", error " << int(state.error) << ", " << Impl::estopText(state) << ")";
      throw std::runtime_error(message.str());
    }
    r.enable_pub.publish(on);
    r.record(topic::kEnable, on);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    state = snapshot();
  }
  r.enabled_by_us = true;
  if (!r.options.dry_run) {
    std_msgs::Float64 timeout;
    timeout.data = r.options.command_timeout;
    for (int s = 0; s < 2; ++s) r.timeout_pub[s].publish(timeout);
  }
}

void RosBaxter::exitControlMode() { impl_->exitControlMode(); }

RosLoopFigures RosBaxter::loopFigures() const { return impl_->figures; }

void RosBaxter::stopRecording() {
  std::lock_guard<std::mutex> lock(impl_->bag_mutex);
  if (!impl_->recording) return;
  impl_->bag.close();
  impl_->recording = false;
}

void RosBaxter::read(RobotState& state) {
  Impl& r = *impl_;
  r.check();
  const double t = r.now();
  JointVector gravity;
  bool fresh_gravity;
  double measured = t;
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    state.left = r.arms[0];
    state.right = r.arms[1];
    state.enabled = r.robot_state.enabled;
    gravity = r.gravity;
    measured = r.joint_state_time;
    fresh_gravity = r.gravity_time >= 0 && t - r.gravity_time < 0.5;
    r.figures.max_state_age_ms = std::max(r.figures.max_state_age_ms, (t - r.joint_state_time) * 1000);
  }
  state.time = measured;  // when the joint state arrived
  state.fault = r.fault;
  state.left_mode = r.mode[0];
  state.right_mode = r.mode[1];
  // The pen tip's state from the robot's model, as the twin computes it:
  // the robot's endpoint_state is the gripper's, not the pen's. The gravity
  // is the robot's own model's when it publishes it.
  if (!fresh_gravity) gravity = r.pen_chain->gravityTorques(state.right.position);
  state.endpoint = estimateEndpoint(*r.pen_chain, state.right, gravity);
}

void RosBaxter::write(ArmSide arm, const ArmCommand& command) {
  Impl& r = *impl_;
  if (r.fault || !command.values.allFinite()) return;
  const int s = arm == ArmSide::kLeft ? 0 : 1;
  const JointVector values = limitedCommand(command, r.limits[s]);
  r.command[s].mode = static_cast<int>(command.mode);
  for (int j = 0; j < kArmJoints; ++j) r.command[s].command[j] = values[j];
  r.mode[s] = command.mode;
  r.commanding = true;
  r.publishCommand(s);
}

void RosBaxter::setPositionSpeedRatio(ArmSide arm, double ratio) {
  Impl& r = *impl_;
  if (r.fault || r.options.dry_run || !std::isfinite(ratio)) return;
  std_msgs::Float64 m;
  m.data = std::clamp(ratio, 0.0, 1.0);
  const int s = arm == ArmSide::kLeft ? 0 : 1;
  r.speed_pub[s].publish(m);
  r.record(r.speed_pub[s].getTopic(), m);
}

bool RosBaxter::grabLeftHandImage(CameraFrame& frame) {
  Impl& r = *impl_;
  const double asked = r.now();
  sensor_msgs::ImageConstPtr image;
  sensor_msgs::CameraInfo info;
  bool have_info = false;
  // A picture taken after the request (the arm has settled by then).
  while (!r.fault) {
    {
      std::lock_guard<std::mutex> lock(r.mutex);
      if (r.image && r.image_time > asked) {
        image = r.image;
        info = r.camera_info;
        have_info = r.have_camera_info;
      }
    }
    if (image) break;
    r.check();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!image) return false;
  r.record(topic::kLeftHandImage, *image);
  cv::Mat bgr = imageToBgr(*image);
  if (bgr.empty()) {
    r.stop("the hand camera's pictures have an encoding this program does not read: " + image->encoding);
    return false;
  }
  frame.intrinsics = CameraIntrinsics();
  frame.intrinsics.width = bgr.cols;
  frame.intrinsics.height = bgr.rows;
  if (have_info) {
    frame.intrinsics = intrinsicsFromCameraInfo(info);
    bool distorted = false;
    for (double d : info.D) distorted |= d != 0.0;
    if (distorted) {
      // The core's camera model is a pinhole: undistort here (plumb_bob's
      // five coefficients through maps kept from picture to picture).
      cv::Mat straight;
      if (info.D.size() == 5 && frame.intrinsics.width == bgr.cols && frame.intrinsics.height == bgr.rows) {
        LensCoefficients d;
        std::copy(info.D.begin(), info.D.end(), d.begin());
        r.undistortion.apply(bgr, straight, frame.intrinsics, d);
      } else {
        const cv::Matx33d k(frame.intrinsics.fx, 0, frame.intrinsics.cx, 0, frame.intrinsics.fy,
                            frame.intrinsics.cy, 0, 0, 1);
        cv::undistort(bgr, straight, k, info.D);
      }
      bgr = straight;
    }
  }
  frame.image = bgr;
  frame.time = r.now();
  // Waiting for a picture is not a late tick: the loop starts again.
  r.ticking = false;
  return true;
}

void RosBaxter::setLeftHandCameraResolution(int width, int height) {
  Impl& r = *impl_;
  if (!isBaxterCameraMode(width, height)) {
    throw std::runtime_error("the hand camera has no " + std::to_string(width) + "x" +
                             std::to_string(height) + " mode");
  }
  auto inMode = [&] {
    std::lock_guard<std::mutex> lock(r.mutex);
    return r.image && static_cast<int>(r.image->width) == width &&
           static_cast<int>(r.image->height) == height && r.have_camera_info &&
           static_cast<int>(r.camera_info.width) == width && static_cast<int>(r.camera_info.height) == height;
  };
  if (inMode()) return;
  if (r.options.dry_run) throw std::runtime_error("a dry run changes no camera setting");
  const char* const service = topic::kOpenCamera;
  if (!ros::service::waitForService(service, ros::Duration(5.0))) {
    throw std::runtime_error(std::string("the robot offers no ") + service + " service");
  }
  baxter_core_msgs::OpenCamera open;
  open.request.name = "left_hand_camera";
  open.request.settings.width = width;
  open.request.settings.height = height;
  open.request.settings.fps = static_cast<float>(r.options.camera_fps);
  if (!ros::service::call(service, open)) throw std::runtime_error(std::string(service) + " failed");
  if (open.response.err != 0) {
    throw std::runtime_error(std::string(service) + " refused " + std::to_string(width) + "x" +
                             std::to_string(height) + ": " + std::strerror(open.response.err));
  }
  {
    // The camera restarts: its silence is counted from the request.
    std::lock_guard<std::mutex> lock(r.mutex);
    r.image_time = r.now();
  }
  const double asked = r.now();
  while (!inMode()) {
    r.check();
    if (r.fault) throw std::runtime_error("the robot was stopped while the hand camera changed its mode");
    if (r.now() - asked > 5.0) {
      throw std::runtime_error("the hand camera sent no " + std::to_string(width) + "x" +
                               std::to_string(height) + " picture within 5 s of " + service);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // Waiting for the camera is not a late tick: the loop starts again.
  r.ticking = false;
}

double RosBaxter::time() const { return impl_->now(); }

void RosBaxter::waitForNextTick() {
  Impl& r = *impl_;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(r.options.control_period));
  const auto now = Clock::now();
  if (!r.ticking) {
    r.ticking = true;
    r.next_tick = now;
    r.last_tick = now;
  }
  r.next_tick += period;
  if (now > r.next_tick + period) {
    ++r.figures.missed_ticks;  // a whole period late: start again from now
    r.next_tick = now;
  } else {
    std::this_thread::sleep_until(r.next_tick);
  }
  const auto woke = Clock::now();
  ++r.figures.ticks;
  r.figures.max_tick_gap_ms = std::max(r.figures.max_tick_gap_ms,
                                       std::chrono::duration<double, std::milli>(woke - r.last_tick).count());
  r.last_tick = woke;
  r.check();
}

double RosBaxter::controlPeriod() const { return impl_->options.control_period; }

std::string RosBaxter::description() const {
  std::string text = "Baxter over ROS at " + impl_->master;
  if (impl_->options.dry_run) text += " (dry run: no commands sent)";
  return text;
}

std::string RosBaxter::faultMessage() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->fault_message;
}

}  // namespace baxter
