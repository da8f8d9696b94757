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
#include <dlfcn.h>
#include "backends_ros.h"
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
// The ROS backend's module (backends_ros.h), from beside this library
// (build/lib); what names the work that needs it, for the error.
const RosBackendModule* loadRosModule(const std::string& what) {
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&loadRosModule), &self) || !self.dli_fname) {
    throw std::runtime_error(what + ": cannot tell where the ROS backend's module is");
  }
  const std::string path =
      (std::filesystem::path(self.dli_fname).parent_path() / BAXTER_ROS_BACKEND_MODULE).string();
  void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(what + ": cannot load the ROS backend (" + dlerror() + ")");
  using Entry = const RosBackendModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "baxterRosBackendModule"));
  if (!entry) throw std::runtime_error(what + ": " + path + " is not the ROS backend's module");
  return entry();
}

// Loaded the first time a command needs it, and kept.
const RosBackendModule& rosModule(const std::string& what) {
  static const RosBackendModule* const module = loadRosModule(what);
  return *module;
}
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
  (void)options;  // a build with neither backend opens none
  if (name == "sim") {
#ifdef BAXTER_HAVE_MUJOCO
    return std::make_unique<TwinBackend>(options.twin, options.motor_torques);
#else
    notBuilt(name, what);
#endif
  }
  if (name == "ros") {
#ifdef BAXTER_HAVE_ROS
    return rosModule(what).open(options, &confirmMotion);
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
  return rosModule(bag_path + ": reading a robot's recording").readRecordedRun(bag_path);
#else
  notBuilt("ros", bag_path + ": reading a robot's recording");
#endif
}

nlohmann::json measureBackendRoundTrip(const std::string& program, const std::string& echo_argument) {
#ifdef BAXTER_HAVE_ROS
  return rosModule("the ROS round trip").measureRoundTrip(program, echo_argument);
#else
  (void)program, (void)echo_argument;
  return nlohmann::json::object();
#endif
}

int runBackendEcho() {
#ifdef BAXTER_HAVE_ROS
  return rosModule("the ROS echo").runEcho();
#else
  return 1;
#endif
}

}  // namespace baxter
