// baxter-draw: the program people run. Until the drawing session exists it
// renders the scene: the left hand camera's picture of the sheet and an
// overview of the robot at the table.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "twin_scene.h"

namespace {

void writePng(const std::string& path, const cv::Mat& image) {
  const std::string partial = path + ".partial.png";
  if (!cv::imwrite(partial, image)) throw std::runtime_error(path + ": cannot write the picture");
  std::filesystem::rename(partial, path);
}

int runCamera(const std::string& out_dir, const std::string& pose) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error)
    throw std::runtime_error(out_dir + ": cannot create the output folder (" + error.message() + ")");
  baxter::TwinScene scene;
  scene.resetToPose(pose);
  const std::string camera_path = out_dir + "/left_hand_camera.png";
  const std::string overview_path = out_dir + "/overview.png";
  writePng(camera_path, scene.renderLeftHandCamera());
  writePng(overview_path, scene.renderOverview(960, 720));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "pose " << pose << ": left hand camera picture " << camera_path << ", overview "
            << overview_path << " (" << seconds << " s)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"baxter-draw: Baxter drawing with a pen, in the twin or on the robot"};
  app.require_subcommand(1);
  CLI::App* camera = app.add_subcommand("camera", "Render the left hand camera's picture of the scene");
  std::string out_dir = "out";
  std::string pose = "drawing_ready";
  camera->add_option("--out", out_dir, "output folder")->capture_default_str();
  camera->add_option("--pose", pose, "named pose of models/poses.yaml")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (camera->parsed()) return runCamera(out_dir, pose);
  } catch (const std::exception& e) {
    std::cerr << "baxter-draw: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
