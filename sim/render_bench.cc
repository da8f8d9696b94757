#include "render_bench.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "mujoco_twin.h"

namespace baxter {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The arms held where they are while the simulation steps on.
void holdAndStep(MujocoTwin& twin, const RobotState& start) {
  twin.write(ArmSide::kLeft, {CommandMode::kPosition, start.left.position});
  twin.write(ArmSide::kRight, {CommandMode::kPosition, start.right.position});
  twin.waitForNextTick();
}

double firstFrameMilliseconds() {
  MujocoTwin twin{TwinConfig{}};
  const auto built = Clock::now();
  RobotState state;
  twin.read(state);
  while (millisecondsSince(built) < 100) holdAndStep(twin, state);
  const auto start = Clock::now();
  twin.cameraImage(TwinCamera::kLeftHand);
  return millisecondsSince(start);
}

}  // namespace

RenderFigures measureRenderFigures(int frames) {
  frames = std::max(frames, 1);
  RenderFigures figures;
  std::vector<double> first;
  for (int i = 0; i < 3; ++i) first.push_back(firstFrameMilliseconds());
  std::sort(first.begin(), first.end());
  figures.first_frame_ms = first[1];

  MujocoTwin twin{TwinConfig{}};
  twin.cameraImage(TwinCamera::kLeftHand);  // the renderer made
  auto start = Clock::now();
  for (int i = 0; i < frames; ++i) twin.cameraImage(TwinCamera::kLeftHand);
  figures.frame_ms = millisecondsSince(start) / frames;

  // A 5 mm line of ink 0.5 mm wide before each picture, as the pen leaves
  // between two pictures, marked changed the way the twin's ink marks it;
  // the lines walk across the sheet's middle, in the camera's view.
  TwinScene& scene = twin.scene();
  const double px_per_m = twin.inkPixelsPerMetre();
  const int thickness = std::max(1, static_cast<int>(0.0005 * px_per_m));
  double inking_ms = 0;
  start = Clock::now();
  for (int i = 0; i < frames; ++i) {
    const auto ink_start = Clock::now();
    const Eigen::Vector2d from(-0.05 + 0.001 * (i % 100), -0.02 + 0.0005 * (i % 80));
    const cv::Point2d a = scene.paperPixel(from), b = scene.paperPixel(from + Eigen::Vector2d(0.005, 0.001));
    cv::line(scene.paper(), a, b, cv::Scalar(60, 25, 20), thickness);
    const int margin = thickness + 2;
    scene.paperChanged(cv::Rect(cv::Point(static_cast<int>(std::min(a.x, b.x)) - margin,
                                          static_cast<int>(std::min(a.y, b.y)) - margin),
                                cv::Point(static_cast<int>(std::max(a.x, b.x)) + margin + 1,
                                          static_cast<int>(std::max(a.y, b.y)) + margin + 1)));
    inking_ms += millisecondsSince(ink_start);
    twin.cameraImage(TwinCamera::kLeftHand);
  }
  // The inking itself is the simulation's, not the picture's.
  figures.frame_after_ink_ms = (millisecondsSince(start) - inking_ms) / frames;
  return figures;
}

}  // namespace baxter
