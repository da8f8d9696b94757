// The left hand camera rendered headless: the four dots appear where the
// core's camera model says, the paper texture lies on the sheet the right
// way round, and ink sent to the renderer in rectangles gives the picture
// that sending the whole paper gives.
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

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

// The same camera zoomed by a factor: a pixel sees 1/factor of the paper
// it saw, as from a camera 1/factor of the distance away. At the usual
// intrinsics the hand camera sees about 1.4 mm of paper a pixel, between
// five and six texels, and samples mipmap levels 2 and 3; zoomed 8 times,
// less than a texel, and the full size texture is drawn magnified.
CameraIntrinsics zoomed(CameraIntrinsics intrinsics, double factor) {
  intrinsics.fx *= factor;
  intrinsics.fy *= factor;
  return intrinsics;
}

// A short line of ink on the paper, marked changed by its rectangle as the
// twin's pen marks it.
void inkLine(TwinScene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to, int thickness) {
  const cv::Point2d a = scene.paperPixel(from), b = scene.paperPixel(to);
  cv::line(scene.paper(), a, b, cv::Scalar(60, 25, 20), thickness, cv::LINE_AA);
  const int margin = thickness + 2;
  scene.paperChanged(cv::Rect(cv::Point(static_cast<int>(std::floor(std::min(a.x, b.x))) - margin,
                                        static_cast<int>(std::floor(std::min(a.y, b.y))) - margin),
                              cv::Point(static_cast<int>(std::ceil(std::max(a.x, b.x))) + margin + 1,
                                        static_cast<int>(std::ceil(std::max(a.y, b.y))) + margin + 1)));
}

struct PictureDifference {
  double max = 0;   // the largest channel difference
  double mean = 0;  // the mean channel difference
};

PictureDifference difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  PictureDifference d;
  cv::minMaxLoc(diff.reshape(1), nullptr, &d.max);
  const cv::Scalar mean = cv::mean(diff);
  d.mean = (mean[0] + mean[1] + mean[2]) / 3;
  return d;
}

constexpr double kZoom = 8.0;

// Where the left hand camera's optical axis meets the sheet, in sheet
// coordinates (z = 0).
Eigen::Vector3d opticalAxisOnTheSheet(const TwinScene& scene) {
  const ArmChain camera = scene.robot().armChain("base", "left_hand_camera");
  const Eigen::Isometry3d oMc =
      scene.mjcfOptions().scene.sheet.robotMsheet().inverse() * camera.tipPose(scene.armPositions("left"));
  const Eigen::Vector3d axis = oMc.linear().col(2);
  return oMc.translation() - oMc.translation().z() / axis.z() * axis;
}

// The three views each test compares: the hand camera zoomed in (the full
// size texture magnified), at its usual intrinsics (levels 2 and 3), and
// the overview camera (the whole sheet, the smallest levels, of odd sizes).
std::vector<cv::Mat> threeViews(TwinScene& scene) {
  const CameraIntrinsics usual = scene.leftHandCameraIntrinsics();
  std::vector<cv::Mat> views;
  scene.setLeftHandCameraIntrinsics(zoomed(usual, kZoom));
  views.push_back(scene.renderLeftHandCamera());
  scene.setLeftHandCameraIntrinsics(usual);
  views.push_back(scene.renderLeftHandCamera());
  views.push_back(scene.renderOverview(640, 400));
  return views;
}

TEST(CameraRender, InkSentInRectanglesLooksAsThePaperSentWhole) {
  TwinScene inked;
  inked.resetToPose("drawing_ready");
  inked.renderLeftHandCamera();  // the paper sent whole, once
  // Many short lines, a picture after each so that each goes to the
  // renderer as its own rectangle: a third where the zoomed camera looks, a
  // third where the hand camera looks, a third anywhere on the sheet up to
  // its edges, where the smaller levels' odd last rows and columns lie.
  const Eigen::Vector3d centre = opticalAxisOnTheSheet(inked);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> close_x(-0.025, 0.025), close_y(-0.016, 0.016);
  std::uniform_real_distribution<double> near_x(-0.1, 0.1), near_y(-0.07, 0.07);
  const SheetConfig& sheet = inked.mjcfOptions().scene.sheet;
  std::uniform_real_distribution<double> any_x(-sheet.width / 2, sheet.width / 2),
      any_y(-sheet.height / 2, sheet.height / 2), step(-0.004, 0.004);
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector2d from =
        i % 3 == 0   ? Eigen::Vector2d(centre.x() + close_x(rng), centre.y() + close_y(rng))
        : i % 3 == 1 ? Eigen::Vector2d(centre.x() + near_x(rng), centre.y() + near_y(rng))
                     : Eigen::Vector2d(any_x(rng), any_y(rng));
    inkLine(inked, from, from + Eigen::Vector2d(step(rng), step(rng)), 1 + i % 4);
    if (i % 2 == 0) {
      inked.renderLeftHandCamera();
    } else {
      inked.renderOverview(320, 200);
    }
  }
  // The same paper sent whole in a fresh scene.
  TwinScene whole;
  whole.resetToPose("drawing_ready");
  inked.paper().copyTo(whole.paper());
  whole.paperChanged();

  const std::vector<cv::Mat> a = threeViews(inked), b = threeViews(whole);
  const char* names[] = {"zoomed", "hand", "overview"};
  for (size_t v = 0; v < a.size(); ++v) {
    cv::imwrite(::testing::TempDir() + "/camera_render_ink_" + names[v] + ".png", a[v]);
    const PictureDifference d = difference(a[v], b[v]);
    std::cout << names[v] << " view: largest channel difference " << d.max << ", mean " << d.mean << "\n";
    // Level 0 holds the same bytes either way; a smaller level's texel
    // inside a changed rectangle is the box filter's average rounded to the
    // nearest value, where OpenGL's own mipmaps may round the other way or,
    // below a level of odd size, weigh the texels a little differently: a
    // texel differs by a level or two at most, and the filtered picture by
    // no more. The ink's own contrast is about 200 levels.
    EXPECT_LE(d.max, 3.0) << names[v];
    EXPECT_LT(d.mean, 0.05) << names[v];
  }
}

TEST(CameraRender, InkSentInARectangleAppears) {
  TwinScene scene;
  scene.resetToPose("drawing_ready");
  const cv::Mat before = scene.renderLeftHandCamera();
  // A 10 mm stroke 3 mm wide (two pixels of the usual picture) where the
  // camera's optical axis meets the sheet, 2 mm aside.
  const Eigen::Vector3d middle = opticalAxisOnTheSheet(scene) + Eigen::Vector3d(0.002, 0.002, 0.0);
  const int thickness =
      static_cast<int>(std::lround(0.003 * 1000 * scene.mjcfOptions().scene.sheet.texture_px_per_mm));
  inkLine(scene, middle.head<2>() - Eigen::Vector2d(0.005, 0), middle.head<2>() + Eigen::Vector2d(0.005, 0),
          thickness);
  const std::vector<cv::Mat> views = threeViews(scene);
  const Eigen::Vector2d pixel = expectedPixel(scene, middle);
  const cv::Point at(static_cast<int>(std::lround(pixel.x())), static_cast<int>(std::lround(pixel.y())));
  // The darkest grey around a pixel (5x5), blurred edges and rounding aside.
  auto darkest = [](const cv::Mat& image, const cv::Point& p) {
    cv::Mat grey;
    cv::cvtColor(image(cv::Rect(p.x - 2, p.y - 2, 5, 5)), grey, cv::COLOR_BGR2GRAY);
    double low = 0;
    cv::minMaxLoc(grey, &low);
    return low;
  };
  auto grey = [&](const cv::Mat& image) { return darkest(image, at); };
  std::cout << "at the stroke's middle: " << grey(before) << " before, " << grey(views[1]) << " after\n";
  EXPECT_GT(grey(before), 150.0);
  EXPECT_LT(grey(views[1]), 100.0) << "the ink does not appear in the hand camera's picture";
  // Zooming scales the picture about the principal point: look where the
  // zoom puts the stroke.
  const CameraIntrinsics& k = scene.leftHandCameraIntrinsics();
  const cv::Point zoomed_at(static_cast<int>(std::lround(k.cx + kZoom * (pixel.x() - k.cx))),
                            static_cast<int>(std::lround(k.cy + kZoom * (pixel.y() - k.cy))));
  ASSERT_TRUE(cv::Rect(2, 2, views[0].cols - 4, views[0].rows - 4).contains(zoomed_at));
  EXPECT_LT(darkest(views[0], zoomed_at), 100.0) << "the ink does not appear in the zoomed picture";
}

}  // namespace
}  // namespace baxter
