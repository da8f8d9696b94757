#include "backend/truth_snapshot.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "io/text_file.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTruthFile = "truth.json";
constexpr const char* kInkFile = "truth_ink.png";
constexpr int kFormat = 1;

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  return {{"position_m", {p.x(), p.y(), p.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// The reader's errors name the file and the field.
class Reader {
 public:
  Reader(std::string file, const nlohmann::json& root) : file_(std::move(file)), root_(root) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(file_ + ": " + field + ": " + what);
  }
  const nlohmann::json& field(const nlohmann::json& object, const std::string& name,
                              const std::string& path) const {
    if (!object.is_object() || !object.contains(name)) fail(path, "missing");
    return object[name];
  }
  double number(const nlohmann::json& j, const std::string& path) const {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(path, "not a finite number");
    return j.get<double>();
  }
  Eigen::VectorXd numbers(const nlohmann::json& j, size_t n, const std::string& path) const {
    if (!j.is_array() || j.size() != n) fail(path, "not a list of " + std::to_string(n) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    for (size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = number(j[i], path);
    return v;
  }
  Eigen::Isometry3d pose(const std::string& name) const {
    const nlohmann::json& j = field(root_, name, name);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = numbers(field(j, "position_m", name), 3, name + ".position_m");
    const Eigen::VectorXd q = numbers(field(j, "quaternion_wxyz", name), 4, name + ".quaternion_wxyz");
    if (std::abs(q.norm() - 1.0) > 1e-6) fail(name + ".quaternion_wxyz", "not a unit quaternion");
    pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    return pose;
  }
  const nlohmann::json& root() const { return root_; }

 private:
  std::string file_;
  const nlohmann::json& root_;
};

}  // namespace

cv::Point2d TruthSnapshot::inkPixel(const Eigen::Vector2d& sheet_point) const {
  return {origin_px_.x + sheet_point.x() * px_per_m_, origin_px_.y + sheet_point.y() * px_per_m_};
}

void saveTruthSnapshot(const std::string& folder, const SimulationTruth& truth, double time) {
  const double px_per_m = truth.inkPixelsPerMetre();
  const cv::Point2d origin = truth.inkPixel(Eigen::Vector2d::Zero());
  const cv::Point2d corner = truth.inkPixel(Eigen::Vector2d(0.1, 0.1));
  if (std::abs(corner.x - origin.x - 0.1 * px_per_m) > 1e-6 ||
      std::abs(corner.y - origin.y - 0.1 * px_per_m) > 1e-6) {
    throw std::logic_error("saveTruthSnapshot: the ink image is not the sheet scaled and shifted");
  }
  const cv::Mat& ink = truth.inkImage();
  if (ink.type() != CV_8UC1) throw std::logic_error("saveTruthSnapshot: the ink image is not 8-bit grey");
  const fs::path dir(folder);
  const std::string ink_path = (dir / kInkFile).string();
  if (!cv::imwrite(ink_path, ink)) throw std::runtime_error(ink_path + ": cannot write the true ink");
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactInterval& c : truth.contactTimeline())
    contacts.push_back({c.start_time, c.end_time, c.max_force});
  const Eigen::Vector3d tip = truth.truePenTipOffset();
  const Eigen::Vector3d in_sheet = truth.truePenTipInSheet();
  const nlohmann::json j = {{"format", kFormat},
                            {"time_s", time},
                            {"sheet_pose", poseJson(truth.trueSheetPose())},
                            {"hand_camera_mount", poseJson(truth.trueHandCameraMount())},
                            {"pen_tip_offset_m", {tip.x(), tip.y(), tip.z()}},
                            {"pen_tip_in_sheet_m", {in_sheet.x(), in_sheet.y(), in_sheet.z()}},
                            {"pen_force_n", truth.truePenForce()},
                            {"ink",
                             {{"file", kInkFile},
                              {"px_per_m", px_per_m},
                              {"origin_px", {origin.x, origin.y}},
                              {"size_px", {ink.cols, ink.rows}}}},
                            {"contacts", contacts}};
  writeTextFileAtomically((dir / kTruthFile).string(), j.dump(1) + "\n");
}

TruthSnapshot TruthSnapshot::load(const std::string& folder) {
  const fs::path dir(folder);
  if (!fs::is_directory(dir)) throw std::runtime_error(folder + ": not a folder of the twin's truth");
  const std::string file = (dir / kTruthFile).string();
  const std::string text = readTextFile(file, "the twin's truth");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": not JSON: " + e.what());
  }
  const Reader r(file, root);
  if (!root.is_object()) r.fail("(top)", "not an object");
  if (r.number(r.field(root, "format", "format"), "format") != kFormat)
    r.fail("format", "not " + std::to_string(kFormat));
  TruthSnapshot s;
  s.time_ = r.number(r.field(root, "time_s", "time_s"), "time_s");
  s.sheet_pose_ = r.pose("sheet_pose");
  s.camera_mount_ = r.pose("hand_camera_mount");
  s.pen_tip_offset_ = r.numbers(r.field(root, "pen_tip_offset_m", "pen_tip_offset_m"), 3, "pen_tip_offset_m");
  s.pen_tip_in_sheet_ =
      r.numbers(r.field(root, "pen_tip_in_sheet_m", "pen_tip_in_sheet_m"), 3, "pen_tip_in_sheet_m");
  s.pen_force_ = r.number(r.field(root, "pen_force_n", "pen_force_n"), "pen_force_n");
  const nlohmann::json& ink = r.field(root, "ink", "ink");
  s.px_per_m_ = r.number(r.field(ink, "px_per_m", "ink"), "ink.px_per_m");
  if (s.px_per_m_ <= 0) r.fail("ink.px_per_m", "not positive");
  const Eigen::VectorXd origin = r.numbers(r.field(ink, "origin_px", "ink"), 2, "ink.origin_px");
  s.origin_px_ = {origin[0], origin[1]};
  const Eigen::VectorXd size = r.numbers(r.field(ink, "size_px", "ink"), 2, "ink.size_px");
  const nlohmann::json& name = r.field(ink, "file", "ink");
  if (!name.is_string() || fs::path(name.get<std::string>()).filename() != name.get<std::string>())
    r.fail("ink.file", "not a file name in the folder");
  const std::string ink_path = (dir / name.get<std::string>()).string();
  requireRegularFile(ink_path, "the twin's true ink", 256u << 20);
  s.ink_ = cv::imread(ink_path, cv::IMREAD_GRAYSCALE);
  if (s.ink_.empty()) throw std::runtime_error(ink_path + ": not a picture");
  if (s.ink_.cols != size[0] || s.ink_.rows != size[1])
    r.fail("ink.size_px", "the picture " + ink_path + " is " + std::to_string(s.ink_.cols) + " x " +
                              std::to_string(s.ink_.rows));
  const nlohmann::json& contacts = r.field(root, "contacts", "contacts");
  if (!contacts.is_array()) r.fail("contacts", "not a list");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::VectorXd c = r.numbers(contacts[i], 3, "contacts[" + std::to_string(i) + "]");
    s.contacts_.push_back({c[0], c[1], c[2]});
  }
  return s;
}

}  // namespace baxter
