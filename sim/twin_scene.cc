#include "twin_scene.h"

#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "io/time_limited.h"
#include "model/model_files.h"
#include "offscreen_renderer.h"

namespace baxter {

TwinScene::TwinScene(TwinSceneOptions options) : options_(std::move(options)) {
  if (options_.urdf_path.empty()) options_.urdf_path = defaultUrdfPath();
  if (options_.poses_path.empty()) options_.poses_path = defaultPosesPath();
  // The poses first: their YAML is parsed in a forked child under a time
  // limit (io/time_limited.h), which waits while the renderer's thread
  // makes its context (ForkQuiet).
  poses_ = JointPoses::load(options_.poses_path);
  if (options_.background_renderer) startRenderer();
  robot_ = RobotModel::fromUrdfFile(options_.urdf_path);
  mjcf_ = buildMjcf(options_.urdf_path, poses_, options_.mjcf);
  model_ = loadMjcf(mjcf_, "model generated from " + options_.urdf_path, &warnings_);
  data_ = MjDataPtr(mj_makeData(model_.get()));
  if (options_.mjcf.include_scene) paintPaper();
  mj_forward(model_.get(), data_.get());
  if (options_.background_renderer) continueRenderer();
}

TwinScene::~TwinScene() = default;

void TwinScene::resetToPose(const std::string& pose_name) {
  const int key = mujocoId(model_.get(), mjOBJ_KEY, pose_name);
  mj_resetDataKeyframe(model_.get(), data_.get(), key);
  mj_forward(model_.get(), data_.get());
}

namespace {

std::array<int, kArmJoints> addresses(const mjModel* m, const std::string& side, const std::string& suffix,
                                      bool dof) {
  std::array<int, kArmJoints> out{};
  const std::vector<std::string> names = armJointNames(side);
  for (int i = 0; i < kArmJoints; ++i) {
    const int joint = mujocoId(m, mjOBJ_JOINT, names[i] + suffix);
    out[i] = dof ? m->jnt_dofadr[joint] : m->jnt_qposadr[joint];
  }
  return out;
}

}  // namespace

std::array<int, kArmJoints> TwinScene::armQposAddresses(const std::string& side) const {
  return addresses(model_.get(), side, "", false);
}

std::array<int, kArmJoints> TwinScene::armDofAddresses(const std::string& side) const {
  return addresses(model_.get(), side, "", true);
}

std::array<int, kArmJoints> TwinScene::motorQposAddresses(const std::string& side) const {
  return addresses(model_.get(), side, kMotorJointSuffix, false);
}

std::array<int, kArmJoints> TwinScene::motorDofAddresses(const std::string& side) const {
  return addresses(model_.get(), side, kMotorJointSuffix, true);
}

std::array<int, kArmJoints> TwinScene::actuatorIds(const std::string& side) const {
  std::array<int, kArmJoints> out{};
  const std::vector<std::string> names = armJointNames(side);
  for (int i = 0; i < kArmJoints; ++i) out[i] = mujocoId(model_.get(), mjOBJ_ACTUATOR, names[i]);
  return out;
}

JointVector TwinScene::armPositions(const std::string& side) const {
  const auto adr = armQposAddresses(side);
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = data_->qpos[adr[i]];
  return q;
}

cv::Point2d TwinScene::paperPixel(const Eigen::Vector2d& sheet_point) const {
  const SheetConfig& sheet = options_.mjcf.scene.sheet;
  const double px_per_m = sheet.texture_px_per_mm * 1000.0;
  return {(sheet_point.x() + sheet.width / 2) * px_per_m - 0.5,
          (sheet_point.y() + sheet.height / 2) * px_per_m - 0.5};
}

void TwinScene::paintPaper() {
  if (mj_name2id(model_.get(), mjOBJ_TEXTURE, kPaperTextureName) < 0) return;  // no sheet in the scene
  const int texture = mujocoId(model_.get(), mjOBJ_TEXTURE, kPaperTextureName);
  paper_texture_ = texture;
  paper_.create(model_->tex_height[texture], model_->tex_width[texture], CV_8UC3);
  paper_.setTo(cv::Scalar(255, 255, 255));
  const SheetConfig& sheet = options_.mjcf.scene.sheet;
  const double radius_px = sheet.dot_diameter / 2 * sheet.texture_px_per_mm * 1000.0;
  // Sub-pixel circles: OpenCV's shift argument carries 4 fractional bits.
  constexpr int kShift = 4;
  for (const Eigen::Vector3d& dot : sheet.dotCenters()) {
    const cv::Point2d centre = paperPixel(dot.head<2>());
    cv::circle(paper_, cv::Point(cvRound(centre.x * (1 << kShift)), cvRound(centre.y * (1 << kShift))),
               cvRound(radius_px * (1 << kShift)), cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA, kShift);
  }
  paperChanged();
}

void TwinScene::paperChanged(const cv::Rect& region) {
  const cv::Rect changed = region & cv::Rect(0, 0, paper_.cols, paper_.rows);
  paper_dirty_ = paper_dirty_.empty() ? changed : (paper_dirty_ | changed);
}

cv::Rect TwinScene::copyPaperToModel() {
  if (paper_dirty_.empty() || paper_.empty()) return {};
  // MuJoCo lays a 2D texture on a box face in OpenGL's way, texture row 0
  // along the face's +y edge: the rows go in reversed. The render test
  // (camera_render.PaperTexturePixelsLandOnTheirSheetPoints) holds this.
  // Only the changed rows and columns are converted.
  const cv::Rect& d = paper_dirty_;
  cv::Mat rgb;
  cv::cvtColor(paper_(d), rgb, cv::COLOR_BGR2RGB);
  const int width = model_->tex_width[paper_texture_];
  const int height = model_->tex_height[paper_texture_];
  unsigned char* base = model_->tex_rgb + model_->tex_adr[paper_texture_];
  for (int row = 0; row < d.height; ++row) {
    const int texture_row = height - 1 - (d.y + row);
    std::memcpy(base + (static_cast<size_t>(texture_row) * width + d.x) * 3, rgb.ptr(row),
                static_cast<size_t>(d.width) * 3);
  }
  const cv::Rect in_texture(d.x, height - (d.y + d.height), d.width, d.height);
  paper_dirty_ = cv::Rect();
  return in_texture;
}

namespace {

std::vector<int> regionTextures(int paper_texture) {
  if (paper_texture < 0) return {};
  return {paper_texture};
}

}  // namespace

// What the background thread makes MuJoCo's context and its warm-up
// pictures from, all its own.
struct TwinScene::RendererStart {
  MjModelPtr model;
  std::vector<mjtNum> qpos;
  std::vector<int> region_textures;
  CameraIntrinsics left_hand_camera;
};

void TwinScene::startRenderer() {
  OffscreenRenderer::configureEnvironment();  // here: setenv must not race with getenv
  const auto [width, height] = paperTextureSize(options_.mjcf);
  renderer_job_ = std::async(
      std::launch::async, [start = renderer_start_.get_future(), paper = cv::Size(width, height)]() mutable {
        std::unique_ptr<OffscreenRenderer> renderer;
        {
          const ForkQuiet busy;  // allocating throughout (io/time_limited.h)
          renderer = std::make_unique<OffscreenRenderer>(paper);
        }
        // Throws (broken promise) when the scene could not be built. (No
        // ForkQuiet held here: the scene may fork before it hands over.)
        const std::unique_ptr<RendererStart> s = start.get();
        const ForkQuiet busy;
        const mjModel* m = s->model.get();
        renderer->makeContext(m, s->region_textures);
        // The pictures are thrown away: drawing them has the software renderer
        // compile what the first real picture needs (the overview camera sees
        // the paper, which the hand camera at the model's first pose may not).
        // A failure here is the first real picture's to report.
        try {
          MjDataPtr data(mj_makeData(m));
          mju_copy(data->qpos, s->qpos.data(), m->nq);
          mj_kinematics(m, data.get());
          mj_camlight(m, data.get());
          cv::Mat image;
          const int hand = mj_name2id(m, mjOBJ_CAMERA, kLeftHandCameraName);
          if (hand >= 0) renderer->renderCamera(m, data.get(), hand, s->left_hand_camera, image);
          const int overview = mj_name2id(m, mjOBJ_CAMERA, kOverviewCameraName);
          if (overview >= 0) {
            CameraIntrinsics small;
            small.width = 320;
            small.height = 200;
            small.fx = small.fy = 200;
            small.cx = (small.width - 1) / 2.0;
            small.cy = (small.height - 1) / 2.0;
            renderer->renderCamera(m, data.get(), overview, small, image);
          }
        } catch (const std::exception&) {
        }
        return renderer;
      });
}

void TwinScene::continueRenderer() {
  // The renderer takes every texture from the model: the paper as it is now
  // goes in first, and what is inked from now on is sent in rectangles.
  copyPaperToModel();
  // No data race by construction: the background thread reads only this
  // copy of the model (its tex_rgb, which mjr_makeContext uploads, and the
  // geometry the warm-up pictures are drawn from) and its own mjData, never
  // the scene's model or data, which the simulation thread goes on writing
  // (the paper texture in renderer(), the sheet's pose). The copy is taken
  // here, in the simulation thread, handed over through the promise and
  // freed by the background thread. The warm-up's prepared picture, which
  // names the copy, is replaced by the first real one (prepareCamera)
  // before anything is drawn; after the job the renderer is used with the
  // scene's model, as one made in this thread.
  auto start = std::make_unique<RendererStart>();
  start->model = MjModelPtr(mj_copyModel(nullptr, model_.get()));
  start->qpos.assign(data_->qpos, data_->qpos + model_->nq);
  start->region_textures = regionTextures(paper_texture_);
  start->left_hand_camera = options_.mjcf.scene.left_hand_camera;
  renderer_start_.set_value(std::move(start));
}

OffscreenRenderer& TwinScene::renderer() {
  // A renderer created in the background (startRenderer): waited for here,
  // which orders everything its thread did before what follows.
  if (renderer_job_.valid()) renderer_ = renderer_job_.get();
  if (!renderer_) {
    copyPaperToModel();  // the new context takes every texture from the model
    renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), regionTextures(paper_texture_));
  }
  const cv::Rect changed = copyPaperToModel();
  if (!changed.empty()) renderer_->uploadTextureRegion(model_.get(), paper_texture_, changed);
  return *renderer_;
}

cv::Mat TwinScene::renderLeftHandCamera() {
  prepareLeftHandCamera();
  return drawPreparedCamera();
}

void TwinScene::prepareLeftHandCamera() {
  prepareCamera(kLeftHandCameraName, options_.mjcf.scene.left_hand_camera);
}

void TwinScene::prepareCamera(const std::string& camera_name, const CameraIntrinsics& intrinsics) {
  renderer().prepareCamera(model_.get(), data_.get(), mujocoId(model_.get(), mjOBJ_CAMERA, camera_name),
                           intrinsics);
}

cv::Mat TwinScene::drawPreparedCamera() {
  // Not renderer(): the paper is the simulation thread's.
  if (!renderer_) throw std::runtime_error("TwinScene: no camera picture prepared");
  cv::Mat image;
  renderer_->drawPrepared(image);
  return image;
}

cv::Mat TwinScene::renderOverview(int width, int height) {
  OffscreenRenderer& r = renderer();
  const int camera = mujocoId(model_.get(), mjOBJ_CAMERA, kOverviewCameraName);
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  const double fovy = model_->cam_fovy[camera] * M_PI / 180.0;
  intrinsics.fy = intrinsics.fx = 0.5 * height / std::tan(fovy / 2);
  intrinsics.cx = (width - 1) / 2.0;
  intrinsics.cy = (height - 1) / 2.0;
  cv::Mat image;
  r.renderCamera(model_.get(), data_.get(), camera, intrinsics, image);
  return image;
}

}  // namespace baxter
