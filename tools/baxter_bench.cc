// baxter-bench: measures the twin's speed and the stroke planner's, and
// prints the figures.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>
#include <filesystem>
#include "backends.h"
#include "draw_run.h"
#include "io/child_process.h"
#include "model/model_files.h"
#include "mujoco_model.h"
#include "mujoco_twin.h"
#include "pen_friction.h"
#include "planning/stroke_extraction.h"
#include "render_bench.h"
#include "scenario/scenario.h"
#include "start_bench.h"
#include "sweep_bench.h"
#include "twin_scene.h"
#include "vision/dot_tracker.h"
#include "vision/pose_solver.h"
#include "vision/sheet_pose.h"

namespace {

using Clock = std::chrono::steady_clock;
using baxter::secondsSince;  // the commands' own (draw_run.h)

// Processor seconds of this process (every thread) and of the children it
// has waited for (gnuplot).
double cpuSeconds() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(self.ru_utime) + seconds(self.ru_stime) + seconds(children.ru_utime) +
         seconds(children.ru_stime);
}

// Real-time factor of stepping the full series elastic model, the arms held
// by constant motor torques equal to their gravity torques at the start.
double measureStepRealTimeFactorOnce(baxter::TwinScene& scene, double simulated_seconds) {
  mjModel* m = scene.model();
  mjData* d = scene.data();
  scene.resetToPose("drawing_ready");
  for (const std::string side : {"left", "right"}) {
    const baxter::ArmChain chain = scene.robot().armChain("base", side + "_hand");
    const baxter::JointVector gravity = chain.gravityTorques(scene.armPositions(side));
    const auto actuators = scene.actuatorIds(side);
    for (int i = 0; i < baxter::kArmJoints; ++i) d->ctrl[actuators[i]] = gravity[i];
  }
  const int steps = static_cast<int>(simulated_seconds / m->opt.timestep);
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) mj_step(m, d);
  return steps * m->opt.timestep / secondsSince(start);
}

// The median of several runs: a shared machine's noise is mostly one-sided.
double measureStepRealTimeFactor(baxter::TwinScene& scene, double simulated_seconds) {
  std::vector<double> runs;
  for (int i = 0; i < 5; ++i) runs.push_back(measureStepRealTimeFactorOnce(scene, simulated_seconds / 5));
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

// One logged control tick, as a drawing session keeps it.
struct TickRecord {
  double time;
  baxter::JointVector position, velocity, effort, command;
  Eigen::Vector3d pen_tip;
  Eigen::Matrix<double, 6, 1> wrench;
};

// Joint targets at 500 Hz that bring the pen down onto the sheet and draw a
// circle of 10 cm diameter at 5 cm/s, 1 mm below the paper surface.
std::vector<baxter::JointVector> circleDrawingMotion(const baxter::MujocoTwin& twin) {
  using namespace baxter;
  const ArmChain chain = twin.scene().robot().armChain("base", "right_pen_tip");
  const double period = twin.controlPeriod();
  const double radius = 0.05, speed = 0.05;
  JointVector q = twin.scene().poses().get("drawing_ready").right;
  std::vector<JointVector> motion;
  auto target = [&](double x, double y, double height) {
    PoseTarget t;
    t.pose = twin.trueSheetPose() * Eigen::Translation3d(x, y, -height);
    t.free_rotation_about_z = true;
    q = solvePose(chain, t, q).q;
    return q;
  };
  const JointVector start = q;
  const JointVector above = target(-radius, 0, 0.03);
  for (int t = 1; t <= 1000; ++t) {  // 2 s to above the circle's start
    const double u = t / 1000.0, s = u * u * u * (10 - 15 * u + 6 * u * u);
    motion.push_back(start + (above - start) * s);
  }
  for (int t = 1; t <= 500; ++t) motion.push_back(target(-radius, 0, 0.03 - 0.031 * t / 500.0));
  const int ticks = static_cast<int>(2 * M_PI * radius / speed / period);
  for (int t = 0; t < ticks; ++t) {
    const double a = 2 * M_PI * t / ticks;
    motion.push_back(target(-radius * std::cos(a), -radius * std::sin(a), -0.001));
  }
  return motion;
}

struct TwinFigures {
  double real_time_factor;
  double overhead;
  double simulated_seconds;
  double ink_fraction;
};

// The twin following the drawing motion with control at 500 Hz and a log
// of every tick, then the same physics replayed with raw mj_step from the
// recorded motor torques: the difference is the twin's own cost.
TwinFigures measureTwin() {
  using namespace baxter;
  MujocoTwin twin{TwinConfig{}};
  const std::vector<JointVector> motion = circleDrawingMotion(twin);
  mjModel* m = twin.scene().model();
  mjData* d = twin.scene().data();
  const std::vector<mjtNum> initial_qpos(d->qpos, d->qpos + m->nq), initial_qvel(d->qvel, d->qvel + m->nv);
  const double initial_time = d->time;
  std::vector<TickRecord> log(motion.size());
  std::vector<double> torques;
  torques.reserve(motion.size() * 3 * m->nu);
  twin.recordMotorTorques(&torques);
  RobotState state;
  twin.read(state);
  const JointVector left_hold = state.left.position;
  twin.setPositionSpeedRatio(ArmSide::kRight, 1.0);
  const auto start = Clock::now();
  for (size_t t = 0; t < motion.size(); ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kPosition, motion[t]});
    twin.write(ArmSide::kLeft, {CommandMode::kPosition, left_hold});
    twin.waitForNextTick();
    twin.read(state);
    log[t] = {state.time,
              state.right.position,
              state.right.velocity,
              state.right.effort,
              motion[t],
              state.endpoint.pose.translation(),
              state.endpoint.wrench};
  }
  const double twin_seconds = secondsSince(start);
  twin.recordMotorTorques(nullptr);
  const double simulated = d->time - initial_time;
  const double ink = cv::countNonZero(twin.inkImage()) / static_cast<double>(twin.inkImage().total());

  mj_resetData(m, d);
  std::copy(initial_qpos.begin(), initial_qpos.end(), d->qpos);
  std::copy(initial_qvel.begin(), initial_qvel.end(), d->qvel);
  const size_t steps = torques.size() / m->nu;
  // The same physics: the pen's friction is part of it.
  PenFriction friction(m, mujocoId(m, mjOBJ_GEOM, "right_pen_tip_contact"),
                       TwinConfig{}.perturbations.pen_friction);
  const auto raw_start = Clock::now();
  for (size_t i = 0; i < steps; ++i) {
    std::copy(torques.begin() + i * m->nu, torques.begin() + (i + 1) * m->nu, d->ctrl);
    friction.step(m, d);
  }
  const double raw_seconds = secondsSince(raw_start);
  return {simulated / twin_seconds, twin_seconds / raw_seconds - 1.0, simulated, ink};
}

// A whole drawing session as `baxter-draw run` makes it, in this process:
// from loading the scenario to the last byte of its results (plots and
// report included), and the same drawing's physics replayed raw.
struct SessionFigures {
  double sim_seconds = 0;
  double wall_seconds = 0, cpu_seconds = 0;  // the session
  double physics_wall_seconds = 0, physics_cpu_seconds = 0;
  double contact_fraction = 0;                    // of the replayed physics steps, with the pen on the paper
  double solver_iterations = 0, constraints = 0;  // per replayed step, mean
  double controller_update_us = 0;
  nlohmann::json breakdown;
};

// mj_step over the recorded motor torques of a drawing, from the state the
// twin of the same scenario starts in, with the pen's friction as the twin
// steps it: the physics of the drawing and nothing else.
void replayDrawingPhysics(const baxter::Scenario& scenario, const std::vector<double>& torques,
                          SessionFigures& figures) {
  using namespace baxter;
  MujocoTwin twin{scenario.twin};
  // The renderer the twin makes in the background is done before the clock
  // starts (a picture waits for it; it reads the state and changes nothing).
  twin.scene().renderLeftHandCamera();
  mjModel* m = twin.scene().model();
  mjData* d = twin.scene().data();
  const int pen = mujocoId(m, mjOBJ_GEOM, "right_pen_tip_contact");
  const bool friction_outside = !scenario.twin.pen_contact.solver_friction;
  PenFriction friction(m, pen, scenario.twin.perturbations.pen_friction);
  const size_t steps = torques.size() / static_cast<size_t>(m->nu);
  size_t touching = 0, iterations = 0, constraints = 0;
  const double cpu_start = cpuSeconds();
  const auto start = Clock::now();
  for (size_t i = 0; i < steps; ++i) {
    std::copy(torques.begin() + static_cast<long>(i * m->nu),
              torques.begin() + static_cast<long>((i + 1) * m->nu), d->ctrl);
    if (friction_outside)
      friction.step(m, d);
    else
      mj_step(m, d);
    iterations += static_cast<size_t>(d->solver_iter);
    constraints += static_cast<size_t>(d->nefc);
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].geom1 == pen || d->contact[c].geom2 == pen) {
        ++touching;
        break;
      }
    }
  }
  figures.physics_wall_seconds = secondsSince(start);
  figures.physics_cpu_seconds = cpuSeconds() - cpu_start;
  figures.contact_fraction = steps ? static_cast<double>(touching) / steps : 0.0;
  figures.solver_iterations = steps ? static_cast<double>(iterations) / steps : 0.0;
  figures.constraints = steps ? static_cast<double>(constraints) / steps : 0.0;
}

SessionFigures measureSession(const std::string& scenario_path) {
  baxter::RunOptions run;
  run.scenario_path = scenario_path;
  run.out_dir = "/tmp/baxter-bench-session-" + std::to_string(getpid());
  run.quiet = true;
  std::vector<double> torques;
  torques.reserve(60'000 * 3 * 19);  // a minute of robot time at 1 kHz, no growth while timed
  run.motor_torques = &torques;
  SessionFigures figures;
  const double cpu_start = cpuSeconds();
  const auto start = Clock::now();
  const baxter::RunOutcome outcome = baxter::runScenario(run);
  figures.wall_seconds = secondsSince(start);
  figures.cpu_seconds = cpuSeconds() - cpu_start;
  std::filesystem::remove_all(run.out_dir);
  if (!outcome.metrics.value("passed", false))
    throw std::runtime_error(scenario_path + ": the bench drawing did not pass (" +
                             outcome.metrics.value("failure", std::string("?")) + ")");
  figures.sim_seconds = outcome.metrics.value("sim_time_s", 0.0);
  figures.controller_update_us = outcome.metrics.value("controller_update_us", 0.0);
  figures.breakdown = outcome.metrics.value("wall_time_breakdown_s", nlohmann::json::object());
  figures.breakdown.erase("start");  // this process's, not the session's
  replayDrawingPhysics(baxter::loadScenario(scenario_path), torques, figures);
  return figures;
}

// The thesis's matrix as the README runs it: the rectangle and the circle,
// fast and slow, velocity and torque control, three runs each (24 drawings)
// with two at a time, by the program itself (baxter-draw compare).
double measureCompare24(const std::string& scenarios) {
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe");
  const std::string out = "/tmp/baxter-bench-compare-" + std::to_string(getpid());
  baxter::ChildSpec compare;
  compare.argv = {(self.parent_path() / "baxter-draw").string(), "compare"};
  for (const char* shape : {"rectangle", "circle"})
    for (const char* speed : {"fast", "slow"})
      for (const char* controller : {"velocity", "torque"})
        compare.argv.push_back(scenarios + "/thesis/" + shape + "_" + speed + "_" + controller + ".yaml");
  for (const char* word : {"--runs", "3", "--jobs", "2", "--out"}) compare.argv.push_back(word);
  compare.argv.push_back(out);
  compare.stdout_path = "/dev/null";
  compare.stderr_path = out + ".log";
  const auto start = Clock::now();
  const baxter::ChildExit exit = baxter::runChild(compare);
  const double wall = secondsSince(start);
  // 0 every run passed, 2 a drawing missed its bounds (a fast drawing may):
  // either way all 24 were drawn.
  if (!exit.started || exit.signal != 0 || (exit.exit_code != 0 && exit.exit_code != 2))
    throw std::runtime_error("baxter-draw compare failed (" + exit.describe() + ", see " + out + ".log)");
  std::filesystem::remove_all(out);
  std::filesystem::remove(out + ".log");
  return wall;
}

// A 640 x 480 line drawing, 3 px lines: a house with a door and a window,
// a sun with rays, a tree, the ground, a wave and two crossing ellipses.
cv::Mat benchmarkLineDrawing() {
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(255));
  const cv::Scalar ink(0);
  const int t = 3;
  cv::rectangle(image, {100, 200}, {300, 410}, ink, t);
  cv::polylines(image, std::vector<cv::Point>{{90, 205}, {200, 110}, {310, 205}}, false, ink, t);
  cv::rectangle(image, {180, 320}, {230, 410}, ink, t);
  cv::rectangle(image, {125, 240}, {165, 280}, ink, t);
  cv::line(image, {145, 240}, {145, 280}, ink, t);
  cv::line(image, {125, 260}, {165, 260}, ink, t);
  cv::circle(image, {500, 100}, 45, ink, t);
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4;
    cv::line(image, {500 + static_cast<int>(60 * std::cos(a)), 100 + static_cast<int>(60 * std::sin(a))},
             {500 + static_cast<int>(85 * std::cos(a)), 100 + static_cast<int>(85 * std::sin(a))}, ink, t);
  }
  cv::line(image, {430, 410}, {430, 320}, ink, t);
  cv::line(image, {460, 410}, {460, 320}, ink, t);
  cv::circle(image, {445, 270}, 55, ink, t);
  cv::line(image, {20, 410}, {620, 410}, ink, t);
  std::vector<cv::Point> wave;
  for (int x = 20; x <= 620; x += 4)
    wave.emplace_back(x, 450 + static_cast<int>(std::lround(12 * std::sin(x / 25.0))));
  cv::polylines(image, wave, false, ink, t);
  cv::ellipse(image, {330, 80}, {40, 25}, 0, 0, 360, ink, t);
  cv::ellipse(image, {370, 80}, {40, 25}, 0, 0, 360, ink, t);
  return image;
}

// Raster strokes of the benchmark drawing: the whole extraction and its
// stages, each the median of several runs.
nlohmann::json measureStrokeExtraction(int runs) {
  const cv::Mat image = benchmarkLineDrawing();
  std::vector<double> total, threshold, thinning, tracing;
  size_t strokes = 0;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    const baxter::RasterStrokes raster = baxter::extractStrokes(image, {}, "benchmark drawing");
    total.push_back(secondsSince(start) * 1000.0);
    threshold.push_back(raster.threshold_ms);
    thinning.push_back(raster.thinning_ms);
    tracing.push_back(raster.tracing_ms);
    strokes = raster.strokes_px.size();
  }
  auto median = [](std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  };
  return {{"stroke_extraction_ms", median(total)},
          {"stroke_threshold_ms", median(threshold)},
          {"stroke_thinning_ms", median(thinning)},
          {"stroke_tracing_ms", median(tracing)},
          {"stroke_count", strokes}};
}

// Tracking and pose on one 640x400 frame, the dots already found.
double measureVisionFrameMilliseconds(baxter::MujocoTwin& twin, int repetitions) {
  baxter::CameraFrame frame;
  twin.grabLeftHandImage(frame);
  baxter::DotTracker tracker;
  baxter::SheetPoseEstimator estimator(twin.config().scene.sheet.dotCenters());
  if (tracker.process(frame.image) != 4) throw std::runtime_error("the bench picture shows no four dots");
  estimator.estimate(tracker.dots(), frame.intrinsics);
  const auto start = Clock::now();
  for (int i = 0; i < repetitions; ++i) {
    tracker.process(frame.image);
    estimator.estimate(tracker.dots(), frame.intrinsics);
  }
  return secondsSince(start) * 1000.0 / repetitions;
}

// The whole sheet estimation without rendering: the whole-picture search on
// a first frame and the refinement over four more.
double measureSheetEstimateMilliseconds(baxter::MujocoTwin& twin) {
  std::vector<baxter::CameraFrame> frames(5);
  for (baxter::CameraFrame& frame : frames) twin.grabLeftHandImage(frame);
  baxter::RobotState state;
  twin.read(state);
  const baxter::ArmChain camera = twin.scene().robot().armChain("base", "left_hand_camera");
  const auto start = Clock::now();
  baxter::DotTracker tracker;
  baxter::SheetPoseEstimator estimator(twin.config().scene.sheet.dotCenters());
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();
  for (const baxter::CameraFrame& frame : frames) {
    if (tracker.process(frame.image) != 4) continue;
    rMo = camera.tipPose(state.left.position) * estimator.estimate(tracker.dots(), frame.intrinsics).cMo;
  }
  (void)rMo;
  return secondsSince(start) * 1000.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"baxter-bench: measured figures of the twin"};
  bool json = false;
  double seconds = 20.0;
  int frames = 30;
  app.add_flag("--json", json, "print one JSON object");
  // CLI::Range lets NaN through (no comparison with it is true).
  const CLI::Validator finite(
      [](std::string& text) {
        double value = 0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
                   ? std::string()
                   : "'" + text + "' is not a finite number";
      },
      "FINITE");
  app.add_option("--sim-seconds", seconds, "simulated time for the stepping figure")
      ->check(finite & CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--frames", frames, "pictures for frame_ms and frame_after_ink_ms")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  bool sweep = false;
  int sweep_runs = 20;
  app.add_flag("--sweep", sweep,
               "only the sweep figures: a local sweep of the default smiley against single runs, collecting "
               "10,000 result files, and with SLURM_CONF set a Slurm task's overhead");
  app.add_option("--sweep-runs", sweep_runs, "runs of the local sweep")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  bool with_compare = true;
  app.add_flag("!--no-compare", with_compare, "leave out compare_24_wall_s (about a minute)");
  bool ros_echo = false;
  app.add_flag("--ros-echo", ros_echo, "(internal) the echo node of the ROS round trip")->group("");
  // Every refusal of the command line exits 1; --help 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if (ros_echo) return baxter::runBackendEcho();
  try {
    if (sweep) {
      const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe");
      const nlohmann::json figures = baxter::measureSweeps(
          (self.parent_path() / "baxter-draw").string(), baxter::modelsDirectory() + "/../scenarios",
          sweep_runs, "/tmp/baxter-bench-sweep-" + std::to_string(getpid()));
      if (json) {
        std::cout << figures.dump() << "\n";
      } else {
        for (const auto& [key, value] : figures.items()) std::cout << key << ": " << value << "\n";
      }
      return 0;
    }
    nlohmann::json figures = measureStrokeExtraction(7);
    {
      const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe");
      figures["process_start_ms"] =
          baxter::measureProcessStartMilliseconds((self.parent_path() / "baxter-draw").string(), 20);
    }
    const std::string scenarios = baxter::modelsDirectory() + "/../scenarios";
    {
      // The default drawing, whole, in this process; the median of three by
      // session_rtf, its figures all from that one run.
      std::vector<SessionFigures> runs;
      for (int i = 0; i < 3; ++i) runs.push_back(measureSession(scenarios + "/default.yaml"));
      std::sort(runs.begin(), runs.end(), [](const SessionFigures& a, const SessionFigures& b) {
        return a.sim_seconds / a.wall_seconds < b.sim_seconds / b.wall_seconds;
      });
      const SessionFigures& f = runs[1];
      figures["session_rtf"] = f.sim_seconds / f.wall_seconds;
      figures["session_wall_s"] = f.wall_seconds;
      figures["session_cpu_s"] = f.cpu_seconds;
      figures["session_sim_seconds"] = f.sim_seconds;
      figures["session_wall_breakdown_s"] = f.breakdown;
      figures["drawing_physics_rtf"] = f.sim_seconds / f.physics_wall_seconds;
      figures["drawing_physics_cpu_s"] = f.physics_cpu_seconds;
      figures["drawing_contact_fraction"] = f.contact_fraction;
      figures["drawing_solver_iterations"] = f.solver_iterations;
      figures["drawing_constraints"] = f.constraints;
      figures["session_overhead"] = f.cpu_seconds / f.physics_cpu_seconds - 1.0;
    }
    // The slowest controller, inside a whole session.
    figures["controller_update_us"] =
        measureSession(scenarios + "/thesis/smiley_impedance.yaml").controller_update_us;
    baxter::TwinScene scene;
    figures["mujoco_version"] = baxter::mujocoVersion();
    figures["timestep_s"] = scene.model()->opt.timestep;
    figures["mj_step_rtf"] = measureStepRealTimeFactor(scene, seconds);
    {
      const baxter::RenderFigures render = baxter::measureRenderFigures(frames);
      figures["first_frame_ms"] = render.first_frame_ms;
      figures["frame_after_ink_ms"] = render.frame_after_ink_ms;
      figures["frame_ms"] = render.frame_ms;
    }
    // The robot backend alone (the median of three runs).
    std::vector<TwinFigures> runs;
    for (int i = 0; i < 3; ++i) runs.push_back(measureTwin());
    std::sort(runs.begin(), runs.end(), [](const TwinFigures& a, const TwinFigures& b) {
      return a.real_time_factor < b.real_time_factor;
    });
    figures["backend_rtf"] = runs[1].real_time_factor;
    figures["backend_overhead"] = runs[1].overhead;
    figures["backend_sim_seconds"] = runs[1].simulated_seconds;
    figures["backend_ink_fraction"] = runs[1].ink_fraction;
    {
      baxter::MujocoTwin twin{baxter::TwinConfig{}};
      figures["vision_frame_ms"] = measureVisionFrameMilliseconds(twin, 200);
      figures["sheet_estimate_ms"] = measureSheetEstimateMilliseconds(twin);
    }
    if (with_compare) figures["compare_24_wall_s"] = measureCompare24(scenarios);
    {
      // Joint state out, joint command back, through ROS on loopback, at the
      // control rate (another process answers, as the robot would).
      const std::string self = std::filesystem::canonical("/proc/self/exe").string();
      figures.update(baxter::measureBackendRoundTrip(self, "--ros-echo"));
    }
    if (json) {
      std::cout << figures.dump() << "\n";
    } else {
      for (const auto& [key, value] : figures.items()) std::cout << key << ": " << value << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "baxter-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
