// Headless rendering of the model's cameras with OSMesa (software OpenGL),
// into OpenCV images with OpenCV's row order and any pinhole intrinsics.
#pragma once

#include <mujoco/mujoco.h>
#include <memory>
#include <opencv2/core.hpp>

#include "model/pinhole_camera.h"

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

  // The same in two steps, so that the costly one can run in another thread
  // while the simulation steps on: prepareCamera takes the scene of this
  // instant from data (cheap, no OpenGL); drawPrepared draws it (any one
  // thread at a time; the context is released afterwards).
  void prepareCamera(const mjModel* model, mjData* data, int camera_id, const CameraIntrinsics& intrinsics);
  void drawPrepared(cv::Mat& bgr);

  // The pixels of a texture changed in model->tex_rgb: sent to the renderer
  // before the next drawing (model->tex_rgb must not change until then).
  void uploadTexture(const mjModel* model, int texture_id);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace baxter
