#include "session/rig_calibration.h"

#include <sstream>
#include <stdexcept>

#include "io/text_file.h"
#include "io/yaml_text.h"
#include "scenario/yaml_fields.h"
#include "session/sheet_estimate_choice.h"

namespace baxter {

namespace {

constexpr const char* kCameraLink = "left_hand_camera";
constexpr const char* kPenTipLink = "right_pen_tip";

}  // namespace

// The URDF's convention is the sheet estimate's: roll, pitch, yaw about the
// fixed x, y and z axes.
Eigen::Isometry3d RigCalibration::handCamera() const {
  return SheetEstimateChoice::pose(hand_camera_xyz_mm, hand_camera_rpy_deg);
}

void RigCalibration::setHandCamera(const Eigen::Isometry3d& eMc) {
  hand_camera_xyz_mm = eMc.translation() * 1000.0;
  auto wrap = [](double a) { return std::remainder(a, 2 * M_PI); };  // into [-pi, pi]
  const Eigen::Vector3d ypr = eMc.linear().eulerAngles(2, 1, 0);
  Eigen::Vector3d rpy(wrap(ypr.z()), wrap(ypr.y()), wrap(ypr.x()));
  // The same turn has two sets of angles; the one with the pitch within 90
  // degrees reads as one states a mount (the URDF's 0 0 -90, not 180 180 90).
  if (std::abs(rpy.y()) > M_PI / 2)
    rpy = Eigen::Vector3d(wrap(rpy.x() + M_PI), wrap(M_PI - rpy.y()), wrap(rpy.z() + M_PI));
  hand_camera_rpy_deg = rpy * 180.0 / M_PI;
}

std::vector<Eigen::Isometry3d> handEyeMoves(const RigCalibrationConfig& config,
                                            const Eigen::Vector3d& centre) {
  const double s = std::sqrt(0.5);
  const std::pair<Eigen::Vector3d, double> turns[] = {
      {Eigen::Vector3d::UnitX(), 1},  {Eigen::Vector3d::UnitX(), -1}, {Eigen::Vector3d::UnitY(), 1},
      {Eigen::Vector3d::UnitY(), -1}, {Eigen::Vector3d(s, s, 0), 1},  {Eigen::Vector3d(s, -s, 0), 1},
      {Eigen::Vector3d::UnitZ(), 2},  {Eigen::Vector3d::UnitZ(), -2}, {Eigen::Vector3d(s, s, 0), -1},
      {Eigen::Vector3d(s, -s, 0), -1}};
  std::vector<Eigen::Isometry3d> moves;
  for (int i = 0; i + 1 < config.views; ++i) {
    // Past the ten turns, the same again at half the angle.
    const auto& [axis, sign] = turns[i % 10];
    const double angle = sign * config.view_turn / (1 + i / 10);
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.translate(centre);
    move.rotate(Eigen::AngleAxisd(angle, axis));
    move.translate(-centre);
    moves.push_back(move);
  }
  return moves;
}

RobotModel calibratedModel(const RobotModel& model, const RigCalibration& calibration) {
  const std::string camera_joint = model.link(kCameraLink).parent_joint;
  const std::string pen_joint = model.link(kPenTipLink).parent_joint;
  Eigen::Isometry3d pen = model.joint(pen_joint).parent_to_joint;
  pen.translation() += pen.linear() * (calibration.pen_tip_offset_mm / 1000.0);
  return model.withFixedJointOrigin(camera_joint, calibration.handCamera())
      .withFixedJointOrigin(pen_joint, pen);
}

RigCalibration modelCalibration(const RobotModel& model) {
  RigCalibration calibration;
  calibration.setHandCamera(model.joint(model.link(kCameraLink).parent_joint).parent_to_joint);
  return calibration;
}

RigCalibration loadRigCalibration(const std::string& path) {
  const YAML::Node document = loadYamlFile(path, "calibration");
  if (!document.IsMap()) throw std::runtime_error(path + ": a calibration file is a YAML map");
  YamlSection root(document, path, "");
  RigCalibration calibration;
  calibration.serialize(root);
  root.finish();
  return calibration;
}

void saveRigCalibration(const std::string& path, const RigCalibration& calibration) {
  RigCalibration copy = calibration;
  YamlSection fields(YAML::Node(YAML::NodeType::Map), path, "");
  copy.serialize(fields);
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << fields.effective();
  std::ostringstream file;
  file << "# The rig as baxter-draw calibrate found it (run --calibration FILE loads it).\n"
       << "# hand_camera_*: the left hand camera in the left hand's frame (mm; roll, pitch,\n"
       << "# yaw in degrees, as the URDF's left_hand_camera joint). pen_tip_offset_mm: the\n"
       << "# pen's tip from the model's, in the pen's frame (z along the pen). measured: how\n"
       << "# well they were determined.\n"
       << out.c_str() << "\n";
  writeTextFileAtomically(path, file.str());
}

}  // namespace baxter
