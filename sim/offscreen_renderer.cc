#include "offscreen_renderer.h"

#include <GL/osmesa.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace baxter {

namespace {

// A texture whose pixels change in rectangles. MuJoCo sends a texture whole
// and has OpenGL build its mipmap levels again, which for the paper
// (1680x1188) costs more than the rest of a frame. Here only the changed
// rectangle of level 0 is sent, and each smaller level's rectangle that it
// changes is computed on the CPU from the level above (makeLevel), from
// copies of the levels kept here.
struct RegionTexture {
  int texture = -1;
  bool mipmapped = false;
  // Levels 1, 2, ... as OpenGL holds them (RGB, rows in model->tex_rgb's
  // order); level 0 is model->tex_rgb itself.
  std::vector<cv::Mat> levels;
};

bool isMipmapFilter(GLint filter) {
  return filter == GL_NEAREST_MIPMAP_NEAREST || filter == GL_LINEAR_MIPMAP_NEAREST ||
         filter == GL_NEAREST_MIPMAP_LINEAR || filter == GL_LINEAR_MIPMAP_LINEAR;
}

// The pixel state this file changes, put back as MuJoCo left it.
class PixelStoreGuard {
 public:
  PixelStoreGuard() {
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding_);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_alignment_);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &unpack_row_length_);
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack_alignment_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  ~PixelStoreGuard() {
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(binding_));
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_alignment_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, unpack_row_length_);
    glPixelStorei(GL_PACK_ALIGNMENT, pack_alignment_);
  }
  PixelStoreGuard(const PixelStoreGuard&) = delete;
  PixelStoreGuard& operator=(const PixelStoreGuard&) = delete;

 private:
  GLint binding_ = 0, unpack_alignment_ = 4, unpack_row_length_ = 0, pack_alignment_ = 4;
};

// Sends a rectangle of an RGB image (rows contiguous) to one level of the
// bound texture.
void sendRectangle(int level, const cv::Mat& image, const cv::Rect& rect) {
  glPixelStorei(GL_UNPACK_ROW_LENGTH, image.cols);
  glTexSubImage2D(GL_TEXTURE_2D, level, rect.x, rect.y, rect.width, rect.height, GL_RGB, GL_UNSIGNED_BYTE,
                  image.ptr(rect.y, rect.x));
}

// How a mipmap level is made from the level above: each texel is the
// level above sampled bilinearly at the texel's centre. Where the level
// above has twice the size, that is the 2x2 box filter; where it has an odd
// size (the paper's level 2 is 420x297, level 3 210x148), the samples drift
// across it as they do when the renderer here (Mesa's llvmpipe) builds its
// levels by drawing the level above scaled down with linear filtering. The
// texels agree with OpenGL's own within one level (its rounding); a box
// filter that drops an odd last row would leave texels 30 levels and more
// off on a noisy picture.
struct Taps {
  int first;      // the first source texel, the second is first + 1
  double weight;  // of the second
};

Taps taps(int texel, int source_size, int size) {
  const double at = (texel + 0.5) * source_size / size - 0.5;
  const int first = static_cast<int>(std::floor(at));
  return {first, at - first};
}

// The rectangle of a level (size) whose texels read the rectangle changed
// in the level above (source_size): a texel reads the two source texels
// about (texel + 0.5) * source_size / size - 0.5, so a texel more each way
// than the scaled rectangle covers it, whatever the rounding.
cv::Rect nextLevelRectangle(const cv::Rect& changed, const cv::Size& source_size, const cv::Size& size) {
  const double rx = static_cast<double>(source_size.width) / size.width;
  const double ry = static_cast<double>(source_size.height) / size.height;
  const int x0 = std::max(0, static_cast<int>(std::floor(changed.x / rx)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(changed.y / ry)) - 1);
  const int x1 = std::min(size.width, static_cast<int>(std::ceil((changed.x + changed.width) / rx)) + 1);
  const int y1 = std::min(size.height, static_cast<int>(std::ceil((changed.y + changed.height) / ry)) + 1);
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

// The texels of rect of level made again from the level above (source),
// rounded to the nearest value; source texels beyond the edge are the edge's.
void makeLevel(const cv::Mat& source, cv::Mat& level, const cv::Rect& rect) {
  auto clamped = [](int i, int size) { return std::min(std::max(i, 0), size - 1); };
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const Taps ty = taps(y, source.rows, level.rows);
    const unsigned char* a = source.ptr(clamped(ty.first, source.rows));
    const unsigned char* b = source.ptr(clamped(ty.first + 1, source.rows));
    unsigned char* out = level.ptr(y);
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const Taps tx = taps(x, source.cols, level.cols);
      const int left = 3 * clamped(tx.first, source.cols), right = 3 * clamped(tx.first + 1, source.cols);
      for (int k = 0; k < 3; ++k) {
        const double top = a[left + k] + tx.weight * (a[right + k] - a[left + k]);
        const double bottom = b[left + k] + tx.weight * (b[right + k] - b[left + k]);
        out[3 * x + k] = static_cast<unsigned char>(std::lround(top + ty.weight * (bottom - top)));
      }
    }
  }
}

}  // namespace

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
  // What to send before drawing: a texture whole, or a rectangle of a
  // region texture.
  struct Upload {
    int texture;
    bool whole;
    cv::Rect region;
  };
  std::vector<Upload> uploads;
  std::vector<RegionTexture> region_textures;
  bool context_made = false;  // MuJoCo's (makeContext)

  RegionTexture* regionTexture(int texture) {
    for (RegionTexture& t : region_textures)
      if (t.texture == texture) return &t;
    return nullptr;
  }
  // After the texture was sent whole: what MuJoCo set (a mipmap filter or
  // not) and OpenGL's levels, read back, so that the rectangles sent later
  // agree with the pixels around them.
  void readLevels(RegionTexture& t) {
    const PixelStoreGuard guard;
    glBindTexture(GL_TEXTURE_2D, context.texture[t.texture]);
    GLint min_filter = 0, max_level = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &min_filter);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &max_level);
    t.mipmapped = isMipmapFilter(min_filter);
    t.levels.clear();
    for (int level = 1; t.mipmapped && level <= max_level; ++level) {
      GLint width = 0, height = 0;
      glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &width);
      glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &height);
      if (width <= 0 || height <= 0) break;
      t.levels.emplace_back(height, width, CV_8UC3);
      glGetTexImage(GL_TEXTURE_2D, level, GL_RGB, GL_UNSIGNED_BYTE, t.levels.back().data);
    }
  }
  // Sends one rectangle of level 0 (from model->tex_rgb) and the rectangles
  // of the smaller levels it changes.
  void sendRegion(const mjModel* m, RegionTexture& t, cv::Rect region) {
    const int width = m->tex_width[t.texture], height = m->tex_height[t.texture];
    region &= cv::Rect(0, 0, width, height);
    if (region.empty()) return;
    const cv::Mat level0(height, width, CV_8UC3, m->tex_rgb + m->tex_adr[t.texture]);
    const PixelStoreGuard guard;
    glBindTexture(GL_TEXTURE_2D, context.texture[t.texture]);
    sendRectangle(0, level0, region);
    const cv::Mat* above = &level0;
    for (size_t k = 0; k < t.levels.size(); ++k) {
      cv::Mat& level = t.levels[k];
      region = nextLevelRectangle(region, above->size(), level.size());
      if (region.empty()) break;
      makeLevel(*above, level, region);
      sendRectangle(static_cast<int>(k) + 1, level, region);
      above = &level;
    }
  }

  void makeCurrent() {
    if (!OSMesaMakeCurrent(gl, window.data(), GL_UNSIGNED_BYTE, window_width, window_height)) {
      throw std::runtime_error("OSMesa: cannot make the rendering context current");
    }
  }
  // A context must be current in one thread at a time.
  void release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
};

OffscreenRenderer::OffscreenRenderer(const cv::Size& large_texture) : impl_(std::make_unique<Impl>()) {
  configureEnvironment();
  impl_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->gl) throw std::runtime_error("OSMesa: cannot create a software rendering context");
  mjv_defaultScene(&impl_->scene);
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  mjr_defaultContext(&impl_->context);
  // Made current once on a pixel: the first time in a process this starts
  // the software renderer (its compiler among it), a tenth of a second.
  impl_->window_width = impl_->window_height = 1;
  impl_->window.resize(4);
  impl_->makeCurrent();
  if (!large_texture.empty()) {
    const std::vector<unsigned char> white(static_cast<size_t>(large_texture.area()) * 3, 255);
    const PixelStoreGuard guard;
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, large_texture.width, large_texture.height, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, white.data());
    glFinish();
    glDeleteTextures(1, &texture);
  }
  impl_->release();
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const std::vector<int>& region_textures)
    : OffscreenRenderer(cv::Size()) {
  makeContext(model, region_textures);
}

void OffscreenRenderer::makeContext(const mjModel* model, const std::vector<int>& region_textures) {
  if (impl_->context_made) throw std::logic_error("OffscreenRenderer: the context is made already");
  impl_->window_width = model->vis.global.offwidth;
  impl_->window_height = model->vis.global.offheight;
  impl_->window.resize(static_cast<size_t>(impl_->window_width) * impl_->window_height * 4);
  impl_->makeCurrent();
  mjv_makeScene(model, &impl_->scene, 2000);
  mjr_makeContext(model, &impl_->context, mjFONTSCALE_100);
  impl_->context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    impl_->release();
    throw std::runtime_error("MuJoCo: the offscreen framebuffer is not available");
  }
  for (int texture : region_textures) {
    if (texture < 0 || texture >= model->ntex || model->tex_type[texture] != mjTEXTURE_2D) continue;
    impl_->region_textures.push_back({texture, false, {}});
    impl_->readLevels(impl_->region_textures.back());
  }
  impl_->release();
}

void OffscreenRenderer::configureEnvironment() {
  // llvmpipe renders with one thread per core when told how many there are.
  if (!getenv("LP_NUM_THREADS")) setenv("LP_NUM_THREADS", "2", 0);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_->gl) {
    if (impl_->context_made) {
      impl_->makeCurrent();
      mjr_freeContext(&impl_->context);
      impl_->release();
    }
    mjv_freeScene(&impl_->scene);
    OSMesaDestroyContext(impl_->gl);
  }
}

void OffscreenRenderer::uploadTexture(const mjModel* model, int texture_id) {
  impl_->model = model;
  for (Impl::Upload& upload : impl_->uploads) {
    if (upload.texture == texture_id) {
      upload.whole = true;
      return;
    }
  }
  impl_->uploads.push_back({texture_id, true, {}});
}

void OffscreenRenderer::uploadTextureRegion(const mjModel* model, int texture_id, const cv::Rect& region) {
  // All of it changed: OpenGL's own mipmaps, as for the first upload.
  const bool all = texture_id >= 0 && texture_id < model->ntex &&
                   (region & cv::Rect(0, 0, model->tex_width[texture_id], model->tex_height[texture_id])) ==
                       cv::Rect(0, 0, model->tex_width[texture_id], model->tex_height[texture_id]);
  if (all || !impl_->regionTexture(texture_id)) {
    uploadTexture(model, texture_id);
    return;
  }
  impl_->model = model;
  for (Impl::Upload& upload : impl_->uploads) {
    if (upload.texture == texture_id) {
      upload.region = upload.region.empty() ? region : (upload.region | region);
      return;
    }
  }
  impl_->uploads.push_back({texture_id, false, region});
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
  if (!r.model || !r.context_made) throw std::runtime_error("OffscreenRenderer: nothing prepared to draw");
  r.makeCurrent();
  for (const Impl::Upload& upload : r.uploads) {
    RegionTexture* region_texture = r.regionTexture(upload.texture);
    if (upload.whole || !region_texture) {
      mjr_uploadTexture(r.model, &r.context, upload.texture);
      if (region_texture) r.readLevels(*region_texture);
    } else {
      r.sendRegion(r.model, *region_texture, upload.region);
    }
  }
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
