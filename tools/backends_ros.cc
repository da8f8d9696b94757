#include "backends_ros.h"

#include <iostream>

#include "model/joint_poses.h"
#include "model/model_files.h"
#include "ros_backend.h"
#include "ros_bench.h"
#include "ros_recording.h"

namespace baxter {

namespace {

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

std::unique_ptr<OpenedBackend> openRobot(const BackendOptions& options,
                                         void (*confirm)(const RobotBackend& robot,
                                                         const std::string& plan)) {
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
  if (!options.yes && !options.dry_run) confirm(*robot, options.motion_plan);
  if (!options.dry_run) robot->enable();
  return std::make_unique<RosRobotBackend>(std::move(robot), options.bag_path);
}

RecordedRun readRobotRecording(const std::string& bag_path) {
  RecordedSession record = readSessionRecord(bag_path);
  return RecordedRun{std::move(static_cast<SessionRecord&>(record)), std::move(record.topic_counts)};
}

nlohmann::json measureRoundTrip(const std::string& program, const std::string& echo_argument) {
  const RosRoundTrip trip = measureRosRoundTrip(program, echo_argument, 2500, 500.0);
  nlohmann::json figures = nlohmann::json::object();
  figures["ros_roundtrip_ms"] = trip.median_ms;
  figures["ros_roundtrip_p99_ms"] = trip.p99_ms;
  figures["ros_roundtrip_max_ms"] = trip.max_ms;
  figures["ros_roundtrip_answered"] = trip.sent ? static_cast<double>(trip.received) / trip.sent : 0.0;
  figures["ros_master"] = trip.private_master ? "private rosmaster on loopback" : trip.master;
  return figures;
}

const RosBackendModule kModule{openRobot, readRobotRecording, measureRoundTrip, runRosEcho};

}  // namespace

}  // namespace baxter

const baxter::RosBackendModule* baxterRosBackendModule() { return &baxter::kModule; }
