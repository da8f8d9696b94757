// The left hand camera rendered headless: the four dots appear where the
// core's camera model says, and the paper texture lies on the sheet the
// right way round.
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test_support.h"
#include "twin_scene.h"

namespace baxter {
namespace {

using test::darkBlobs;

// Where the core's models put a sheet point in the left hand camera image.
Eigen::Vector2d expectedPixel(const TwinScene& scene, const Eigen::Vector3d& sheet_point) {
  const ArmChain camera = scene.robot().armChain("base", "left_hand_camera");
  const Eigen::Isometry3d rMc = camera.tipPose(scene.armPositions("left"));
  const Eigen::Isometry3d rMo = scene.mjcfOptions().scene.sheet.robotMsheet();
  return scene.mjcfOptions().scene.left_hand_camera.project(rMc.inverse() * rMo * sheet_point);
}

double nearest(const std::vector<Eigen::Vector2d>& blobs, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const Eigen::Vector2d& b : blobs) best = std::min(best, (b - p).norm());
  return best;
}

TEST(CameraRender, TheFourDotsAppearWhereTheCameraModelPutsThem) {
  TwinScene scene;
  scene.resetToPose("drawing_ready");
  const cv::Mat image = scene.renderLeftHandCamera();
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.rows, 400);
  cv::imwrite(::testing::TempDir() + "/camera_render_dots.png", image);
  const std::vector<Eigen::Vector2d> blobs = darkBlobs(image, 20, 400);
  ASSERT_EQ(blobs.size(), 4u) << "expected four dark dots in the picture";
  for (const Eigen::Vector3d& dot : scene.mjcfOptions().scene.sheet.dotCenters()) {
    const Eigen::Vector2d expected = expectedPixel(scene, dot);
    std::cout << "dot expected at " << expected.transpose() << " px, found within "
              << nearest(blobs, expected) << " px\n";
    EXPECT_LT(nearest(blobs, expected), 3.0)
        << "dot at sheet " << dot.transpose() << " expected at pixel " << expected.transpose();
  }
}

TEST(CameraRender, PaperTexturePixelsLandOnTheirSheetPoints) {
  TwinScene scene;
  scene.resetToPose("drawing_ready");
  // Two asymmetric marks: any flip or transposition of the texture moves them.
  const Eigen::Vector3d marks[] = {{0.09, -0.05, 0}, {-0.05, 0.07, 0}};
  for (const Eigen::Vector3d& mark : marks) {
    const cv::Point2d centre = scene.paperPixel(mark.head<2>());
    const double half = 0.006 * 1000 * scene.mjcfOptions().scene.sheet.texture_px_per_mm;
    cv::rectangle(scene.paper(), cv::Point2d(centre.x - half, centre.y - half),
                  cv::Point2d(centre.x + half, centre.y + half), cv::Scalar(0, 0, 0), cv::FILLED);
  }
  scene.paperChanged();
  const cv::Mat image = scene.renderLeftHandCamera();
  cv::imwrite(::testing::TempDir() + "/camera_render_marks.png", image);
  const std::vector<Eigen::Vector2d> blobs = darkBlobs(image, 20, 600);
  ASSERT_EQ(blobs.size(), 6u) << "expected four dots and two square marks";
  for (const Eigen::Vector3d& mark : marks) {
    const Eigen::Vector2d expected = expectedPixel(scene, mark);
    EXPECT_LT(nearest(blobs, expected), 2.0)
        << "mark at sheet " << mark.transpose() << " expected at pixel " << expected.transpose();
  }
}

TEST(CameraRender, UnequalFocalLengthsAndAnOffCentrePrincipalPoint) {
  // Intrinsics unlike MuJoCo's own (square pixels, centred): the picture
  // must still follow them.
  TwinSceneOptions options;
  options.mjcf.scene.left_hand_camera.fx = 390.0;
  options.mjcf.scene.left_hand_camera.fy = 410.0;
  options.mjcf.scene.left_hand_camera.cx = 300.0;
  options.mjcf.scene.left_hand_camera.cy = 215.0;
  TwinScene scene(options);
  scene.resetToPose("drawing_ready");
  const std::vector<Eigen::Vector2d> blobs = darkBlobs(scene.renderLeftHandCamera(), 20, 400);
  ASSERT_EQ(blobs.size(), 4u);
  for (const Eigen::Vector3d& dot : scene.mjcfOptions().scene.sheet.dotCenters()) {
    EXPECT_LT(nearest(blobs, expectedPixel(scene, dot)), 3.0);
  }
}

}  // namespace
}  // namespace baxter
