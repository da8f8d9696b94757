// baxter-mjcf: writes the MuJoCo model generated from models/baxter.urdf, so
// that it can be opened in MuJoCo's own viewer or inspected.
#include <CLI/CLI.hpp>
#include <iostream>

#include "io/text_file.h"
#include "mjcf_writer.h"
#include "model/joint_poses.h"
#include "model/model_files.h"

int main(int argc, char** argv) {
  CLI::App app{"Write the MuJoCo model (MJCF) generated from the project's URDF"};
  std::string out_path;
  std::string urdf_path = baxter::defaultUrdfPath();
  std::string poses_path = baxter::defaultPosesPath();
  bool rigid = false;
  bool robot_only = false;
  app.add_option("--out", out_path, "MJCF file to write")->required();
  app.add_option("--urdf", urdf_path, "robot description")->capture_default_str();
  app.add_option("--poses", poses_path, "named joint poses (keyframes)")->capture_default_str();
  app.add_flag("--rigid", rigid, "rigid joints instead of series elastic actuators");
  app.add_flag("--robot-only", robot_only, "leave out the table, sheet, lights and cameras");
  CLI11_PARSE(app, argc, argv);
  try {
    baxter::MjcfOptions options;
    options.series_elastic = !rigid;
    options.include_scene = !robot_only;
    const std::string xml = baxter::buildMjcf(urdf_path, baxter::JointPoses::load(poses_path), options);
    baxter::writeTextFileAtomically(out_path, xml);
  } catch (const std::exception& e) {
    std::cerr << "baxter-mjcf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
