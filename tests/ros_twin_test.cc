// baxter-twin-ros behind Baxter's own interface: every topic with its type
// and about its rate, the publish-rate topic, enable, the command timeout.
// A real rosmaster on a free port; the twin as a child process; this test
// as a ROS node.
#include <baxter_core_msgs/AssemblyState.h>
#include <baxter_core_msgs/CameraControl.h>
#include <baxter_core_msgs/CloseCamera.h>
#include <baxter_core_msgs/DigitalIOState.h>
#include <baxter_core_msgs/EndEffectorCommand.h>
#include <baxter_core_msgs/EndEffectorProperties.h>
#include <baxter_core_msgs/EndEffectorState.h>
#include <baxter_core_msgs/EndpointState.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/HeadState.h>
#include <baxter_core_msgs/JointCommand.h>
#include <baxter_core_msgs/ListCameras.h>
#include <baxter_core_msgs/NavigatorState.h>
#include <baxter_core_msgs/OpenCamera.h>
#include <baxter_core_msgs/SEAJointState.h>
#include <baxter_core_msgs/SolvePositionIK.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt16.h>
#include <std_srvs/Empty.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "ros_runtime.h"
#include "ros_support.h"

namespace baxter {
namespace {

using test::ChildProcess;
using test::RosMaster;

// Counts the messages of one topic and keeps the last one.
template <typename M>
struct Counter {
  std::atomic<int> count{0};
  std::mutex mutex;
  M last;
  ros::Subscriber subscriber;
  void subscribe(ros::NodeHandle& node, const std::string& topic) {
    subscriber = node.subscribe<M>(topic, 100, [this](const typename M::ConstPtr& m) {
      std::lock_guard<std::mutex> lock(mutex);
      last = *m;
      ++count;
    });
  }
  double rateOver(double seconds) {
    const int before = count;
    ros::WallDuration(seconds).sleep();
    return (count - before) / seconds;
  }
};

class TwinOverRos : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new std::filesystem::path(test::testFolder("ros_twin"));
    master_ = new RosMaster(*folder_);
    twin_ = new ChildProcess({test::program("baxter-twin-ros"), "--quiet", "--scenario",
                              std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios/served_lens.yaml"},
                             *folder_ / "twin.log");
    startRos("ros_twin_test", master_->uri(), 5.0);
    spinner_ = new ros::AsyncSpinner(2);
    spinner_->start();
    node_ = new ros::NodeHandle;
  }
  static void TearDownTestSuite() {
    delete node_;
    spinner_->stop();
    delete spinner_;
    twin_->signal(SIGINT);
    twin_->wait(5.0);
    delete twin_;
    delete master_;
  }
  static std::filesystem::path* folder_;
  static RosMaster* master_;
  static ChildProcess* twin_;
  static ros::AsyncSpinner* spinner_;
  static ros::NodeHandle* node_;
};

std::filesystem::path* TwinOverRos::folder_ = nullptr;
RosMaster* TwinOverRos::master_ = nullptr;
ChildProcess* TwinOverRos::twin_ = nullptr;
ros::AsyncSpinner* TwinOverRos::spinner_ = nullptr;
ros::NodeHandle* TwinOverRos::node_ = nullptr;

TEST_F(TwinOverRos, PublishesEveryTopicWithBaxtersTypeAndRate) {
  Counter<sensor_msgs::JointState> joints;
  Counter<baxter_core_msgs::AssemblyState> state;
  Counter<baxter_core_msgs::EndpointState> endpoint;
  Counter<baxter_core_msgs::SEAJointState> gravity;
  Counter<sensor_msgs::Image> image;
  Counter<sensor_msgs::CameraInfo> info;
  joints.subscribe(*node_, "/robot/joint_states");
  state.subscribe(*node_, "/robot/state");
  endpoint.subscribe(*node_, "/robot/limb/right/endpoint_state");
  gravity.subscribe(*node_, "/robot/limb/right/gravity_compensation_torques");
  image.subscribe(*node_, "/cameras/left_hand_camera/image");
  info.subscribe(*node_, "/cameras/left_hand_camera/camera_info");
  // Subscribers with the concrete types connect only when type and MD5 match.
  ASSERT_TRUE(twin_->running()) << twin_->output();
  const auto deadline = ros::WallTime::now() + ros::WallDuration(15.0);
  while ((joints.count == 0 || image.count == 0 || state.count == 0) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(joints.count, 0) << twin_->output();

  // The master lists the types.
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  std::map<std::string, std::string> types;
  for (const auto& t : topics) types[t.name] = t.datatype;
  EXPECT_EQ(types["/robot/joint_states"], "sensor_msgs/JointState");
  EXPECT_EQ(types["/robot/state"], "baxter_core_msgs/AssemblyState");
  EXPECT_EQ(types["/robot/limb/left/endpoint_state"], "baxter_core_msgs/EndpointState");
  EXPECT_EQ(types["/robot/limb/right/endpoint_state"], "baxter_core_msgs/EndpointState");
  EXPECT_EQ(types["/robot/limb/right/gravity_compensation_torques"], "baxter_core_msgs/SEAJointState");
  EXPECT_EQ(types["/cameras/left_hand_camera/image"], "sensor_msgs/Image");
  EXPECT_EQ(types["/cameras/left_hand_camera/camera_info"], "sensor_msgs/CameraInfo");
  std::string description;
  EXPECT_TRUE(node_->getParam("/robot_description", description));
  EXPECT_NE(description.find("right_pen_tip"), std::string::npos);

  // Rates: Baxter's defaults.
  const double joint_rate = joints.rateOver(2.0);
  EXPECT_NEAR(joint_rate, 100, 15);
  EXPECT_NEAR(endpoint.rateOver(1.0), 100, 15);
  EXPECT_NEAR(gravity.rateOver(1.0), 100, 15);
  EXPECT_NEAR(image.rateOver(2.0), 20, 4);
  EXPECT_NEAR(state.rateOver(2.0), 10, 3);
  {
    std::lock_guard<std::mutex> lock(joints.mutex);
    EXPECT_EQ(joints.last.name.size(), 17u);
    EXPECT_EQ(joints.last.name.front(), "head_nod");
    EXPECT_EQ(joints.last.position.size(), 17u);
  }
  {
    std::lock_guard<std::mutex> lock(image.mutex);
    EXPECT_EQ(image.last.encoding, "bgr8");
    EXPECT_EQ(image.last.width, 640u);
    EXPECT_EQ(image.last.height, 400u);
  }
  {
    std::lock_guard<std::mutex> lock(info.mutex);
    EXPECT_EQ(info.last.roi.x_offset, 320u);
    EXPECT_GT(info.last.K[0], 300.0);
  }
  {
    std::lock_guard<std::mutex> lock(state.mutex);
    EXPECT_FALSE(state.last.enabled) << "a Baxter starts disabled";
  }

  // /robot/joint_state_publish_rate changes the rate.
  ros::Publisher rate = node_->advertise<std_msgs::UInt16>("/robot/joint_state_publish_rate", 1, true);
  std_msgs::UInt16 fast;
  fast.data = 500;
  rate.publish(fast);
  ros::WallDuration(1.0).sleep();
  EXPECT_NEAR(joints.rateOver(2.0), 500, 60);
  fast.data = 100;
  rate.publish(fast);
}

TEST_F(TwinOverRos, EnablesMovesInVelocityModeAndHoldsAfterTheTimeout) {
  Counter<sensor_msgs::JointState> joints;
  Counter<baxter_core_msgs::AssemblyState> state;
  joints.subscribe(*node_, "/robot/joint_states");
  state.subscribe(*node_, "/robot/state");
  ros::Publisher enable = node_->advertise<std_msgs::Bool>("/robot/set_super_enable", 1, true);
  ros::Publisher command =
      node_->advertise<baxter_core_msgs::JointCommand>("/robot/limb/right/joint_command", 10);
  auto rightS0 = [&joints]() {
    std::lock_guard<std::mutex> lock(joints.mutex);
    for (size_t i = 0; i < joints.last.name.size(); ++i)
      if (joints.last.name[i] == "right_s0") return joints.last.position[i];
    return std::nan("");
  };
  const auto deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while ((joints.count == 0 || command.getNumSubscribers() == 0) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  baxter_core_msgs::JointCommand velocity;
  velocity.mode = baxter_core_msgs::JointCommand::VELOCITY_MODE;
  velocity.names = {"right_s0", "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2"};
  velocity.command = {0.2, 0, 0, 0, 0, 0, 0};
  auto drive = [&](double seconds) {
    for (int i = 0; i < seconds * 100; ++i) {
      command.publish(velocity);
      ros::WallDuration(0.01).sleep();
    }
  };
  // Disabled: commands are ignored.
  const double start = rightS0();
  drive(0.5);
  EXPECT_NEAR(rightS0(), start, 0.01);

  std_msgs::Bool on;
  on.data = true;
  enable.publish(on);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(state.mutex);
      if (state.count > 0 && state.last.enabled) break;
    }
    ros::WallDuration(0.02).sleep();
  }
  ASSERT_GT(state.count, 0);
  drive(1.0);
  const double moved = rightS0();
  EXPECT_GT(moved - start, 0.1) << "0.2 rad/s for 1 s";
  // No command for longer than the 0.2 s timeout: position hold.
  ros::WallDuration(0.6).sleep();
  const double held = rightS0();
  ros::WallDuration(0.5).sleep();
  EXPECT_NEAR(rightS0(), held, 0.005);
  EXPECT_LT(held - moved, 0.08) << "it stopped within about the timeout";
  on.data = false;
  enable.publish(on);
}

// The right arm as a client sees it: its joints in the joint states, its
// command and timeout topics, and the robot's enable.
struct RightArm {
  Counter<sensor_msgs::JointState> joints;
  Counter<baxter_core_msgs::AssemblyState> state;
  ros::Publisher enable, command, timeout;
  const std::vector<std::string> names{"right_s0", "right_s1", "right_e0", "right_e1",
                                       "right_w0", "right_w1", "right_w2"};

  explicit RightArm(ros::NodeHandle& node) {
    joints.subscribe(node, "/robot/joint_states");
    state.subscribe(node, "/robot/state");
    enable = node.advertise<std_msgs::Bool>("/robot/set_super_enable", 1, true);
    command = node.advertise<baxter_core_msgs::JointCommand>("/robot/limb/right/joint_command", 10);
    timeout = node.advertise<std_msgs::Float64>("/robot/limb/right/joint_command_timeout", 10);
  }
  // Waits for the joint states and for the twin to listen; then enables.
  bool connectAndEnable() {
    const auto deadline = ros::WallTime::now() + ros::WallDuration(15.0);
    while ((joints.count == 0 || command.getNumSubscribers() == 0 || timeout.getNumSubscribers() == 0) &&
           ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    std_msgs::Bool on;
    on.data = true;
    enable.publish(on);
    while (ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(state.mutex);
        if (state.count > 0 && state.last.enabled) return true;
      }
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }
  void disable() {
    std_msgs::Bool off;
    off.data = false;
    enable.publish(off);
  }
  std::array<double, 7> positions() {
    std::array<double, 7> q;
    q.fill(std::nan(""));
    std::lock_guard<std::mutex> lock(joints.mutex);
    for (size_t i = 0; i < joints.last.name.size(); ++i) {
      for (size_t j = 0; j < names.size(); ++j)
        if (joints.last.name[i] == names[j]) q[j] = joints.last.position[i];
    }
    return q;
  }
  void setTimeout(double seconds) {
    std_msgs::Float64 m;
    m.data = seconds;
    timeout.publish(m);
    ros::WallDuration(0.2).sleep();
  }
  // Sends a velocity command for s0 (the other joints still) at 100 Hz.
  void driveS0(double speed, double seconds) {
    baxter_core_msgs::JointCommand velocity;
    velocity.mode = baxter_core_msgs::JointCommand::VELOCITY_MODE;
    velocity.names = names;
    velocity.command = {speed, 0, 0, 0, 0, 0, 0};
    for (int i = 0; i < seconds * 100; ++i) {
      command.publish(velocity);
      ros::WallDuration(0.01).sleep();
    }
  }
};

size_t occurrences(const std::string& text, const std::string& part) {
  size_t count = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

TEST_F(TwinOverRos, AnInfiniteCommandTimeoutIsRefusedAndALongOneClamped) {
  RightArm arm(*node_);
  ASSERT_TRUE(arm.connectAndEnable()) << twin_->output();
  // Away from the nearer joint limit.
  const double speed = arm.positions()[0] > 0 ? -0.2 : 0.2;

  // +inf would let one velocity command drive the arm forever: refused, the
  // 0.2 s timeout stays.
  arm.setTimeout(std::numeric_limits<double>::infinity());
  arm.driveS0(speed, 0.5);
  const double moved = arm.positions()[0];
  ros::WallDuration(0.6).sleep();
  const double held = arm.positions()[0];
  ros::WallDuration(0.5).sleep();
  EXPECT_NEAR(arm.positions()[0], held, 0.005) << "the arm runs on after an infinite timeout";
  EXPECT_LT(std::abs(held - moved), 0.08) << "it stopped within about the 0.2 s timeout";
  EXPECT_NE(twin_->output().find("joint_command_timeout not finite: inf is not a number of seconds"),
            std::string::npos)
      << twin_->output();
  arm.setTimeout(-1);
  EXPECT_NE(twin_->output().find("joint_command_timeout not positive: -1 s is not a timeout"),
            std::string::npos)
      << twin_->output();

  // A million seconds: clamped to 5 s; the arm runs on for 5 s, then holds.
  arm.setTimeout(1e6);
  EXPECT_NE(twin_->output().find("joint_command_timeout too long: 1e+06 s clamped to 5 s"), std::string::npos)
      << twin_->output();
  arm.driveS0(speed / 4, 0.2);
  const double last_command = arm.positions()[0];
  ros::WallDuration(1.0).sleep();
  EXPECT_GT(std::abs(arm.positions()[0] - last_command), 0.03) << "a 5 s timeout, not 0.2 s";
  ros::WallDuration(4.5).sleep();
  const double stopped = arm.positions()[0];
  ros::WallDuration(0.5).sleep();
  EXPECT_NEAR(arm.positions()[0], stopped, 0.005) << "the arm runs on for longer than 5 s";
  arm.setTimeout(0.2);
  arm.disable();
}

TEST_F(TwinOverRos, AMalformedCommandIsReportedOncePerSecondAndDoesNotMoveTheArm) {
  RightArm arm(*node_);
  ASSERT_TRUE(arm.connectAndEnable()) << twin_->output();
  // Disabled by the test before, the arm was sinking: enabled, it is caught
  // where it was and comes to rest there first.
  ros::WallDuration(0.5).sleep();
  const std::array<double, 7> start = arm.positions();
  // Each would move every joint at 0.3 rad/s if it were followed.
  baxter_core_msgs::JointCommand unknown_mode, lengths, unknown_joint, not_finite, twice;
  unknown_mode.mode = 7;
  unknown_mode.names = arm.names;
  unknown_mode.command.assign(7, 0.3);
  lengths = unknown_mode;
  lengths.mode = baxter_core_msgs::JointCommand::VELOCITY_MODE;
  lengths.command.pop_back();
  unknown_joint = lengths;
  unknown_joint.command.assign(7, 0.3);
  unknown_joint.names[0] = "right_s9";
  not_finite = unknown_joint;
  not_finite.names = arm.names;
  not_finite.command[3] = std::nan("");
  twice = not_finite;
  twice.command[3] = 0.3;
  twice.names[6] = "right_s0";
  const std::vector<baxter_core_msgs::JointCommand> malformed{unknown_mode, lengths, unknown_joint,
                                                              not_finite, twice};
  for (int i = 0; i < 250; ++i) {  // 2.5 s at 100 Hz
    arm.command.publish(malformed[i % malformed.size()]);
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.3).sleep();
  const std::array<double, 7> end = arm.positions();
  for (size_t j = 0; j < 7; ++j) EXPECT_NEAR(end[j], start[j], 0.01) << arm.names[j];

  const std::string output = twin_->output();
  const std::string topic = "/robot/limb/right/joint_command ";
  for (const char* cause :
       {"unknown mode: mode 7", "names and commands of different lengths: 7 names, 6",
        "unknown joint: 'right_s9'", "value not finite: 'right_e1' nan", "joint named twice: 'right_s0'"}) {
    const size_t reports = occurrences(output, topic + std::string(cause));
    // 50 of each in 2.5 s: reported at 0, 1 and 2 s.
    EXPECT_GE(reports, 2u) << cause << "\n" << output;
    EXPECT_LE(reports, 4u) << cause << "\n" << output;
  }
  // A report after the first says how many were dropped since: about 20.
  long most = 0;
  for (size_t at = output.find(" times since the last report of it"); at != std::string::npos;
       at = output.find(" times since the last report of it", at + 1)) {
    const size_t open = output.rfind('(', at);
    if (open != std::string::npos) most = std::max(most, std::atol(output.c_str() + open + 1));
  }
  EXPECT_GE(most, 10) << output;
  EXPECT_LE(most, 30) << output;
  arm.disable();
}

// Baxter's camera services as baxter_interface's CameraController calls
// them: the left hand camera opens in another of Baxter's modes, and its
// pictures and camera_info follow (a centred window of the 1280x800 sensor:
// the K matrix stays, the principal point of P moves); a mode Baxter does
// not have is refused with EINVAL; closed, the camera is silent. Its
// camera_info's D is the served lens.
TEST_F(TwinOverRos, TheHandCameraOpensInBaxtersModesAndCloses) {
  Counter<sensor_msgs::Image> images;
  Counter<sensor_msgs::CameraInfo> infos;
  images.subscribe(*node_, "/cameras/left_hand_camera/image");
  infos.subscribe(*node_, "/cameras/left_hand_camera/camera_info");
  ASSERT_TRUE(ros::service::waitForService("/cameras/open", ros::Duration(5.0)));
  baxter_core_msgs::ListCameras list;
  ASSERT_TRUE(ros::service::call("/cameras/list", list));
  EXPECT_NE(std::find(list.response.cameras.begin(), list.response.cameras.end(), "left_hand_camera"),
            list.response.cameras.end());

  auto open = [](int width, int height) {
    baxter_core_msgs::OpenCamera call;
    call.request.name = "left_hand_camera";
    call.request.settings.width = width;
    call.request.settings.height = height;
    call.request.settings.fps = 20;
    EXPECT_TRUE(ros::service::call("/cameras/open", call));
    return call.response.err;
  };
  auto waitForSize = [&](unsigned width, unsigned height) {
    for (int i = 0; i < 300; ++i) {
      {
        std::lock_guard<std::mutex> a(images.mutex), b(infos.mutex);
        if (images.count > 0 && images.last.width == width && images.last.height == height &&
            infos.last.width == width && infos.last.height == height) {
          return true;
        }
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  };
  ASSERT_EQ(open(1280, 800), 0);
  ASSERT_TRUE(waitForSize(1280, 800));
  sensor_msgs::CameraInfo full, window;
  {
    std::lock_guard<std::mutex> lock(infos.mutex);
    full = infos.last;
  }
  EXPECT_EQ(full.roi.x_offset, 0u);
  // The lens as the served scenario states it (Baxter's factory calibration).
  const std::vector<double> lens{0.02909, -0.08375, -0.00109, 0.00255, 0.03253};
  EXPECT_EQ(full.distortion_model, "plumb_bob");
  EXPECT_EQ(full.D, lens);
  ASSERT_EQ(open(640, 400), 0);
  ASSERT_TRUE(waitForSize(640, 400));
  {
    std::lock_guard<std::mutex> lock(infos.mutex);
    window = infos.last;
  }
  EXPECT_EQ(window.roi.x_offset, 320u);
  EXPECT_EQ(window.roi.y_offset, 200u);
  EXPECT_NEAR(window.K[2], full.K[2], 1e-6);
  EXPECT_NEAR(window.P[2], full.P[2] - 320, 1e-6);
  EXPECT_NEAR(window.P[6], full.P[6] - 200, 1e-6);
  EXPECT_EQ(open(800, 600), EINVAL);

  baxter_core_msgs::CloseCamera close;
  close.request.name = "left_hand_camera";
  ASSERT_TRUE(ros::service::call("/cameras/close", close));
  EXPECT_EQ(close.response.err, 0);
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(images.rateOver(0.5), 0.0);
  ASSERT_EQ(open(640, 400), 0);
  EXPECT_GT(images.rateOver(0.5), 5.0);
}

// Disabled, Baxter's motors are unpowered: the arm sinks under gravity (and
// a command does not hold it); enabled again, it holds where it has sunk to.
TEST_F(TwinOverRos, ADisabledArmSinksAndHoldsWhereItIsWhenEnabledAgain) {
  RightArm arm(*node_);
  ASSERT_TRUE(arm.connectAndEnable()) << twin_->output();
  ros::WallDuration(0.3).sleep();
  const std::array<double, 7> enabled = arm.positions();
  arm.disable();
  ros::WallDuration(1.0).sleep();
  const std::array<double, 7> sunk = arm.positions();
  double moved = 0;
  for (int j = 0; j < 7; ++j) moved = std::max(moved, std::abs(sunk[j] - enabled[j]));
  EXPECT_GT(moved, 0.05) << "the disabled right arm moved only " << moved << " rad in 1 s";
  ASSERT_TRUE(arm.connectAndEnable());
  ros::WallDuration(0.5).sleep();
  const std::array<double, 7> held = arm.positions();
  ros::WallDuration(0.5).sleep();
  const std::array<double, 7> later = arm.positions();
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(later[j], held[j], 0.01) << "joint " << j;
  arm.disable();
}

// Baxter's three cameras: the two hand cameras open after boot and are the
// ones listed; a third does not open while two are (EBUSY), and opens once
// one is closed, in its own mode, its topic advertised only while open; the
// head camera with the SDK's FLIP and MIRROR; /cameras/reset returns to boot.
TEST_F(TwinOverRos, OpensAnyTwoOfBaxtersThreeCamerasInTheirOwnModes) {
  ASSERT_TRUE(ros::service::waitForService("/cameras/open", ros::Duration(5.0)));
  auto listed = [] {
    baxter_core_msgs::ListCameras list;
    EXPECT_TRUE(ros::service::call("/cameras/list", list));
    std::vector<std::string> names = list.response.cameras;
    std::sort(names.begin(), names.end());
    return names;
  };
  auto advertised = [](const std::string& topic) {
    ros::master::V_TopicInfo topics;
    EXPECT_TRUE(ros::master::getTopics(topics));
    return std::any_of(topics.begin(), topics.end(), [&](const auto& t) { return t.name == topic; });
  };
  auto open = [](const std::string& name, int width, int height, bool flip_and_mirror = false) {
    baxter_core_msgs::OpenCamera call;
    call.request.name = name;
    call.request.settings.width = width;
    call.request.settings.height = height;
    call.request.settings.fps = 10;
    if (flip_and_mirror) {
      baxter_core_msgs::CameraControl control;
      control.id = baxter_core_msgs::CameraControl::CAMERA_CONTROL_FLIP;
      control.value = 1;
      call.request.settings.controls.push_back(control);
      control.id = baxter_core_msgs::CameraControl::CAMERA_CONTROL_MIRROR;
      call.request.settings.controls.push_back(control);
    }
    EXPECT_TRUE(ros::service::call("/cameras/open", call));
    return call.response.err;
  };
  auto close = [](const std::string& name) {
    baxter_core_msgs::CloseCamera call;
    call.request.name = name;
    EXPECT_TRUE(ros::service::call("/cameras/close", call));
    return call.response.err;
  };
  // The picture a camera sends next, within 5 s.
  auto nextImage = [](const std::string& name, sensor_msgs::Image& image, sensor_msgs::CameraInfo& info) {
    Counter<sensor_msgs::Image> images;
    Counter<sensor_msgs::CameraInfo> infos;
    images.subscribe(*node_, "/cameras/" + name + "/image");
    infos.subscribe(*node_, "/cameras/" + name + "/camera_info");
    for (int i = 0; i < 500 && (images.count == 0 || infos.count == 0); ++i) ros::WallDuration(0.01).sleep();
    std::lock_guard<std::mutex> a(images.mutex), b(infos.mutex);
    image = images.last;
    info = infos.last;
    return images.count > 0 && infos.count > 0;
  };

  const std::vector<std::string> boot{"left_hand_camera", "right_hand_camera"};
  EXPECT_EQ(listed(), boot);
  EXPECT_TRUE(advertised("/cameras/right_hand_camera/image"));
  EXPECT_FALSE(advertised("/cameras/head_camera/image"));
  EXPECT_EQ(open("head_camera", 1280, 800), EBUSY);
  EXPECT_EQ(open("no_camera", 640, 400), ENODEV);

  EXPECT_EQ(close("right_hand_camera"), 0);
  EXPECT_EQ(close("right_hand_camera"), EINVAL);  // not open
  EXPECT_FALSE(advertised("/cameras/right_hand_camera/image"));
  EXPECT_EQ(listed(), std::vector<std::string>{"left_hand_camera"});
  ASSERT_EQ(open("head_camera", 1280, 800, true), 0);
  EXPECT_TRUE(advertised("/cameras/head_camera/image"));
  sensor_msgs::Image image;
  sensor_msgs::CameraInfo info;
  ASSERT_TRUE(nextImage("head_camera", image, info));
  EXPECT_EQ(image.width, 1280u);
  EXPECT_EQ(image.height, 800u);
  EXPECT_EQ(image.header.frame_id, "head_camera");
  EXPECT_NEAR(info.K[0], 410.0, 1e-9);  // the head camera's own intrinsics
  EXPECT_EQ(open("right_hand_camera", 640, 400), EBUSY);

  EXPECT_EQ(close("head_camera"), 0);
  ASSERT_EQ(open("right_hand_camera", 320, 200), 0);
  ASSERT_TRUE(nextImage("right_hand_camera", image, info));
  EXPECT_EQ(image.width, 320u);
  EXPECT_EQ(image.height, 200u);
  EXPECT_EQ(info.roi.x_offset, 480u);

  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::call("/cameras/reset", reset));
  EXPECT_EQ(listed(), boot);
  ASSERT_TRUE(nextImage("left_hand_camera", image, info));
  EXPECT_EQ(image.width, 640u);
}

TEST_F(TwinOverRos, ServesTheRestOfBaxterTheSdkConstructs) {
  Counter<baxter_core_msgs::EndEffectorState> left_gripper, right_gripper;
  Counter<baxter_core_msgs::EndEffectorProperties> properties;
  Counter<baxter_core_msgs::HeadState> head;
  Counter<baxter_core_msgs::NavigatorState> navigator;
  Counter<baxter_core_msgs::DigitalIOState> cuff;
  Counter<tf2_msgs::TFMessage> tf, tf_static;
  left_gripper.subscribe(*node_, "/robot/end_effector/left_gripper/state");
  right_gripper.subscribe(*node_, "/robot/end_effector/right_gripper/state");
  properties.subscribe(*node_, "/robot/end_effector/left_gripper/properties");
  head.subscribe(*node_, "/robot/head/head_state");
  navigator.subscribe(*node_, "/robot/navigators/torso_right_navigator/state");
  cuff.subscribe(*node_, "/robot/digital_io/right_lower_cuff/state");
  tf.subscribe(*node_, "/tf");
  tf_static.subscribe(*node_, "/tf_static");
  const auto deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while ((left_gripper.count == 0 || properties.count == 0 || head.count == 0 || navigator.count == 0 ||
          cuff.count == 0 || tf.count == 0 || tf_static.count == 0 || right_gripper.count == 0) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(tf_static.count, 0) << twin_->output();
  // The SDK's version check (the twin set it before it published).
  std::string version;
  EXPECT_TRUE(node_->getParam("/rethink/software_version", version));
  EXPECT_EQ(version, "1.2.0");
  EXPECT_NEAR(tf.rateOver(1.0), 100, 15);
  EXPECT_NEAR(head.rateOver(1.0), 100, 15);
  {
    std::lock_guard<std::mutex> lock(properties.mutex);
    EXPECT_EQ(properties.last.ui_type, baxter_core_msgs::EndEffectorProperties::ELECTRIC_GRIPPER);
  }
  {
    std::lock_guard<std::mutex> lock(right_gripper.mutex);
    EXPECT_EQ(right_gripper.last.gripping, baxter_core_msgs::EndEffectorState::STATE_TRUE) << "the pen";
    EXPECT_NEAR(right_gripper.last.position, 36.0, 1.0);
  }
  {
    std::lock_guard<std::mutex> lock(navigator.mutex);
    EXPECT_EQ(navigator.last.buttons.size(), 3u);
    for (bool pressed : navigator.last.buttons) EXPECT_FALSE(pressed);
  }
  {
    std::lock_guard<std::mutex> lock(cuff.mutex);
    EXPECT_EQ(cuff.last.state, baxter_core_msgs::DigitalIOState::UNPRESSED);
    EXPECT_TRUE(cuff.last.isInputOnly);
  }
  {
    // 14 arm joints and the head pan move; every other joint is static.
    std::lock_guard<std::mutex> lock(tf.mutex);
    EXPECT_EQ(tf.last.transforms.size(), 15u);
  }

  // The left gripper: uncalibrated, then calibrated, then closed on nothing.
  ros::Publisher command =
      node_->advertise<baxter_core_msgs::EndEffectorCommand>("/robot/end_effector/left_gripper/command", 10);
  auto gripper = [&left_gripper]() {
    std::lock_guard<std::mutex> lock(left_gripper.mutex);
    return left_gripper.last;
  };
  baxter_core_msgs::EndEffectorCommand go;
  go.command = go.CMD_GO;
  go.args = "{\"position\": 0.0}";
  go.sender = "ros_twin_test";
  go.sequence = 1;
  while (command.getNumSubscribers() == 0 && ros::WallTime::now() < deadline) ros::WallDuration(0.02).sleep();
  command.publish(go);
  ros::WallDuration(0.3).sleep();
  EXPECT_NEAR(gripper().position, 100.0, 0.1) << "an uncalibrated gripper does not move";
  baxter_core_msgs::EndEffectorCommand calibrate = go;
  calibrate.command = calibrate.CMD_CALIBRATE;
  calibrate.args = "";
  calibrate.sequence = 2;
  command.publish(calibrate);
  ros::WallDuration(2.3).sleep();
  EXPECT_EQ(gripper().calibrated, baxter_core_msgs::EndEffectorState::STATE_TRUE);
  go.sequence = 3;
  command.publish(go);
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(gripper().moving, baxter_core_msgs::EndEffectorState::STATE_TRUE) << "1 s for the full travel";
  ros::WallDuration(0.8).sleep();
  EXPECT_NEAR(gripper().position, 0.0, 0.1);
  EXPECT_EQ(gripper().missed, baxter_core_msgs::EndEffectorState::STATE_TRUE)
      << "nothing between the fingers";
  EXPECT_EQ(gripper().command_sequence, 3u);

  // The head pans at speed ratio x 1 rad/s and nods.
  ros::Publisher pan = node_->advertise<baxter_core_msgs::HeadPanCommand>("/robot/head/command_head_pan", 10);
  ros::Publisher nod = node_->advertise<std_msgs::Bool>("/robot/head/command_head_nod", 10);
  while ((pan.getNumSubscribers() == 0 || nod.getNumSubscribers() == 0) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.02).sleep();
  }
  float start_pan;
  {
    std::lock_guard<std::mutex> lock(head.mutex);
    start_pan = head.last.pan;
  }
  baxter_core_msgs::HeadPanCommand turn;
  turn.target = start_pan - 0.5f;
  turn.speed_ratio = 0.25f;
  turn.enable_pan_request = turn.REQUEST_PAN_VOID;
  pan.publish(turn);
  ros::WallDuration(1.0).sleep();
  {
    std::lock_guard<std::mutex> lock(head.mutex);
    EXPECT_NEAR(head.last.pan, start_pan - 0.25, 0.05) << "0.25 rad/s for 1 s";
    EXPECT_TRUE(head.last.isTurning);
  }
  std_msgs::Bool yes;
  yes.data = true;
  nod.publish(yes);
  ros::WallDuration(0.2).sleep();
  {
    std::lock_guard<std::mutex> lock(head.mutex);
    EXPECT_TRUE(head.last.isNodding);
  }

  // The IK service: a pose the arm reaches now, and one 2 m away.
  ros::ServiceClient ik = node_->serviceClient<baxter_core_msgs::SolvePositionIK>(
      "/ExternalTools/left/PositionKinematicsNode/IKService");
  ASSERT_TRUE(ik.waitForExistence(ros::Duration(5.0)));
  Counter<baxter_core_msgs::EndpointState> endpoint;
  endpoint.subscribe(*node_, "/robot/limb/left/endpoint_state");
  while (endpoint.count == 0 && ros::WallTime::now() < deadline) ros::WallDuration(0.02).sleep();
  baxter_core_msgs::SolvePositionIK solve;
  geometry_msgs::PoseStamped here;
  here.header.frame_id = "base";
  {
    std::lock_guard<std::mutex> lock(endpoint.mutex);
    here.pose = endpoint.last.pose;
  }
  geometry_msgs::PoseStamped far = here;
  far.pose.position.x = 2.0;
  solve.request.pose_stamp = {here, far};
  solve.request.seed_mode = solve.request.SEED_NS_MAP;  // from neutral, not from where the arm is
  ASSERT_TRUE(ik.call(solve));
  ASSERT_EQ(solve.response.isValid.size(), 2u);
  EXPECT_TRUE(solve.response.isValid[0]);
  EXPECT_EQ(solve.response.result_type[0], solve.request.SEED_NS_MAP);
  EXPECT_EQ(solve.response.joints[0].name.size(), 7u);
  EXPECT_FALSE(solve.response.isValid[1]);
  EXPECT_EQ(solve.response.result_type[1], solve.response.RESULT_INVALID);
}

}  // namespace
}  // namespace baxter
