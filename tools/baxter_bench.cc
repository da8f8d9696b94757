// baxter-bench: measures the twin's speed and prints the figures.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "twin_scene.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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

double measureRenderMilliseconds(baxter::TwinScene& scene, int frames) {
  scene.resetToPose("drawing_ready");
  scene.renderLeftHandCamera();  // context creation and texture upload
  const auto start = Clock::now();
  for (int i = 0; i < frames; ++i) scene.renderLeftHandCamera();
  return secondsSince(start) * 1000.0 / frames;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"baxter-bench: measured figures of the twin"};
  bool json = false;
  double seconds = 20.0;
  int frames = 30;
  app.add_flag("--json", json, "print one JSON object");
  app.add_option("--sim-seconds", seconds, "simulated time for the stepping figure")->capture_default_str();
  app.add_option("--frames", frames, "frames for the rendering figure")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    baxter::TwinScene scene;
    nlohmann::json figures;
    figures["mujoco_version"] = baxter::mujocoVersion();
    figures["timestep_s"] = scene.model()->opt.timestep;
    figures["mj_step_rtf"] = measureStepRealTimeFactor(scene, seconds);
    figures["render_ms_640x400"] = measureRenderMilliseconds(scene, frames);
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
