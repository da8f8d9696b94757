#include "offscreen_renderer.h"

#include <GL/osmesa.h>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace baxter {

struct OffscreenRenderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> window;
  int window_width = 0;
  int window_height = 0;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext context;
  cv::Mat rgb;
  cv::Mat bgr_flipped;
  // The prepared picture.
  const mjModel* model = nullptr;
  CameraIntrinsics intrinsics;
  int render_height = 0;
  std::vector<int> uploads;  // textures to send before drawing

  void makeCurrent() {
    if (!OSMesaMakeCurrent(gl, window.data(), GL_UNSIGNED_BYTE, window_width, window_height)) {
      throw std::runtime_error("OSMesa: cannot make the rendering context current");
    }
  }
  // A context must be current in one thread at a time.
  void release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model) : impl_(std::make_unique<Impl>()) {
  // llvmpipe renders with one thread per core when told how many there are.
  setenv("LP_NUM_THREADS", "2", 0);
  impl_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->gl) throw std::runtime_error("OSMesa: cannot create a software rendering context");
  impl_->window_width = model->vis.global.offwidth;
  impl_->window_height = model->vis.global.offheight;
  impl_->window.resize(static_cast<size_t>(impl_->window_width) * impl_->window_height * 4);
  impl_->makeCurrent();
  mjv_defaultScene(&impl_->scene);
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  mjr_defaultContext(&impl_->context);
  mjv_makeScene(model, &impl_->scene, 2000);
  mjr_makeContext(model, &impl_->context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("MuJoCo: the offscreen framebuffer is not available");
  }
  impl_->release();
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_->gl) {
    impl_->makeCurrent();
    mjr_freeContext(&impl_->context);
    mjv_freeScene(&impl_->scene);
    impl_->release();
    OSMesaDestroyContext(impl_->gl);
  }
}

void OffscreenRenderer::uploadTexture(const mjModel* model, int texture_id) {
  impl_->model = model;
  for (int id : impl_->uploads)
    if (id == texture_id) return;
  impl_->uploads.push_back(texture_id);
}

void OffscreenRenderer::renderCamera(const mjModel* model, mjData* data, int camera_id,
                                     const CameraIntrinsics& intrinsics, cv::Mat& bgr) {
  prepareCamera(model, data, camera_id, intrinsics);
  drawPrepared(bgr);
}

void OffscreenRenderer::prepareCamera(const mjModel* model, mjData* data, int camera_id,
                                      const CameraIntrinsics& intrinsics) {
  Impl& r = *impl_;
  // MuJoCo draws square pixels (the same focal length across and down). For
  // fx != fy the frame is drawn with focal length fx at a height scaled by
  // fx/fy, then stretched to the wanted height.
  const int width = intrinsics.width;
  const int render_height = static_cast<int>(std::lround(intrinsics.height * intrinsics.fx / intrinsics.fy));
  if (width > r.window_width || render_height > r.window_height) {
    throw std::runtime_error("camera image " + std::to_string(width) + "x" + std::to_string(render_height) +
                             " is larger than the model's offscreen buffer");
  }
  const double scale_y = static_cast<double>(render_height) / intrinsics.height;
  const double focal = intrinsics.fx;  // px, across and down in the drawn frame
  const double cy = (intrinsics.cy + 0.5) * scale_y - 0.5;

  r.camera.type = mjCAMERA_FIXED;
  r.camera.fixedcamid = camera_id;
  mjv_updateScene(model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  for (int eye = 0; eye < 2; ++eye) {
    mjvGLCamera& gl = r.scene.camera[eye];
    const double near = gl.frustum_near;
    // Image centre relative to the optical axis, in near-plane units; OpenGL
    // y points up while image rows go down.
    gl.frustum_center = static_cast<float>(((width - 1) / 2.0 - intrinsics.cx) / focal * near);
    const double center_y = (cy - (render_height - 1) / 2.0) / focal * near;
    const double half_height = 0.5 * render_height / focal * near;
    gl.frustum_bottom = static_cast<float>(center_y - half_height);
    gl.frustum_top = static_cast<float>(center_y + half_height);
  }
  r.model = model;
  r.intrinsics = intrinsics;
  r.render_height = render_height;
}

void OffscreenRenderer::drawPrepared(cv::Mat& bgr) {
  Impl& r = *impl_;
  if (!r.model) throw std::runtime_error("OffscreenRenderer: nothing prepared to draw");
  r.makeCurrent();
  for (int texture : r.uploads) mjr_uploadTexture(r.model, &r.context, texture);
  r.uploads.clear();
  const int width = r.intrinsics.width;
  const int render_height = r.render_height;
  const mjrRect viewport = {0, 0, width, render_height};
  mjr_render(viewport, &r.scene, &r.context);
  r.rgb.create(render_height, width, CV_8UC3);
  mjr_readPixels(r.rgb.data, nullptr, viewport, &r.context);
  r.release();
  // OpenGL rows come bottom first.
  cv::cvtColor(r.rgb, r.bgr_flipped, cv::COLOR_RGB2BGR);
  if (render_height == r.intrinsics.height) {
    cv::flip(r.bgr_flipped, bgr, 0);
  } else {
    cv::Mat flipped;
    cv::flip(r.bgr_flipped, flipped, 0);
    cv::resize(flipped, bgr, cv::Size(width, r.intrinsics.height), 0, 0, cv::INTER_LINEAR);
  }
}

}  // namespace baxter
