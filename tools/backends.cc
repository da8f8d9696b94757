#include "backends.h"

#include <unistd.h>
#include <visp3/core/vpConfig.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/core/version.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "game/simulated_person.h"
#include "io/result_folder.h"
#include "model/model_files.h"
#include "planning/stroke_files.h"

#ifdef BAXTER_HAVE_MUJOCO
#include "mujoco_model.h"
#include "mujoco_twin.h"
#include "twin_scene.h"
#endif
#ifdef BAXTER_HAVE_ROS
#include "ros_backend.h"
#include "ros_bench.h"
#include "ros_recording.h"
#endif

namespace baxter {

namespace {

[[noreturn]] void notBuilt(const std::string& name, const std::string& what) {
  std::string built;
  for (const std::string& b : builtBackends()) built += (built.empty() ? "" : ", ") + b;
  if (name == "sim") {
    throw std::runtime_error(what +
                             ": this build has no MuJoCo twin (libmujoco-dev was not found when it was "
                             "configured; tools/install-dependencies.sh installs it, then rebuild). Built: " +
                             (built.empty() ? std::string("none") : built));
  }
  if (name == "ros") {
    throw std::runtime_error(what +
                             ": this build has no ROS backend (roscpp was not found when it was configured; "
                             "tools/install-dependencies.sh installs it, then rebuild). Built: " +
                             (built.empty() ? std::string("none") : built));
  }
  throw std::runtime_error(what + ": not a backend (sim or ros)");
}

#ifdef BAXTER_HAVE_MUJOCO
class TwinBackend : public OpenedBackend {
 public:
  TwinBackend(const TwinConfig& config, std::vector<double>* motor_torques) : twin_(config) {
    twin_.recordMotorTorques(motor_torques);
  }
  RobotBackend& robot() override { return twin_; }
  const RobotModel& model() const override { return twin_.scene().robot(); }
  const JointPoses& poses() const override { return twin_.scene().poses(); }
  const SimulationTruth* truth() const override { return &twin_; }
  std::unique_ptr<Opponent> simulatedPerson(const TicTacToeBoard& board, std::unique_ptr<MoveChooser> chooser,
                                            std::uint64_t seed) override {
    return std::make_unique<SimulatedPerson>(twin_, board, std::move(chooser), SimulatedPersonConfig{}, seed);
  }

 private:
  MujocoTwin twin_;
};
#endif

#ifdef BAXTER_HAVE_ROS
class RosRobotBackend : public OpenedBackend {
 public:
  RosRobotBackend(std::unique_ptr<RosBaxter> robot, std::string bag)
      : robot_(std::move(robot)), poses_(JointPoses::load(defaultPosesPath())), bag_(std::move(bag)) {}
  RobotBackend& robot() override { return *robot_; }
  const RobotModel& model() const override { return robot_->model(); }
  const JointPoses& poses() const override { return poses_; }
  void finishDrawing(const DrawingRunResult& run, nlohmann::json& metrics,
                     std::map<std::string, std::string>& files) override {
    robot_->exitControlMode();
    robot_->stopRecording();
    if (!bag_.empty()) {
      appendSessionRecord(bag_,
                          SessionRecord{run.context.effective_scenario, run.plan.trajectory, run.session});
    }
    const RosLoopFigures loop = robot_->loopFigures();
    metrics["ros_ticks"] = loop.ticks;
    metrics["ros_missed_ticks"] = loop.missed_ticks;
    metrics["ros_max_tick_gap_ms"] = loop.max_tick_gap_ms;
    metrics["ros_max_state_age_ms"] = loop.max_state_age_ms;
    metrics["ros_realtime_scheduling"] = loop.realtime;
    if (!bag_.empty()) files["run.bag"] = bag_;
  }

 private:
  std::unique_ptr<RosBaxter> robot_;
  JointPoses poses_;
  std::string bag_;
};
#endif

}  // namespace

std::vector<std::string> builtBackends() {
  std::vector<std::string> built;
#ifdef BAXTER_HAVE_MUJOCO
  built.push_back("sim");
#endif
#ifdef BAXTER_HAVE_ROS
  built.push_back("ros");
#endif
  return built;
}

std::unique_ptr<OpenedBackend> openBackend(const std::string& name, const BackendOptions& options) {
  const std::string what = "--backend " + name;
  if (name == "sim") {
#ifdef BAXTER_HAVE_MUJOCO
    return std::make_unique<TwinBackend>(options.twin, options.motor_torques);
#else
    notBuilt(name, what);
#endif
  }
  if (name == "ros") {
#ifdef BAXTER_HAVE_ROS
    RosBackendOptions ros;
    ros.master_uri = options.master_uri;
    ros.dry_run = options.dry_run;
    ros.control_period = options.control_period;
    ros.bag_path = options.bag_path;
    std::unique_ptr<RosBaxter> robot = RosBaxter::connect(ros);
    if (!options.quiet) {
      std::cerr << "baxter-draw: connected to " << robot->description() << "; model from "
                << robot->modelSource() << "\n";
    }
    if (!options.yes && !options.dry_run) confirmMotion(*robot, options.motion_plan);
    if (!options.dry_run) robot->enable();
    return std::make_unique<RosRobotBackend>(std::move(robot), options.bag_path);
#else
    notBuilt(name, what);
#endif
  }
  notBuilt(name, what);
}

const RobotModel& projectRobotModel() {
  static const RobotModel model = RobotModel::fromUrdfFile(defaultUrdfPath());
  return model;
}

std::map<std::string, std::string> libraryVersions() {
  std::map<std::string, std::string> versions{
      {"opencv", CV_VERSION},
      {"visp", std::to_string(VISP_VERSION_MAJOR) + "." + std::to_string(VISP_VERSION_MINOR) + "." +
                   std::to_string(VISP_VERSION_PATCH)}};
#ifdef BAXTER_HAVE_MUJOCO
  versions["mujoco"] = mujocoVersion();
#endif
  return versions;
}

void confirmMotion(const RobotBackend& robot, const std::string& plan) {
  if (!isatty(fileno(stdin))) {
    throw std::runtime_error(
        "the robot would move, and nobody confirmed it: pass --yes, or run on a terminal to be asked");
  }
  std::cerr << "baxter-draw: " << robot.description() << " will move both arms to their drawing pose and "
            << plan << ". Is the space around the robot clear? Type yes: " << std::flush;
  std::string answer;
  std::getline(std::cin, answer);
  if (answer != "yes" && answer != "y") throw std::runtime_error("not confirmed: nothing moved");
}

void renderScenePictures(const std::string& out_dir, const std::string& pose) {
#ifdef BAXTER_HAVE_MUJOCO
  const auto start = std::chrono::steady_clock::now();
  ResultFolder folder(out_dir);
  TwinScene scene;
  scene.resetToPose(pose);
  writeImageAtomically(folder.path() + "/left_hand_camera.png", scene.renderLeftHandCamera());
  writeImageAtomically(folder.path() + "/overview.png", scene.renderOverview(960, 720));
  folder.finish();
  const std::string camera_path = folder.target() + "/left_hand_camera.png";
  const std::string overview_path = folder.target() + "/overview.png";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "pose " << pose << ": left hand camera picture " << camera_path << ", overview "
            << overview_path << " (" << seconds << " s)\n";
#else
  (void)out_dir, (void)pose;
  notBuilt("sim", "camera");
#endif
}

RecordedRun readRecordedRun(const std::string& bag_path) {
#ifdef BAXTER_HAVE_ROS
  RecordedSession record = readSessionRecord(bag_path);
  return RecordedRun{std::move(static_cast<SessionRecord&>(record)), std::move(record.topic_counts)};
#else
  notBuilt("ros", bag_path + ": reading a robot's recording");
#endif
}

nlohmann::json measureBackendRoundTrip(const std::string& program, const std::string& echo_argument) {
  nlohmann::json figures = nlohmann::json::object();
#ifdef BAXTER_HAVE_ROS
  const RosRoundTrip trip = measureRosRoundTrip(program, echo_argument, 2500, 500.0);
  figures["ros_roundtrip_ms"] = trip.median_ms;
  figures["ros_roundtrip_p99_ms"] = trip.p99_ms;
  figures["ros_roundtrip_max_ms"] = trip.max_ms;
  figures["ros_roundtrip_answered"] = trip.sent ? static_cast<double>(trip.received) / trip.sent : 0.0;
  figures["ros_master"] = trip.private_master ? "private rosmaster on loopback" : trip.master;
#else
  (void)program, (void)echo_argument;
#endif
  return figures;
}

int runBackendEcho() {
#ifdef BAXTER_HAVE_ROS
  return runRosEcho();
#else
  return 1;
#endif
}

}  // namespace baxter
