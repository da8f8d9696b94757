// Calibrating the rig by drawing: the hand camera's mount from views of the
// sheet (eye in hand), the pen's tip from marks it draws; the parts alone,
// then in the twin with a mount and a pen off their model, judged by the
// twin's truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "model/model_files.h"
#include "mujoco_twin.h"
#include "scenario/scenario.h"
#include "session/calibration_run.h"
#include "session/drawing_run.h"
#include "twin_motion.h"
#include "vision/hand_eye.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = t;
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return p;
}

TEST(RigCalibration, EyeInHandRecoversTheMountFromViewsOfAFixedSheet) {
  const Eigen::Isometry3d eMc = pose({0.038, 0.012, 0.015}, {0.2, -0.3, 1}, -1.5);
  const Eigen::Isometry3d rMo = pose({0.62, -0.1, -0.2}, {1, 0, 0}, M_PI);
  std::mt19937_64 random(5);
  std::normal_distribution<double> turn(0, 0.15);
  std::vector<Eigen::Isometry3d> cMo, rMe;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Isometry3d hand =
        pose({0.6 + turn(random) * 0.1, -0.1, 0.2}, {turn(random), turn(random), 1}, 0.3 * turn(random)) *
        pose(Eigen::Vector3d::Zero(), {1, 0, 0}, M_PI + turn(random));
    rMe.push_back(hand);
    cMo.push_back((hand * eMc).inverse() * rMo);
  }
  const HandEyeSolution solution = solveEyeInHand(cMo, rMe);
  ASSERT_TRUE(solution.solved);
  EXPECT_LT((solution.eMc.translation() - eMc.translation()).norm(), 1e-6);
  EXPECT_LT(Eigen::AngleAxisd(solution.eMc.linear().transpose() * eMc.linear()).angle(), 1e-6);
  EXPECT_LT(solution.sheet_spread_mm, 1e-3);
  EXPECT_GT(solution.widest_turn_deg, 5.0);
  // Two views do not determine a mount.
  EXPECT_FALSE(solveEyeInHand({cMo[0], cMo[1]}, {rMe[0], rMe[1]}).solved);
}

TEST(RigCalibration, TheViewsTurnAboutTheSheetsCentre) {
  RigCalibrationConfig config;
  const Eigen::Vector3d centre(0.01, -0.02, 0.35);
  const std::vector<Eigen::Isometry3d> moves = handEyeMoves(config, centre);
  ASSERT_EQ(moves.size(), static_cast<size_t>(config.views - 1));
  for (const Eigen::Isometry3d& move : moves) {
    // The sheet's centre stays where the camera saw it.
    EXPECT_LT((move * centre - centre).norm(), 1e-12);
    EXPECT_GT(Eigen::AngleAxisd(move.linear()).angle(), config.view_turn * 0.99);
  }
}

TEST(RigCalibration, MarksAreFoundWhereTheirInkIsWithTheirMeanOffsetAndTurn) {
  const FrontView view;
  RigCalibrationConfig config;
  const std::vector<Eigen::Vector2d> places = calibrationMarkPlaces(config, Eigen::Vector2d(0.01, 0));
  ASSERT_EQ(places.size(), 5u);
  cv::Mat ink = cv::Mat::zeros(view.size(), CV_8UC1);
  const Eigen::Vector2d offset(0.0042, -0.0031);
  const double turn = 0.5 * M_PI / 180;
  const Eigen::Rotation2Dd rotation(turn);
  std::vector<Eigen::Vector2d> drawn;
  for (const Eigen::Vector2d& p : places) {
    const Eigen::Vector2d c = Eigen::Vector2d(0.01, 0) + rotation * (p - Eigen::Vector2d(0.01, 0)) + offset;
    drawn.push_back(c);
    const cv::Point2d px = view.pixel(c);
    cv::circle(ink, cv::Point(cvRound(px.x * 16), cvRound(px.y * 16)),
               cvRound(config.mark_diameter / 2 * 1000 * view.px_per_mm * 16), cv::Scalar(255), 2,
               cv::LINE_AA, 4);
  }
  cv::threshold(ink, ink, 100, 255, cv::THRESH_BINARY);
  // A stray line nearby is smaller than a mark and is not taken for it.
  cv::line(ink, view.pixel(places[0] + Eigen::Vector2d(0.012, 0)),
           view.pixel(places[0] + Eigen::Vector2d(0.016, 0)), cv::Scalar(255), 1);
  const std::vector<CalibrationMark> marks = findCalibrationMarks(ink, view, places, config);
  ASSERT_EQ(marks.size(), places.size());
  for (size_t i = 0; i < marks.size(); ++i) {
    ASSERT_TRUE(marks[i].found) << i;
    EXPECT_LT((marks[i].seen - drawn[i]).norm(), 2e-4) << i;
    EXPECT_NEAR(marks[i].radius, config.mark_diameter / 2, 5e-4) << i;
  }
  const MarkFit fit = fitCalibrationMarks(marks);
  EXPECT_EQ(fit.marks, 5);
  EXPECT_LT((fit.offset - offset).norm(), 2e-4);
  EXPECT_NEAR(fit.turn, turn, 0.1 * M_PI / 180);
  EXPECT_GT(fit.residual, 0.0);
  EXPECT_LT(fit.residual, 1.5e-3);

  // A mark farther than the search from its place, or none, is not found.
  RigCalibrationConfig narrow = config;
  narrow.mark_search = 0.002;
  EXPECT_FALSE(findCalibrationMarks(ink, view, places, narrow)[0].found);
  EXPECT_FALSE(findCalibrationMarks(cv::Mat::zeros(view.size(), CV_8UC1), view, places, config)[0].found);
}

TEST(RigCalibration, TheMarksGoAroundADrawingThatFollowsOnTheSameSheet) {
  RigCalibrationConfig config;
  const std::vector<Stroke> drawing = {{{{-0.05, -0.03}, {0.04, 0.02}}}};
  const SheetConfig sheet;
  const std::vector<Eigen::Vector2d> places = calibrationMarkPlacesAround(config, drawing, sheet);
  ASSERT_EQ(places.size(), 4u);
  EXPECT_TRUE(places[0].isApprox(Eigen::Vector2d(-0.05 - config.marks_margin, -0.03 - config.marks_margin)));
  EXPECT_TRUE(places[2].isApprox(Eigen::Vector2d(0.04 + config.marks_margin, 0.02 + config.marks_margin)));
  // A drawing that fills the zone has its marks kept inside it, clear of the dots.
  const std::vector<Stroke> wide = {{{{-0.18, -0.12}, {0.18, 0.12}}}};
  for (const Eigen::Vector2d& p : calibrationMarkPlacesAround(config, wide, sheet)) {
    EXPECT_NEAR(std::abs(p.x()), sheet.dot_spacing_x / 2 - 0.016, 1e-12);
    EXPECT_NEAR(std::abs(p.y()), sheet.dot_spacing_y / 2 - 0.016, 1e-12);
    EXPECT_FALSE(
        FrontView().blanked(p + Eigen::Vector2d(config.mark_diameter / 2, config.mark_diameter / 2)));
  }
  const std::vector<Stroke> circles = calibrationMarkStrokes(config, places);
  ASSERT_EQ(circles.size(), 4u);
  EXPECT_TRUE(isClosed(circles[0]));
  EXPECT_NEAR(strokeLength(circles[0]), M_PI * config.mark_diameter, 1e-4);
}

TEST(RigCalibration, AFileKeepsTheCalibrationAndABadOneIsRefusedByField) {
  const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  RigCalibration calibration = modelCalibration(model);
  const Eigen::Isometry3d nominal = calibration.handCamera();
  EXPECT_TRUE(nominal.isApprox(model.joint("left_hand_camera_joint").parent_to_joint, 1e-12));
  // As the URDF states it (0 0 -90), not as the same turn's other angles.
  EXPECT_LT((calibration.hand_camera_rpy_deg - Eigen::Vector3d(0, 0, -90)).norm(), 1e-9)
      << calibration.hand_camera_rpy_deg.transpose();
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(170, -95, 30), Eigen::Vector3d(-3, 89, -179)}) {
    RigCalibration turned;
    turned.hand_camera_rpy_deg = rpy;
    const Eigen::Isometry3d mount = turned.handCamera();
    turned.setHandCamera(mount);
    EXPECT_TRUE(turned.handCamera().isApprox(mount, 1e-9)) << rpy.transpose();
    EXPECT_LE(std::abs(turned.hand_camera_rpy_deg.y()), 90.0) << rpy.transpose();
  }
  calibration.setHandCamera(nominal * pose({0.004, -0.003, 0.006}, {0.3, -0.2, 0.9}, 0.03));
  calibration.pen_tip_offset_mm = Eigen::Vector3d(3.5, -2, 0);
  calibration.views = 9;
  calibration.marks = 5;
  calibration.marks_residual_mm = 0.31;
  const fs::path dir = fs::temp_directory_path() / ("rig_calibration_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "calibration.yaml").string();
  saveRigCalibration(file, calibration);
  const RigCalibration read = loadRigCalibration(file);
  EXPECT_TRUE(read.handCamera().isApprox(calibration.handCamera(), 1e-6));
  EXPECT_TRUE(read.pen_tip_offset_mm.isApprox(calibration.pen_tip_offset_mm));
  EXPECT_EQ(read.views, 9);
  EXPECT_DOUBLE_EQ(read.marks_residual_mm, 0.31);

  // The calibrated model's chains have the new mount and tip.
  const RobotModel calibrated = calibratedModel(model, read);
  JointVector q;
  q << 0.3, -0.5, 0.1, 1.2, -0.2, 0.8, 0.1;
  const Eigen::Isometry3d hand = model.armChain("base", "left_hand").tipPose(q);
  EXPECT_TRUE(
      calibrated.armChain("base", "left_hand_camera").tipPose(q).isApprox(hand * read.handCamera(), 1e-6));
  const Eigen::Isometry3d tip = model.armChain("base", "right_pen_tip").tipPose(q);
  EXPECT_TRUE(calibrated.armChain("base", "right_pen_tip")
                  .tipPose(q)
                  .translation()
                  .isApprox(tip * Eigen::Vector3d(0.0035, -0.002, 0), 1e-9));

  std::ofstream(file) << "hand_camera_xyz_mm: [1, 2]\n";
  try {
    loadRigCalibration(file);
    ADD_FAILURE() << "a mount of two numbers was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hand_camera_xyz_mm"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "pen_tip_offset_mm: [0, 0, 0]\nlens: 3\n";
  EXPECT_THROW(loadRigCalibration(file), std::runtime_error);
  fs::remove_all(dir);
}

Scenario defaultScenario() {
  return loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
}

// The mount off by 10 mm and 2 degrees and the pen's tip 5 mm off across
// the pen, in directions drawn from the scenario's seed.
Scenario perturbed(Scenario scenario) {
  std::mt19937_64 random(scenario.twin.seed * 31 + 7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d offset(unit(random), unit(random), unit(random));
  const Eigen::Vector3d turn(unit(random), unit(random), unit(random));
  Perturbations& p = scenario.twin.perturbations;
  p.camera_offset_mm = offset.normalized() * 10.0;
  p.camera_rotation_deg = turn.normalized() * 2.0;
  const double angle = M_PI * unit(random);
  p.pen_tip_offset_mm = Eigen::Vector3d(5 * std::cos(angle), 5 * std::sin(angle), 0);
  return scenario;
}

Eigen::Vector2d shiftOf(const DrawingRunResult& run) {
  const nlohmann::json& shift = run.metrics.at("truth_drawing_shift_mm");
  return Eigen::Vector2d(shift.at(0).get<double>(), shift.at(1).get<double>());
}

// calibrate's own marks (a rectangle about the drawing's centre) in the twin.
RigCalibrationRun calibrateInTwin(const Scenario& scenario, MujocoTwin& twin) {
  const Eigen::Vector2d centre =
      Eigen::Vector2d(scenario.input.centre_mm[0], scenario.input.centre_mm[1]) / 1000;
  return calibrateForScenario(scenario, test::twinSetup(twin, twin),
                              calibrationMarkPlaces(scenario.calibration, centre));
}

// The goal: a mount up to 10 mm and 2 degrees off and a pen tip 5 mm
// off leave the drawing within 1 mm of where the same drawing lands with
// neither (the controllers' own lag puts that 0.4 mm off the plan).
TEST(RigCalibration, AMountAndAPenTipOffTheirModelAreCalibratedAndTheDrawingLandsInPlace) {
  const Scenario nominal = defaultScenario();
  const Scenario scenario = perturbed(nominal);
  const Perturbations& p = scenario.twin.perturbations;
  std::ostringstream trace;
  trace.precision(2);
  trace << std::fixed << "camera " << p.camera_offset_mm.transpose() << " mm, "
        << p.camera_rotation_deg.transpose() << " deg; pen " << p.pen_tip_offset_mm.transpose() << " mm";
  SCOPED_TRACE(trace.str());
  RigCalibration calibration;
  {
    MujocoTwin twin(scenario.twin);
    const RigCalibrationRun run = calibrateInTwin(scenario, twin);
    ASSERT_TRUE(run.calibrated) << run.failure;
    calibration = run.calibration;
    nlohmann::json figures;
    addCalibrationMetrics(figures, calibration, run.before, &twin);
    // A turned view may lose a dot off the picture's edge: it is left out.
    EXPECT_GE(calibration.views, scenario.calibration.views - 3);
    EXPECT_EQ(calibration.views, std::count_if(run.views.begin(), run.views.end(),
                                               [](const HandEyeView& v) { return v.found; }));
    EXPECT_EQ(calibration.marks, 5);
    EXPECT_LT(calibration.marks_residual_mm, 1.0);
    EXPECT_LT(figures["calibration_camera_error_deg"].get<double>(), 0.5) << figures.dump(1);
    EXPECT_LT(figures["calibration_camera_error_mm"].get<double>(), 6.0) << figures.dump(1);
    // The marks take in what the mount's translation kept of its error, so
    // the tip is found within a millimetre rather than exactly.
    EXPECT_LT(figures["calibration_pen_tip_error_across_mm"].get<double>(), 1.5) << figures.dump(1);
  }
  const DrawingRunResult reference = test::drawInTwin(nominal);
  const DrawingRunResult uncalibrated = test::drawInTwin(scenario);
  MujocoTwin twin(scenario.twin);
  DrawingRunSetup setup = test::twinSetup(twin, twin);
  setup.calibration = &calibration;
  const DrawingRunResult calibrated = runDrawing(scenario, planScenario(scenario), setup);
  ASSERT_TRUE(calibrated.session.completed) << calibrated.session.stop_reason;
  EXPECT_GT((shiftOf(uncalibrated) - shiftOf(reference)).norm(), 5.0) << "the premise: the drawing lands off";
  EXPECT_LT((shiftOf(calibrated) - shiftOf(reference)).norm(), 1.0)
      << shiftOf(calibrated).transpose() << " against " << shiftOf(reference).transpose();
  EXPECT_LT(test::metric(calibrated, "truth_chamfer_mm"), test::metric(reference, "truth_chamfer_mm") + 0.3);
  EXPECT_GT(test::metric(calibrated, "truth_coverage"), 0.98);
  EXPECT_EQ(calibrated.metrics["calibration_applied"], true);
  EXPECT_EQ(reference.metrics["calibration_applied"], false);
}

// A camera 30 mm off along its axis: the initial pose does not show the
// four dots (a part of the hand covers the far half), so the views are
// turned about a place of the sheet search that shows them. What it cannot
// do yet is said plainly: the marks' picture sees only the near half, and
// the calibration fails naming the marks, not the views.
TEST(RigCalibration, ViewsTurnAboutAPlaceOfTheSheetSearchWhenTheInitialPoseDoesNotShowTheDots) {
  Scenario scenario = defaultScenario();
  scenario.twin.perturbations.camera_offset_mm = {0.0, 0.0, -30.0};
  MujocoTwin twin(scenario.twin);
  const RigCalibrationRun run = calibrateInTwin(scenario, twin);
  ASSERT_GE(run.views.size(), 2u);
  EXPECT_FALSE(run.views.front().found) << "the premise: the initial pose does not show the dots";
  EXPECT_TRUE(run.views[1].found);
  EXPECT_EQ(run.views[1].outcome, "the four dots seen from a place of the sheet search");
  EXPECT_GE(std::count_if(run.views.begin(), run.views.end(), [](const HandEyeView& v) { return v.found; }),
            4);
  nlohmann::json figures;
  addCalibrationMetrics(figures, run.calibration, run.before, &twin);
  EXPECT_LT(figures["calibration_camera_error_mm"].get<double>(),
            figures["calibration_camera_error_before_mm"].get<double>() - 10.0)
      << figures.dump(1);
  EXPECT_FALSE(run.calibrated);
  EXPECT_NE(run.failure.find("marks"), std::string::npos) << run.failure;
}

}  // namespace
}  // namespace baxter
