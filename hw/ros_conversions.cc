#include "ros_conversions.h"

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace baxter {

std::string limbTopic(ArmSide side, const std::string& leaf) {
  return std::string("/robot/limb/") + sideName(side) + "/" + leaf;
}

const std::array<std::string, kArmJoints>& armJointNames(ArmSide side) {
  static const std::array<std::string, kArmJoints> left{"left_s0", "left_s1", "left_e0", "left_e1",
                                                        "left_w0", "left_w1", "left_w2"};
  static const std::array<std::string, kArmJoints> right{"right_s0", "right_s1", "right_e0", "right_e1",
                                                         "right_w0", "right_w1", "right_w2"};
  return side == ArmSide::kLeft ? left : right;
}

bool findArmJoints(const std::vector<std::string>& names, ArmSide side, std::array<int, kArmJoints>& index) {
  const auto& wanted = armJointNames(side);
  for (int j = 0; j < kArmJoints; ++j) {
    index[j] = -1;
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == wanted[j]) {
        index[j] = static_cast<int>(i);
        break;
      }
    }
    if (index[j] < 0) return false;
  }
  return true;
}

cv::Mat imageToBgr(const sensor_msgs::Image& message) {
  int type = -1, conversion = -1;
  if (message.encoding == "bgr8") {
    type = CV_8UC3;
  } else if (message.encoding == "rgb8") {
    type = CV_8UC3;
    conversion = cv::COLOR_RGB2BGR;
  } else if (message.encoding == "bgra8") {
    type = CV_8UC4;
    conversion = cv::COLOR_BGRA2BGR;
  } else if (message.encoding == "rgba8") {
    type = CV_8UC4;
    conversion = cv::COLOR_RGBA2BGR;
  } else if (message.encoding == "mono8") {
    type = CV_8UC1;
    conversion = cv::COLOR_GRAY2BGR;
  } else {
    return {};
  }
  const int channels = CV_MAT_CN(type);
  if (message.width == 0 || message.height == 0 || message.step < message.width * channels ||
      message.data.size() < static_cast<size_t>(message.step) * message.height) {
    return {};
  }
  const cv::Mat view(static_cast<int>(message.height), static_cast<int>(message.width), type,
                     const_cast<std::uint8_t*>(message.data.data()), message.step);
  cv::Mat bgr;
  if (conversion < 0) {
    bgr = view.clone();
  } else {
    cv::cvtColor(view, bgr, conversion);
  }
  return bgr;
}

void bgrToImage(const cv::Mat& image, sensor_msgs::Image& message) {
  message.height = static_cast<std::uint32_t>(image.rows);
  message.width = static_cast<std::uint32_t>(image.cols);
  message.encoding = "bgr8";
  message.is_bigendian = 0;
  message.step = static_cast<std::uint32_t>(image.cols * 3);
  message.data.resize(static_cast<size_t>(message.step) * image.rows);
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(message.data.data() + static_cast<size_t>(r) * message.step, image.ptr(r), message.step);
  }
}

namespace {
constexpr int kSensorWidth = 1280;
constexpr int kSensorHeight = 800;
}  // namespace

CameraIntrinsics intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info) {
  CameraIntrinsics c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.fx = info.K[0];
  c.fy = info.K[4];
  c.cx = info.K[2] - info.roi.x_offset;
  c.cy = info.K[5] - info.roi.y_offset;
  return c;
}

void cameraInfoFromIntrinsics(const CameraIntrinsics& c, sensor_msgs::CameraInfo& info) {
  info.width = static_cast<std::uint32_t>(c.width);
  info.height = static_cast<std::uint32_t>(c.height);
  const int x_offset = std::max(0, (kSensorWidth - c.width) / 2);
  const int y_offset = std::max(0, (kSensorHeight - c.height) / 2);
  info.roi.x_offset = static_cast<std::uint32_t>(x_offset);
  info.roi.y_offset = static_cast<std::uint32_t>(y_offset);
  info.roi.width = info.width;
  info.roi.height = info.height;
  info.roi.do_rectify = false;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {c.fx, 0, c.cx + x_offset, 0, c.fy, c.cy + y_offset, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0};
  info.binning_x = info.binning_y = 1;
}

Eigen::Isometry3d fromPose(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  if (q.norm() > 1e-9) out.linear() = q.normalized().toRotationMatrix();
  return out;
}

void toPose(const Eigen::Isometry3d& pose, geometry_msgs::Pose& message) {
  const Eigen::Quaterniond q(pose.linear());
  message.position.x = pose.translation().x();
  message.position.y = pose.translation().y();
  message.position.z = pose.translation().z();
  message.orientation.w = q.w();
  message.orientation.x = q.x();
  message.orientation.y = q.y();
  message.orientation.z = q.z();
}

void toTwist(const Eigen::Matrix<double, 6, 1>& t, geometry_msgs::Twist& m) {
  m.linear.x = t[0];
  m.linear.y = t[1];
  m.linear.z = t[2];
  m.angular.x = t[3];
  m.angular.y = t[4];
  m.angular.z = t[5];
}

void toWrench(const Eigen::Matrix<double, 6, 1>& w, geometry_msgs::Wrench& m) {
  m.force.x = w[0];
  m.force.y = w[1];
  m.force.z = w[2];
  m.torque.x = w[3];
  m.torque.y = w[4];
  m.torque.z = w[5];
}

Eigen::Matrix<double, 6, 1> fromWrench(const geometry_msgs::Wrench& m) {
  Eigen::Matrix<double, 6, 1> w;
  w << m.force.x, m.force.y, m.force.z, m.torque.x, m.torque.y, m.torque.z;
  return w;
}

}  // namespace baxter
