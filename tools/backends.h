// The one place that knows which backends this build has: it opens the
// robot a program asked for (the MuJoCo twin or Baxter over ROS) behind
// the backend contract, with what only that backend has (the twin's truth
// and simulated person, the robot's bag and loop figures) behind the same
// small interface. No other file of the programs names a backend.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/simulation_truth.h"
#include "backend/twin_config.h"
#include "game/game_session.h"
#include "game/tictactoe.h"
#include "model/joint_poses.h"
#include "model/robot_model.h"
#include "planning/shapes.h"
#include "session/drawing_run.h"
#include "session/session_record.h"

namespace baxter {

// How to open a backend.
struct BackendOptions {
  TwinConfig twin;  // sim: the scene, its perturbations and the seed
  double control_period = 0.002;
  std::string master_uri;   // ros: instead of ROS_MASTER_URI
  bool dry_run = false;     // ros: everything but sending commands
  bool yes = false;         // ros: the robot may move without asking
  std::string motion_plan;  // ros: what the robot will do, for the confirmation
  std::string bag_path;     // ros: where to record every message (empty: no bag)
  bool quiet = false;       // no lines about the connection
  // sim, for the benchmark: every physics step's motor torques are appended
  // here, so that the drawing's own physics can be replayed raw.
  std::vector<double>* motor_torques = nullptr;
};

// An opened backend: the robot, its model and poses, and what only some
// backends have.
class OpenedBackend {
 public:
  virtual ~OpenedBackend() = default;
  virtual RobotBackend& robot() = 0;
  virtual const RobotModel& model() const = 0;
  virtual const JointPoses& poses() const = 0;
  // The twin's ground truth; null on the robot.
  virtual const SimulationTruth* truth() const { return nullptr; }
  // After a drawing: the backend leaves its control modes, keeps the
  // session's record beside its own recording (the robot's bag), and adds
  // what it measured (metrics) and recorded (files: name in the folder ->
  // where it is now).
  virtual void finishDrawing(const DrawingRunResult& run, nlohmann::json& metrics,
                             std::map<std::string, std::string>& files) {
    (void)run, (void)metrics, (void)files;
  }
  // The game's simulated person drawing into the twin's paper; null on the
  // robot (a person plays there).
  virtual std::unique_ptr<Opponent> simulatedPerson(const TicTacToeBoard& board,
                                                    std::unique_ptr<MoveChooser> chooser,
                                                    std::uint64_t seed) {
    (void)board, (void)chooser, (void)seed;
    return nullptr;
  }
};

// The backends this build has ("sim", "ros"), in that order.
std::vector<std::string> builtBackends();

// Opens the backend called name; throws one line when the build lacks it
// (saying how to get it), or when it cannot be reached. On the robot it
// asks for confirmation (unless options.yes or a dry run) and enables.
std::unique_ptr<OpenedBackend> openBackend(const std::string& name, const BackendOptions& options);

// The robot's model and poses as the project's files have them, for work
// that needs no backend (a report from a recording).
const RobotModel& projectRobotModel();

// The versions of the libraries that made a result (MuJoCo where built,
// OpenCV, ViSP), for its metrics.
std::map<std::string, std::string> libraryVersions();

// Asks the person at the robot whether it may move to do what plan says;
// throws when the answer is not yes or when there is no terminal to ask on.
void confirmMotion(const RobotBackend& robot, const std::string& plan);

// The twin's pictures of the scene in a pose (the left hand camera's and an
// overview), written into out_dir; throws when the build has no twin.
void renderScenePictures(const std::string& out_dir, const std::string& pose);

// A recording of a robot run (run.bag), read back: the session's record
// and the messages the bag holds per topic. Throws when the build has no
// ROS backend.
struct RecordedRun : SessionRecord {
  std::map<std::string, long> topic_counts;
};
RecordedRun readRecordedRun(const std::string& bag_path);

// The bench's ROS round trip (joint state out, joint command back through
// another process running this program with echo_argument), as figures;
// empty when the build has no ROS backend.
nlohmann::json measureBackendRoundTrip(const std::string& program, const std::string& echo_argument);
// The other end of that round trip; 1 when the build has no ROS backend.
int runBackendEcho();

}  // namespace baxter
