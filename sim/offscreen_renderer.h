// Headless rendering of the model's cameras with OSMesa (software OpenGL),
// into OpenCV images with OpenCV's row order and any pinhole intrinsics.
#pragma once

#include <mujoco/mujoco.h>
#include <memory>
#include <opencv2/core.hpp>

#include "pinhole_camera.h"

namespace baxter {

// One OSMesa context with MuJoCo's rendering context for one model. Render
// only when a frame is wanted: a frame costs milliseconds.
class OffscreenRenderer {
 public:
  explicit OffscreenRenderer(const mjModel* model);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders the named-by-id model camera so that the picture follows the
  // pinhole intrinsics exactly (focal lengths and principal point), into a
  // BGR image of intrinsics.width x intrinsics.height.
  void renderCamera(const mjModel* model, mjData* data, int camera_id, const CameraIntrinsics& intrinsics,
                    cv::Mat& bgr);

  // Sends a texture whose pixels changed in model->tex_rgb to the renderer.
  void uploadTexture(const mjModel* model, int texture_id);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace baxter
