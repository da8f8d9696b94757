#include "report/calibration_report.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/text_file.h"
#include "report/drawing_report.h"
#include "session/drawing_run.h"

namespace baxter {

namespace fs = std::filesystem;

cv::Mat calibrationMarksPicture(const RigCalibrationRun& run, const RigCalibrationConfig& config) {
  const SessionResult& marks = run.marks_session;
  if (marks.drawn_front_view.empty()) return {};
  cv::Mat picture;
  cv::cvtColor(marks.drawn_front_view, picture, cv::COLOR_GRAY2BGR);
  const FrontView& view = marks.view;
  const double px_per_m = view.px_per_mm * 1000;
  const cv::Scalar blue(200, 80, 0), green(0, 170, 0), red(0, 0, 230);
  auto at = [&](const Eigen::Vector2d& p) {
    const cv::Point2d q = view.pixel(p);
    return cv::Point(cvRound(q.x * 16), cvRound(q.y * 16));
  };
  for (const CalibrationMark& mark : run.marks) {
    const cv::Point planned = at(mark.planned);
    const int arm = cvRound(3 * view.px_per_mm * 16);
    cv::line(picture, planned - cv::Point(arm, 0), planned + cv::Point(arm, 0), blue, 1, cv::LINE_AA, 4);
    cv::line(picture, planned - cv::Point(0, arm), planned + cv::Point(0, arm), blue, 1, cv::LINE_AA, 4);
    if (mark.found) {
      cv::circle(picture, at(mark.seen), cvRound(mark.radius * px_per_m * 16), green, 1, cv::LINE_AA, 4);
      cv::circle(picture, at(mark.seen), 2 * 16, green, cv::FILLED, cv::LINE_AA, 4);
    } else {
      const int r = cvRound(config.mark_search * px_per_m * 16);
      cv::rectangle(picture, planned - cv::Point(r, r), planned + cv::Point(r, r), red, 1, cv::LINE_AA, 4);
    }
  }
  char caption[200];
  std::snprintf(caption, sizeof caption, "%d of %zu marks found: mean offset %.2f/%.2f mm, turn %.2f deg",
                run.mark_fit.marks, run.marks.size(), run.mark_fit.offset.x() * 1000,
                run.mark_fit.offset.y() * 1000, run.mark_fit.turn * 180 / M_PI);
  cv::Mat out;
  cv::copyMakeBorder(picture, out, 24, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  cv::putText(out, caption, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  cv::putText(out, "blue: planned  green: found", cv::Point(out.cols - 230, 17), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  return out;
}

cv::Mat calibrationViewsPicture(const RigCalibrationRun& run) {
  std::vector<SheetSearchPlace> places;
  for (const HandEyeView& view : run.views) {
    SheetSearchPlace& place = places.emplace_back();
    place.move = view.move;
    place.reached = view.reached;
    place.found = view.found;
    place.outcome = view.outcome;
    place.seen = view.seen;
  }
  return sheetSearchPicture(places);
}

nlohmann::json calibrationFigures(const RigCalibrationRun& run, const SimulationTruth* truth) {
  nlohmann::json figures;
  figures["calibrated"] = run.calibrated;
  if (!run.failure.empty()) figures["failure"] = run.failure;
  figures["robot_time_s"] = run.time_s;
  addCalibrationMetrics(figures, run.calibration, run.before, truth);
  nlohmann::json views = nlohmann::json::array();
  for (const HandEyeView& view : run.views) {
    const Eigen::AngleAxisd turn(view.move.linear());
    nlohmann::json v = {
        {"reached", view.reached}, {"found", view.found}, {"turn_deg", turn.angle() * 180 / M_PI}};
    if (view.found) v["residual_px"] = view.seen.residual_px;
    if (!view.outcome.empty()) v["outcome"] = view.outcome;
    views.push_back(v);
  }
  figures["views_seen"] = views;
  nlohmann::json marks = nlohmann::json::array();
  for (const CalibrationMark& mark : run.marks) {
    nlohmann::json m = {{"planned_mm", {mark.planned.x() * 1000, mark.planned.y() * 1000}},
                        {"found", mark.found}};
    if (mark.found) {
      m["seen_mm"] = {mark.seen.x() * 1000, mark.seen.y() * 1000};
      m["diameter_mm"] = 2000 * mark.radius;
    }
    marks.push_back(m);
  }
  figures["marks_seen"] = marks;
  return figures;
}

std::vector<std::string> writeCalibrationFiles(const std::string& folder, const RigCalibrationRun& run,
                                               const RigCalibrationConfig& config,
                                               const nlohmann::json& figures) {
  std::vector<std::string> written;
  const fs::path dir(folder);
  if (run.calibrated) {
    saveRigCalibration((dir / "calibration.yaml").string(), run.calibration);
    written.push_back("calibration.yaml");
  }
  writeTextFileAtomically((dir / "calibration.json").string(), figures.dump(2) + "\n");
  written.push_back("calibration.json");
  auto picture = [&](const char* name, const cv::Mat& image) {
    if (image.empty()) return;
    const std::string path = (dir / name).string();
    if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the picture");
    written.push_back(name);
  };
  picture("calibration_marks.png", calibrationMarksPicture(run, config));
  picture("calibration_views.png", calibrationViewsPicture(run));
  return written;
}

}  // namespace baxter
