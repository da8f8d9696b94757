// Headless rendering of the model's cameras with OSMesa (software OpenGL),
// into OpenCV images with OpenCV's row order and any pinhole intrinsics.
#pragma once

#include <mujoco/mujoco.h>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "model/pinhole_camera.h"

namespace baxter {

// One OSMesa context with MuJoCo's rendering context for one model. Render
// only when a frame is wanted: a frame costs milliseconds.
class OffscreenRenderer {
 public:
  // region_textures: the 2D textures whose pixels will change in rectangles
  // (uploadTextureRegion), such as the paper the pen inks. Every texture is
  // sent whole here, from model->tex_rgb.
  explicit OffscreenRenderer(const mjModel* model, const std::vector<int>& region_textures = {});
  // The same in two steps, so that the first can run before the model
  // exists: the software OpenGL context, then MuJoCo's context for the
  // model (once). Nothing can be drawn before the second. A texture of
  // large_texture's size (RGB, with mipmaps) is made and deleted in the
  // first step: most of a large texture's first upload is the fresh memory
  // the software renderer takes for it, which its allocator then keeps for
  // the next one. Measured here, mjr_makeContext took 190-340 ms, of which
  // the paper's first upload all but 100-125 ms; after the first step had
  // made a texture of the paper's size, 100-125 ms (the first step paying
  // the rest, before the model is needed).
  explicit OffscreenRenderer(const cv::Size& large_texture = cv::Size());
  void makeContext(const mjModel* model, const std::vector<int>& region_textures = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Tells the software renderer how many threads to draw with, unless the
  // environment says so already; the constructor does it too. Call it in
  // the thread that owns the environment before creating a renderer in
  // another one (setenv must not race with getenv).
  static void configureEnvironment();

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
  // The same for a rectangle of one of the region textures, in the pixels of
  // model->tex_rgb (row 0 its first row): only the rectangle is sent, and
  // the rectangles it changes in the smaller mipmap levels. Another texture
  // is sent whole.
  void uploadTextureRegion(const mjModel* model, int texture_id, const cv::Rect& region);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace baxter
