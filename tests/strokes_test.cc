// Strokes: from raster images (thinning, the skeleton graph, the thesis's
// contours), the built-in shapes, their order, the files the planner writes
// and the `baxter-draw strokes` command's answers to bad input.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "io/text_file.h"
#include "planning/shapes.h"
#include "planning/stroke_extraction.h"
#include "planning/stroke_files.h"
#include "planning/stroke_order.h"
#include "planning/stroke_plan.h"

namespace baxter {
namespace {

double pixelLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

double totalPixelLength(const RasterStrokes& raster) {
  double length = 0;
  for (const auto& path : raster.strokes_px) length += pixelLength(path);
  return length;
}

double nearestVertexDistance(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& point) {
  double best = 1e300;
  for (const Eigen::Vector2d& p : path) best = std::min(best, (p - point).norm());
  return best;
}

cv::Mat whitePage(int width = 640, int height = 480) {
  return cv::Mat(height, width, CV_8UC1, cv::Scalar(255));
}

// This process's scratch folder, removed when the tests end.
std::filesystem::path scratchRoot() {
  return std::filesystem::temp_directory_path() / ("baxter_strokes_test_" + std::to_string(::getpid()));
}

class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(scratchRoot(), ignored);
  }
};
const ::testing::Environment* const kRemoveScratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

// A scratch folder of its own for each test.
std::string scratchFolder(const std::string& name) {
  const std::filesystem::path folder = scratchRoot() / name;
  std::filesystem::create_directories(folder);
  return folder.string();
}

TEST(StrokeExtraction, RectangleImageGivesOneClosedStrokeWithItsFourCorners) {
  const std::vector<Eigen::Vector2d> corners{{50, 60}, {350, 60}, {350, 240}, {50, 240}};
  for (const int thickness : {1, 3, 5, 9}) {
    SCOPED_TRACE("line thickness " + std::to_string(thickness) + " px");
    cv::Mat image = whitePage(400, 300);
    cv::rectangle(image, cv::Point(50, 60), cv::Point(350, 240), cv::Scalar(0), thickness);
    const RasterStrokes raster = extractStrokes(image, {}, "rectangle");
    ASSERT_EQ(raster.strokes_px.size(), 1u);
    const auto& stroke = raster.strokes_px.front();
    EXPECT_EQ(stroke.front(), stroke.back()) << "closed";
    EXPECT_EQ(stroke.size(), 5u) << "four corners and the closing point";
    for (const Eigen::Vector2d& corner : corners) EXPECT_LE(nearestVertexDistance(stroke, corner), 1.0);
    // The thesis's convention for closed strokes: from the upper-left
    // corner, clockwise as seen (right along the top first).
    EXPECT_LE((stroke.front() - corners[0]).norm(), 1.0);
    EXPECT_GT(stroke[1].x() - stroke[0].x(), 200.0);
    EXPECT_NEAR(pixelLength(stroke), 2 * (300 + 180), 4.0);
  }
}

// Crossings, T-junctions and a board: 1974 px of centre line.
cv::Mat junctionDrawing(double& centre_line_length) {
  cv::Mat image = whitePage();
  const int t = 3;
  cv::line(image, {40, 80}, {280, 80}, 0, t);  // a crossing
  cv::line(image, {160, 20}, {160, 200}, 0, t);
  cv::line(image, {340, 40}, {600, 40}, 0, t);  // a T
  cv::line(image, {470, 40}, {470, 200}, 0, t);
  cv::line(image, {40, 260}, {260, 460}, 0, t);  // an X
  cv::line(image, {40, 460}, {260, 260}, 0, t);
  for (int k = 0; k < 2; ++k) {  // a board: four crossings
    cv::line(image, {380 + 80 * k, 250}, {380 + 80 * k, 470}, 0, t);
    cv::line(image, {330, 300 + 80 * k}, {610, 300 + 80 * k}, 0, t);
  }
  centre_line_length = 240 + 180 + 260 + 160 + 2 * std::hypot(220.0, 200.0) + 2 * 220 + 2 * 280;
  return image;
}

TEST(StrokeExtraction, JunctionsAndCrossingsDrawEveryLineOnce) {
  double truth = 0;
  const cv::Mat image = junctionDrawing(truth);
  const RasterStrokes raster = extractStrokes(image, {}, "junctions");
  EXPECT_NEAR(totalPixelLength(raster), truth, 0.03 * truth);
  // Pieces meeting at a crossing continue straight across it: each of the
  // ten drawn lines is one stroke.
  EXPECT_EQ(raster.strokes_px.size(), 10u);
  bool bar_whole = false;
  for (const auto& stroke : raster.strokes_px) {
    const Eigen::Vector2d a = stroke.front(), b = stroke.back();
    if (nearestVertexDistance({a, b}, {340, 40}) <= 3 && nearestVertexDistance({a, b}, {600, 40}) <= 3)
      bar_whole = true;
  }
  EXPECT_TRUE(bar_whole) << "the bar of the T is one stroke, the stem another";
}

TEST(StrokeExtraction, ThesisContoursDrawOpenLinesThereAndBack) {
  // The known behaviour of findContours on a one-pixel skeleton (OpenCV
  // issue 23193) that the default tracing avoids.
  double truth = 0;
  const cv::Mat image = junctionDrawing(truth);
  StrokeExtractionConfig config;
  config.tracing = StrokeTracing::kThesisContours;
  const RasterStrokes raster = extractStrokes(image, config, "junctions");
  EXPECT_GT(totalPixelLength(raster), 1.8 * truth);
}

TEST(StrokeExtraction, OpenLineIsOneStrokeNotALoop) {
  cv::Mat image = whitePage(400, 300);
  const std::vector<cv::Point> zigzag{{40, 250}, {120, 60}, {200, 250}, {280, 60}, {360, 250}};
  cv::polylines(image, zigzag, false, cv::Scalar(0), 4);
  double truth = 0;
  for (size_t i = 1; i < zigzag.size(); ++i) truth += cv::norm(zigzag[i] - zigzag[i - 1]);
  for (const StrokeTracing tracing : {StrokeTracing::kSkeletonGraph}) {
    StrokeExtractionConfig config;
    config.tracing = tracing;
    const RasterStrokes raster = extractStrokes(image, config, "zigzag");
    ASSERT_EQ(raster.strokes_px.size(), 1u);
    const auto& stroke = raster.strokes_px.front();
    EXPECT_GT((stroke.front() - stroke.back()).norm(), 300.0) << "not a loop";
    EXPECT_NEAR(pixelLength(stroke), truth, 0.03 * truth);
    EXPECT_LE(nearestVertexDistance({stroke.front()}, {40, 250}), 4.0);
    EXPECT_LE(nearestVertexDistance({stroke.back()}, {360, 250}), 4.0);
    // The sharp tops of the zigzag stay vertices, where the centre lines meet.
    EXPECT_LE(nearestVertexDistance(stroke, {120, 60}), 1.5);
    EXPECT_LE(nearestVertexDistance(stroke, {280, 60}), 1.5);
  }
}

TEST(StrokeExtraction, CirclesStayRound) {
  for (const auto& [radius, thickness] : std::vector<std::pair<int, int>>{{45, 3}, {100, 5}, {30, 1}}) {
    SCOPED_TRACE("radius " + std::to_string(radius) + " px, thickness " + std::to_string(thickness));
    cv::Mat image = whitePage(300, 300);
    cv::circle(image, {150, 150}, radius, 0, thickness);
    const RasterStrokes raster = extractStrokes(image, {}, "circle");
    ASSERT_EQ(raster.strokes_px.size(), 1u);
    const auto& stroke = raster.strokes_px.front();
    EXPECT_EQ(stroke.front(), stroke.back());
    double worst = 0;
    for (const Eigen::Vector2d& p : stroke) {
      worst = std::max(worst, std::abs((p - Eigen::Vector2d(150, 150)).norm() - radius));
    }
    EXPECT_LE(worst, 1.0);
    // Chords within half a pixel of a small circle fall short of its length.
    EXPECT_NEAR(pixelLength(stroke), 2 * M_PI * radius, 0.025 * 2 * M_PI * radius);
  }
}

TEST(StrokeExtraction, CurvesCrossingStayCurves) {
  // Two ellipses crossing twice: four arcs between two junctions, each
  // drawn once; the tight ends of the ellipses stay round.
  cv::Mat image = whitePage(300, 160);
  cv::ellipse(image, {130, 80}, {40, 25}, 0, 0, 360, 0, 3);
  cv::ellipse(image, {170, 80}, {40, 25}, 0, 0, 360, 0, 3);
  const RasterStrokes raster = extractStrokes(image, {}, "ellipses");
  auto offEllipse = [](const Eigen::Vector2d& p, double cx) {
    // Distance from the nearer ellipse, sampled finely.
    double best = 1e300;
    for (int i = 0; i < 3600; ++i) {
      const double a = i * M_PI / 1800;
      best = std::min(best, (p - Eigen::Vector2d(cx + 40 * std::cos(a), 80 + 25 * std::sin(a))).norm());
    }
    return best;
  };
  double worst = 0;
  for (const auto& stroke : raster.strokes_px) {
    for (const Eigen::Vector2d& p : stroke)
      worst = std::max(worst, std::min(offEllipse(p, 130), offEllipse(p, 170)));
  }
  EXPECT_LE(worst, 1.5);
  EXPECT_LE(raster.strokes_px.size(), 3u);
  const double truth = 2 * M_PI * (3 * (40 + 25) - std::sqrt((3 * 40 + 25) * (40 + 3 * 25.0)));  // Ramanujan
  EXPECT_NEAR(totalPixelLength(raster), truth, 0.03 * truth);
}

TEST(StrokeExtraction, ThinningSpursAreDropped) {
  // A thick L: the medial axis has a branch into the outer corner; and a
  // tick too short to be a line of its own.
  cv::Mat image = whitePage(400, 300);
  cv::line(image, {60, 50}, {60, 250}, 0, 15);
  cv::line(image, {60, 250}, {340, 250}, 0, 15);
  cv::line(image, {200, 250}, {200, 244}, 0, 15);
  const RasterStrokes raster = extractStrokes(image, {}, "thick L");
  ASSERT_EQ(raster.strokes_px.size(), 1u);
  EXPECT_LE(nearestVertexDistance(raster.strokes_px.front(), {60, 250}), 1.5) << "the corner";
  EXPECT_GT(raster.line_width_px, 13.0);
  EXPECT_LT(raster.line_width_px, 18.0);
}

TEST(StrokeExtraction, ColourAndTransparentImages) {
  cv::Mat colour(200, 300, CV_8UC4, cv::Scalar(0, 0, 0, 0));  // black but fully transparent
  cv::line(colour, {20, 100}, {280, 100}, cv::Scalar(40, 0, 0, 255), 3);
  const RasterStrokes raster = extractStrokes(colour, {}, "transparent");
  ASSERT_EQ(raster.strokes_px.size(), 1u) << "transparent pixels are white paper";
  EXPECT_NEAR(pixelLength(raster.strokes_px.front()), 260, 5);
}

TEST(StrokeExtraction, PixelsToSheetFollowEquationTen) {
  RasterStrokes raster;
  raster.image_size = cv::Size(201, 101);
  raster.strokes_px = {{{100, 50}, {200, 100}}};
  const std::vector<Stroke> strokes = pixelStrokesToSheet(raster, 0.0005, {0.01, -0.02});
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_NEAR((strokes[0].points[0] - Eigen::Vector2d(0.01, -0.02)).norm(), 0, 1e-12) << "image centre";
  EXPECT_NEAR((strokes[0].points[1] - Eigen::Vector2d(0.01 + 0.05, -0.02 + 0.025)).norm(), 0, 1e-12);
}

TEST(StrokeExtraction, FitIntoASizeKeepsTheAspect) {
  const std::vector<Stroke> strokes{{{{0, 0}, {4, 0}, {4, 1}}}};
  const std::vector<Stroke> fitted = fitStrokes(strokes, {0.2, 0.1}, {0.03, 0.04});
  const StrokeBounds bounds = strokeBounds(fitted);
  EXPECT_NEAR(bounds.size().x(), 0.2, 1e-12);
  EXPECT_NEAR(bounds.size().y(), 0.05, 1e-12);
  EXPECT_NEAR((bounds.centre() - Eigen::Vector2d(0.03, 0.04)).norm(), 0, 1e-12);
  const std::vector<Stroke> tall = fitStrokes(strokes, {0.2, 0.02}, {0, 0});
  EXPECT_NEAR(strokeBounds(tall).size().y(), 0.02, 1e-12);
}

TEST(StrokeExtraction, BadImagesSayWhatIsWrong) {
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { extractStrokes(cv::Mat(), {}, "blank.png"); }).find("blank.png: the image is empty"),
            std::string::npos);
  EXPECT_NE(message([] {
              extractStrokes(whitePage(), {}, "white.png");
            }).find("white.png: no pixel is darker than the threshold 70"),
            std::string::npos);
  const std::string folder = scratchFolder("bad_images");
  const std::string text = folder + "/notes.png", empty = folder + "/empty.png";
  writeTextFileAtomically(text, "not a picture at all\n");
  writeTextFileAtomically(empty, "");
  EXPECT_NE(message([&] { extractStrokesFromFile(text, {}); }).find(text + ": not an image"),
            std::string::npos);
  EXPECT_NE(message([&] { extractStrokesFromFile(empty, {}); }).find(empty + ": the image file is empty"),
            std::string::npos);
  EXPECT_NE(message([&] { extractStrokesFromFile(folder + "/missing.png", {}); }).find("no such file"),
            std::string::npos);
  EXPECT_NE(message([] {
              cv::Mat image = whitePage();
              cv::line(image, {10, 10}, {100, 10}, 0, 3);
              StrokeExtractionConfig config;
              config.threshold = 300;
              extractStrokes(image, config, "line.png");
            }).find("line.png: the threshold must be a grey level in 0..255, not 300"),
            std::string::npos);
}

TEST(StrokeExtraction, LargeImagesAreReducedAndKeepThinLines) {
  cv::Mat image = whitePage(3000, 2400);
  cv::line(image, {100, 1200}, {2900, 1200}, 0, 1);  // one pixel wide
  cv::circle(image, {1500, 600}, 400, 0, 1);
  StrokeExtractionConfig config;
  config.max_image_pixels = 1000L * 1000L;
  const RasterStrokes raster = extractStrokes(image, config, "large.png");
  EXPECT_TRUE(raster.downscaled());
  EXPECT_LE(static_cast<long>(raster.processed_size.area()), config.max_image_pixels);
  EXPECT_EQ(raster.image_size, image.size());
  ASSERT_EQ(raster.strokes_px.size(), 2u);
  // Back in the input's pixels, within the reduction's resolution.
  const double cell = static_cast<double>(image.cols) / raster.processed_size.width;
  bool line_found = false, circle_found = false;
  for (const auto& stroke : raster.strokes_px) {
    if (stroke.front() == stroke.back()) {
      circle_found = true;
      for (const Eigen::Vector2d& p : stroke)
        EXPECT_NEAR((p - Eigen::Vector2d(1500, 600)).norm(), 400, 2 * cell);
    } else {
      line_found = true;
      EXPECT_NEAR(pixelLength(stroke), 2800, 3 * cell);
      EXPECT_NEAR(stroke.front().y(), 1200, cell);
    }
  }
  EXPECT_TRUE(line_found && circle_found);
}

std::string errorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(StrokeExtraction, OnlyTheFormatsDrawingsComeInAreDecoded) {
  // A line on white in each accepted format decodes to the same strokes.
  cv::Mat page(200, 300, CV_8UC1, cv::Scalar(255));
  cv::line(page, {40, 100}, {260, 100}, cv::Scalar(0), 5);
  for (const char* extension : {".png", ".jpg", ".bmp", ".tiff", ".pgm", ".webp"}) {
    std::vector<unsigned char> bytes;
    ASSERT_TRUE(cv::imencode(extension, page, bytes)) << extension;
    EXPECT_EQ(extractStrokesFromBytes(bytes, {}, extension).strokes_px.size(), 1u) << extension;
  }
  // DICOM (GDCM crashed on a fuzzed one), and other formats OpenCV links,
  // are refused before any decoder sees them.
  std::vector<unsigned char> dicom(128, 0);
  for (const char c : std::string("DICM")) dicom.push_back(static_cast<unsigned char>(c));
  EXPECT_EQ(errorOf([&] { extractStrokesFromBytes(dicom, {}, "scan.dcm"); }),
            "scan.dcm: not an image OpenCV can decode (PNG, JPEG, BMP, TIFF, PNM or WebP)");
  std::vector<unsigned char> radiance;
  for (const char c : std::string("#?RADIANCE\n")) radiance.push_back(static_cast<unsigned char>(c));
  EXPECT_EQ(errorOf([&] { extractStrokesFromBytes(radiance, {}, "light.hdr"); }),
            "light.hdr: not an image OpenCV can decode (PNG, JPEG, BMP, TIFF, PNM or WebP)");
}

TEST(StrokeExtraction, ImagesTooLargeOrNotLineDrawingsAreRefused) {
  EXPECT_EQ(errorOf([] { extractStrokes(cv::Mat(10, 8001, CV_8UC1, cv::Scalar(255)), {}, "wide.png"); }),
            "wide.png: the image of 8001 x 10 px is larger than 8000 px a side or 40 Mpx; reduce it first");
  // Before decoding: a PNG header that claims 100,000 x 100,000 pixels.
  std::vector<unsigned char> png{0x89, 'P', 'N', 'G',  '\r', '\n', 0x1A, '\n', 0,    0, 0, 13, 'I', 'H', 'D',
                                 'R',  0,   1,   0x86, 0xA0, 0,    1,    0x86, 0xA0, 8, 0, 0,  0,   0};
  EXPECT_EQ(
      errorOf([&] { extractStrokesFromBytes(png, {}, "huge.png"); }),
      "huge.png: the image of 100000 x 100000 px is larger than 8000 px a side or 40 Mpx; reduce it first");
  // All black would become one line around the page.
  EXPECT_EQ(errorOf([] { extractStrokes(cv::Mat(300, 400, CV_8UC1, cv::Scalar(0)), {}, "black.png"); }),
            "black.png: 100 % of the image is darker than the threshold (at most 50 %): this is not a line "
            "drawing");
  StrokeExtractionConfig nan_spur;
  nan_spur.spur_length_px = std::nan("");
  cv::Mat line = whitePage();
  cv::line(line, {10, 10}, {100, 10}, 0, 3);
  EXPECT_EQ(
      errorOf([&] { extractStrokes(line, nan_spur, "line.png"); }).rfind("line.png: spur_length_px must", 0),
      0u);
}

TEST(StrokePlan, NoiseAndFoldersAndFifosAreRefused) {
  const std::string folder = scratchFolder("plan_inputs");
  // Noise: a photograph's grain becomes thousands of strokes and hours of
  // drawing; refused after tracing, before ordering and timing.
  cv::Mat noise(700, 1000, CV_8UC1);
  cv::randu(noise, 0, 256);
  const std::string noise_path = folder + "/noise.png";
  ASSERT_TRUE(cv::imwrite(noise_path, noise));
  const std::string noisy = errorOf([&] { planStrokes(noise_path, {}); });
  EXPECT_EQ(noisy.rfind(noise_path + ": ", 0), 0u) << noisy;
  EXPECT_NE(noisy.find(" strokes are more than the 5000 a line drawing needs (a photograph or noise?); "
                       "allow_long_plans (strokes --allow-long) plans it anyway"),
            std::string::npos)
      << noisy;
  std::filesystem::create_directories(folder + "/drawing.png");
  EXPECT_EQ(errorOf([&] { planStrokes(folder + "/drawing.png", {}); }),
            folder + "/drawing.png: is a folder, not a image file");
  std::filesystem::create_directories(folder + "/drawing.svg");
  EXPECT_EQ(errorOf([&] { planStrokes(folder + "/drawing.svg", {}); }),
            folder + "/drawing.svg: is a folder, not a SVG drawing file");
  // A FIFO would block the reader until someone writes to it.
  const std::string fifo = folder + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { planStrokes(fifo, {}); }).rfind(fifo + ": is not a regular file", 0), 0u);
  const std::string svg_fifo = folder + "/fifo.svg";
  ASSERT_EQ(::mkfifo(svg_fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf([&] { planStrokes(svg_fifo, {}); }).rfind(svg_fifo + ": is not a regular file", 0), 0u);
}

TEST(StrokePlan, DrawingsMustLieOnTheSheet) {
  EXPECT_EQ(
      errorOf([] { planStrokes("shape:circle:1000", {}); }),
      "shape:circle:1000: the drawing (1000.0 x 1000.0 mm) is larger than the sheet (420.0 x 297.0 mm); "
      "give a smaller size");
  StrokePlanConfig off;
  off.centre = {0.2, 0.0};
  EXPECT_EQ(
      errorOf([&] { planStrokes("shape:circle:100", off); }),
      "shape:circle:100: the drawing (100.0 x 100.0 mm, (150.0, -50.0) mm to (250.0, 50.0) mm) reaches off "
      "the sheet (420.0 x 297.0 mm, (-210.0, -148.5) mm to (210.0, 148.5) mm); move its centre");
  // An SVG at its own size: a circle of 100,000 CSS pixels (26 m) would
  // once have been timed into gigabytes of samples.
  const std::string path = scratchFolder("sheet") + "/big.svg";
  writeTextFileAtomically(
      path, "<svg xmlns=\"http://www.w3.org/2000/svg\"><circle cx=\"0\" cy=\"0\" r=\"1e5\"/></svg>");
  EXPECT_EQ(errorOf([&] { planStrokes(path, {}); }),
            path +
                ": the drawing (52916.7 x 52916.7 mm) is larger than the sheet (420.0 x 297.0 mm); give a "
                "smaller size");
  // The thesis's shapes fit.
  for (const std::string shape :
       {"shape:rectangle", "shape:rectangle:210x210", "shape:smiley", "shape:board"}) {
    EXPECT_NO_THROW(planStrokes(shape, {})) << shape;
  }
}

TEST(StrokePlan, NumbersAreCheckedWhereTheyAreRead) {
  StrokePlanConfig centre;
  centre.centre = {std::nan(""), 0.0};
  EXPECT_EQ(errorOf([&] { planStrokes("shape:smiley", centre); }),
            "shape:smiley: the centre must be within 1000 mm of the sheet's, not (nan, 0.0) mm");
  StrokePlanConfig scale;
  scale.metres_per_pixel = 1e305;
  EXPECT_EQ(
      errorOf([&] { planStrokes("drawing.png", scale); }),
      "drawing.png: the scale must be a positive number of at most 1 m per pixel, not 1e+305 m per pixel");
  StrokePlanConfig fit;
  fit.fit_size = {std::numeric_limits<double>::infinity(), 0.0};
  EXPECT_EQ(errorOf([&] { planStrokes("drawing.svg", fit); }),
            "drawing.svg: the size to fit must be between 0 and 10000 mm, not inf x 0.0 mm");
  StrokePlanConfig tolerance;
  tolerance.svg_tolerance = 0.0;
  EXPECT_EQ(errorOf([&] { planStrokes("drawing.svg", tolerance); }),
            "drawing.svg: the SVG tolerance must be between 0.001 and 10 mm, not 0 mm");
  StrokePlanConfig speed;
  speed.timing.max_drawing_speed = std::nan("");
  EXPECT_EQ(errorOf([&] { planStrokes("shape:smiley", speed); }),
            "stroke timing: max_drawing_speed must be positive, not nan");
}

TEST(StrokePlan, LongPlansAreRefusedUnlessAllowed) {
  StrokePlanConfig few;
  few.max_strokes = 3;
  EXPECT_EQ(errorOf([&] { planStrokes("shape:smiley", few); }),
            "shape:smiley: 4 strokes are more than the 3 a line drawing needs (a photograph or noise?); "
            "allow_long_plans (strokes --allow-long) plans it anyway");
  few.allow_long_plans = true;
  EXPECT_EQ(planStrokes("shape:smiley", few).strokes.size(), 4u);
  StrokePlanConfig quick;
  quick.max_plan_duration = 10.0;  // s; the smiley takes 27 s
  EXPECT_EQ(
      errorOf([&] { planStrokes("shape:smiley", quick); }),
      "shape:smiley: the drawing would take at least 19 s (4 strokes, 873.3 mm pen down), more than the "
      "10 s allowed; allow_long_plans (strokes --allow-long) plans it anyway");
  quick.allow_long_plans = true;
  EXPECT_GT(planStrokes("shape:smiley", quick).figures.duration, 20.0);
  // The estimate is a lower bound; the timed duration is held to it too.
  quick.allow_long_plans = false;
  quick.max_plan_duration = 24.0;
  EXPECT_NE(errorOf([&] { planStrokes("shape:smiley", quick); }).find("the drawing would take 27 s"),
            std::string::npos);
}

TEST(StrokeShapes, RectangleFromTheUpperLeftCornerClockwise) {
  const std::vector<Stroke> strokes = rectangleShape(0.30, 0.15, {0.01, 0.02});
  ASSERT_EQ(strokes.size(), 1u);
  const auto& p = strokes[0].points;
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], Eigen::Vector2d(0.01 - 0.15, 0.02 - 0.075));  // upper left (y down)
  EXPECT_EQ(p[1], Eigen::Vector2d(0.01 + 0.15, 0.02 - 0.075));  // then right along the top
  EXPECT_EQ(p[2], Eigen::Vector2d(0.01 + 0.15, 0.02 + 0.075));
  EXPECT_EQ(p[4], p[0]);
  EXPECT_NEAR(strokeLength(strokes[0]), 0.90, 1e-12);
}

TEST(StrokeShapes, CircleFromItsLeftmostPointClockwise) {
  const std::vector<Stroke> strokes = circleShape(0.10, {0.02, 0.0}, 1e-5);
  ASSERT_EQ(strokes.size(), 1u);
  const auto& p = strokes[0].points;
  EXPECT_NEAR((p.front() - Eigen::Vector2d(-0.03, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(p.front(), p.back());
  EXPECT_LT(p[1].y(), 0.0) << "up first: clockwise as seen with y down";
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((p[i] - Eigen::Vector2d(0.02, 0)).norm(), 0.05, 1e-12);
    if (i > 0) {  // chord sagitta within the tolerance
      EXPECT_LE(0.05 - ((p[i] + p[i - 1]) / 2 - Eigen::Vector2d(0.02, 0)).norm(), 1e-5);
    }
  }
}

TEST(StrokeShapes, BoardVerticalsThenHorizontalsTopToBottomLeftToRight) {
  TicTacToeBoard board;
  board.size = 0.15;
  const std::vector<Stroke> strokes = boardShape(board);
  ASSERT_EQ(strokes.size(), 4u);
  const double s = 0.15;
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> expected{{{-s / 6, -s / 2}, {-s / 6, s / 2}},
                                                                          {{s / 6, -s / 2}, {s / 6, s / 2}},
                                                                          {{-s / 2, -s / 6}, {s / 2, -s / 6}},
                                                                          {{-s / 2, s / 6}, {s / 2, s / 6}}};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR((strokes[i].points.front() - expected[i].first).norm(), 0, 1e-15) << i;
    EXPECT_NEAR((strokes[i].points.back() - expected[i].second).norm(), 0, 1e-15) << i;
  }
  EXPECT_NEAR((board.cellCentre(0, 2) - Eigen::Vector2d(0.05, -0.05)).norm(), 0, 1e-15);
}

TEST(StrokeShapes, SmileyFaceEyesMouth) {
  const std::vector<Stroke> strokes = smileyShape(0.20);
  ASSERT_EQ(strokes.size(), 4u);
  EXPECT_TRUE(isClosed(strokes[0]));
  EXPECT_NEAR(strokeLength(strokes[0]), M_PI * 0.20, 2e-4 * M_PI * 0.20);
  for (int eye = 1; eye <= 2; ++eye) {
    EXPECT_FALSE(isClosed(strokes[eye]));
    EXPECT_LT(strokes[eye].points.front().x(), strokes[eye].points.back().x()) << "left to right";
    // Chords are a little shorter than the arc they stand for.
    EXPECT_NEAR(strokeLength(strokes[eye]), M_PI * 0.014, 3e-5) << "a half circle";
  }
  EXPECT_LT(strokes[1].points.front().x(), strokes[2].points.front().x()) << "left eye first";
  const Stroke& mouth = strokes[3];
  EXPECT_GT(mouth.points[mouth.points.size() / 2].y(), mouth.points.front().y()) << "through the bottom";
  EXPECT_NEAR(strokeLength(mouth), M_PI * 0.05, 3e-5);
}

TEST(StrokeShapes, SpecsAndTheirErrors) {
  EXPECT_NEAR(strokeLength(shapeFromSpec("shape:rectangle:300x150")[0]), 0.9, 1e-12);
  EXPECT_NEAR(strokeLength(shapeFromSpec("shape:rectangle")[0]), 0.9, 1e-12);
  EXPECT_NEAR(strokeLength(shapeFromSpec("shape:circle:100")[0]), M_PI * 0.1, 2e-4 * M_PI * 0.1);
  EXPECT_EQ(shapeFromSpec("shape:board:120").size(), 4u);
  EXPECT_EQ(shapeFromSpec("shape:smiley").size(), 4u);
  const std::vector<Stroke> cross = shapeFromSpec("shape:cross:40", {0.01, 0.0});
  ASSERT_EQ(cross.size(), 2u);
  EXPECT_NEAR((cross[0].points.front() - Eigen::Vector2d(-0.01, -0.02)).norm(), 0, 1e-15)
      << "upper left first";
  const std::vector<Stroke> mark = shapeFromSpec("shape:circle-mark@1,3");
  EXPECT_NEAR((strokeBounds(mark).centre() - Eigen::Vector2d(0.05, -0.05)).norm(), 0, 1e-6);
  EXPECT_NEAR(strokeBounds(mark).size().x(), 0.03, 1e-6);
  EXPECT_EQ(shapeFromSpec("shape:circle_mark:30").size(), 1u);
  for (const std::string bad :
       {"shape:rectangle:300", "shape:circle:-5", "shape:circle:abc", "shape:star", "shape:cross@4,1",
        "shape:board@1,1", "shape:circle:1e308", "shape:circle:1e7", "shape:smiley:inf",
        "shape:rectangle:nanx10", "shape:rectangle:infx10", "shape:board:nan"}) {
    try {
      shapeFromSpec(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(StrokeOrder, ShortensPenUpTravelOnTwentyStrokes) {
  // Twenty short strokes on a 5 x 4 grid, in a shuffled order and random
  // directions.
  std::mt19937 rng(7);
  std::vector<Stroke> strokes;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 5; ++column) {
      const Eigen::Vector2d at(0.05 * column, 0.05 * row);
      strokes.push_back({{at, at + Eigen::Vector2d(0.02, 0.01)}});
    }
  }
  std::shuffle(strokes.begin(), strokes.end(), rng);
  for (Stroke& stroke : strokes) {
    if (rng() % 2) stroke = reversed(stroke);
  }
  const OrderedStrokes ordered = orderStrokes(strokes);
  EXPECT_NEAR(ordered.pen_up_before, penUpTravel(strokes), 1e-12);
  EXPECT_NEAR(ordered.pen_up_after, penUpTravel(ordered.strokes), 1e-12);
  EXPECT_LT(ordered.pen_up_after, 0.5 * ordered.pen_up_before);
  // A serpentine through the grid needs 19 hops of about 3-5 cm at best.
  EXPECT_LT(ordered.pen_up_after, 19 * 0.055);
  std::printf("pen-up travel on 20 strokes: %.1f mm in the input order, %.1f mm ordered\n",
              ordered.pen_up_before * 1000, ordered.pen_up_after * 1000);
  // The same strokes, each whole, in one direction or the other.
  ASSERT_EQ(ordered.strokes.size(), strokes.size());
  std::vector<bool> matched(strokes.size(), false);
  for (const Stroke& stroke : ordered.strokes) {
    bool found = false;
    for (size_t i = 0; i < strokes.size() && !found; ++i) {
      if (matched[i]) continue;
      if (stroke.points == strokes[i].points || stroke.points == reversed(strokes[i]).points) {
        matched[i] = found = true;
      }
    }
    EXPECT_TRUE(found);
  }
  EXPECT_NEAR(penDownLength(ordered.strokes), penDownLength(strokes), 1e-12);
}

TEST(StrokeOrder, ClosedStrokesAreEnteredAtTheirNearestVertex) {
  std::vector<Stroke> strokes = rectangleShape(0.1, 0.1, {0.0, 0.0});
  strokes.push_back({{{0.06, 0.05}, {0.2, 0.05}}});  // starts beside the lower-right corner
  strokes.insert(strokes.begin(), Stroke{{{-0.3, 0.05}, {0.05, 0.05}}});
  const OrderedStrokes ordered = orderStrokes(strokes, {Eigen::Vector2d(-0.3, 0.05), true, 30});
  ASSERT_EQ(ordered.strokes.size(), 3u);
  EXPECT_NEAR(ordered.pen_up_after, 0.0 + 0.01, 1e-12);
  EXPECT_TRUE(isClosed(ordered.strokes[1]));
  EXPECT_EQ(ordered.strokes[1].points.front(), Eigen::Vector2d(0.05, 0.05));
  EXPECT_NEAR(strokeLength(ordered.strokes[1]), 0.4, 1e-12);
}

// The order as the planner first chose it, by a scan of every stroke at
// every step and 2-opt over every run: what the grid and the bounded 2-opt
// must reproduce exactly on drawings of up to a thousand strokes.
std::vector<Stroke> scannedOrder(const std::vector<Stroke>& strokes) {
  Eigen::Vector2d pen = strokeBounds(strokes).min;
  std::vector<bool> drawn(strokes.size(), false);
  std::vector<Stroke> order;
  for (size_t count = 0; count < strokes.size(); ++count) {
    double best = std::numeric_limits<double>::infinity();
    size_t best_stroke = 0, best_vertex = 0;
    bool best_reversed = false;
    for (size_t s = 0; s < strokes.size(); ++s) {
      if (drawn[s]) continue;
      const auto& points = strokes[s].points;
      if (isClosed(strokes[s])) {
        for (size_t k = 0; k + 1 < points.size(); ++k) {
          const double d = (points[k] - pen).squaredNorm();
          if (d < best) best = d, best_stroke = s, best_vertex = k, best_reversed = false;
        }
        continue;
      }
      const double to_start = (points.front() - pen).squaredNorm();
      const double to_end = (points.back() - pen).squaredNorm();
      if (to_start < best) best = to_start, best_stroke = s, best_vertex = 0, best_reversed = false;
      if (to_end < best) best = to_end, best_stroke = s, best_vertex = 0, best_reversed = true;
    }
    drawn[best_stroke] = true;
    Stroke chosen = strokes[best_stroke];
    if (best_reversed) {
      chosen = reversed(chosen);
    } else if (best_vertex > 0) {
      const size_t ring = chosen.points.size() - 1;
      Stroke rotated;
      for (size_t i = 0; i < ring; ++i) rotated.points.push_back(chosen.points[(best_vertex + i) % ring]);
      rotated.points.push_back(rotated.points.front());
      chosen = rotated;
    }
    order.push_back(chosen);
    pen = order.back().points.back();
  }
  const size_t n = order.size();
  auto first = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.front(); };
  auto last = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.back(); };
  for (int pass = 0; pass < 30; ++pass) {
    bool improved = false;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i; j < n; ++j) {
        double before = 0, after = 0;
        if (i > 0) {
          before += (first(i) - last(i - 1)).norm();
          after += (last(j) - last(i - 1)).norm();
        }
        if (j + 1 < n) {
          before += (first(j + 1) - last(j)).norm();
          after += (first(j + 1) - first(i)).norm();
        }
        if (after < before - 1e-12) {
          std::reverse(order.begin() + i, order.begin() + j + 1);
          for (size_t k = i; k <= j; ++k) {
            if (!isClosed(order[k])) std::reverse(order[k].points.begin(), order[k].points.end());
          }
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  if (penUpTravel(order) > penUpTravel(strokes)) order = strokes;
  return order;
}

TEST(StrokeOrder, SmallDrawingsKeepTheScannedOrderExactly) {
  // Random drawings of 2 to 600 strokes on a coarse lattice, so that many
  // ways in are equally near: open lines, closed squares, single points.
  std::mt19937 rng(11);
  for (const int count : {2, 3, 7, 20, 60, 200, 600}) {
    std::uniform_int_distribution<int> cell(0, count < 20 ? 4 : 30), kind(0, 5);
    std::vector<Stroke> strokes;
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d at(0.01 * cell(rng), 0.01 * cell(rng));
      const int k = kind(rng);
      if (k == 0) {
        strokes.push_back({{at, at + Eigen::Vector2d(0.01, 0), at + Eigen::Vector2d(0.01, 0.01), at}});
      } else if (k == 1) {
        strokes.push_back({{at}});
      } else {
        strokes.push_back({{at, at + Eigen::Vector2d(0.01 * (k - 3), 0.01)}});
      }
    }
    const std::vector<Stroke> expected = scannedOrder(strokes);
    const OrderedStrokes ordered = orderStrokes(strokes);
    ASSERT_EQ(ordered.strokes.size(), expected.size()) << count;
    for (size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(ordered.strokes[i].points, expected[i].points) << count << " strokes, stroke " << i;
    }
  }
}

TEST(StrokeOrder, TwentyThousandStrokesOrderQuickly) {
  // 20,000 short strokes scattered over a 400 x 280 mm page, as a large SVG
  // of separate paths gives them: the nearest-neighbour search in a grid
  // and 2-opt within bounded work take well under a second.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.2, 0.2), y(-0.14, 0.14), d(-0.002, 0.002);
  std::vector<Stroke> strokes;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d at(x(rng), y(rng));
    strokes.push_back({{at, at + Eigen::Vector2d(d(rng), d(rng))}});
  }
  const auto start = std::chrono::steady_clock::now();
  const OrderedStrokes ordered = orderStrokes(strokes);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("ordering 20,000 strokes: %.2f s, pen-up travel %.1f m in the input order, %.1f m ordered\n",
              seconds, ordered.pen_up_before, ordered.pen_up_after);
  ASSERT_EQ(ordered.strokes.size(), strokes.size());
  EXPECT_LE(ordered.pen_up_after, ordered.pen_up_before);
  // Nearest neighbour on n uniform points travels about 0.92 sqrt(n A);
  // random order about 0.52 sqrt(A) per hop.
  EXPECT_LT(ordered.pen_up_after, 0.1 * ordered.pen_up_before);
  // Every stroke once, in one direction or the other.
  std::map<std::pair<double, double>, int> ends;
  for (const Stroke& stroke : strokes) {
    const Eigen::Vector2d& a = stroke.points.front();
    const Eigen::Vector2d& b = stroke.points.back();
    ++ends[std::min(std::make_pair(a.x(), a.y()), std::make_pair(b.x(), b.y()))];
  }
  for (const Stroke& stroke : ordered.strokes) {
    ASSERT_EQ(stroke.points.size(), 2u);
    const Eigen::Vector2d& a = stroke.points.front();
    const Eigen::Vector2d& b = stroke.points.back();
    EXPECT_EQ(--ends[std::min(std::make_pair(a.x(), a.y()), std::make_pair(b.x(), b.y()))], 0);
  }
  EXPECT_NEAR(penDownLength(ordered.strokes), penDownLength(strokes), 1e-9);
}

TEST(StrokeFiles, JsonRoundTripInMillimetres) {
  const std::vector<Stroke> strokes = smileyShape(0.2, {0.01, -0.02});
  const std::string text = strokesJson(strokes);
  EXPECT_EQ(text.rfind("{\"strokes\":[{\"points\":[[", 0), 0u);
  const std::vector<Stroke> back = strokesFromJson(text, "strokes.json");
  ASSERT_EQ(back.size(), strokes.size());
  for (size_t i = 0; i < strokes.size(); ++i) {
    ASSERT_EQ(back[i].points.size(), strokes[i].points.size());
    for (size_t k = 0; k < strokes[i].points.size(); ++k) {
      EXPECT_NEAR((back[i].points[k] - strokes[i].points[k]).norm(), 0, 1e-6);
    }
  }
  EXPECT_NEAR(back[0].points[0].x(), 0.01 - 0.1, 1e-9) << "millimetres, sheet frame";
  try {
    strokesFromJson(R"({"strokes": [{"points": [[1, 2], [3]]}]})", "bad.json");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "bad.json: strokes[0].points holds [3], not [x_mm, y_mm]");
  }
}

TEST(StrokeFiles, JsonNeverHoldsNull) {
  const std::vector<Stroke> strokes{{{{0.0, 0.0}, {std::nan(""), 0.01}}}};
  EXPECT_EQ(errorOf([&] { strokesJson(strokes); }), "strokes.json: a point is not a finite number");
}

TEST(StrokeFiles, PreviewShowsPenDownAndPenUp) {
  PenTrajectory trajectory;
  auto sample = [](double x, double y, double z, bool drawing) {
    PenSample s;
    s.position = {x, y, z};
    s.drawing = drawing;
    return s;
  };
  trajectory.samples = {sample(-0.1, 0, -0.05, false), sample(-0.1, 0, 0, true), sample(0.1, 0, 0, true),
                        sample(0.1, 0, -0.05, false), sample(0.1, 0.05, -0.05, false)};
  SheetConfig sheet;
  const cv::Mat image = renderPreview(trajectory, sheet, 2.0);
  EXPECT_EQ(image.cols, 840);
  EXPECT_EQ(image.rows, 594);
  const cv::Vec3b down = image.at<cv::Vec3b>(297, 420), up = image.at<cv::Vec3b>(297 + 50, 620);
  EXPECT_GT(down[0], down[2]) << "pen down in blue";
  EXPECT_GT(up[2], up[0]) << "pen up in orange";
  EXPECT_EQ(image.at<cv::Vec3b>(100, 420), cv::Vec3b(255, 255, 255)) << "white paper";
}

// The program beside this test's executable, when it was built.
std::string drawProgram() {
  char self[4096] = {0};
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  const std::filesystem::path program =
      std::filesystem::path(std::string(self, n)).parent_path() / "baxter-draw";
  return std::filesystem::exists(program) ? program.string() : "";
}

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr
};

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST(StrokeCommand, BadInputGivesOneLineAndAFailure) {
  const std::string program = drawProgram();
  if (program.empty()) GTEST_SKIP() << "baxter-draw is not built (no MuJoCo backend)";
  const std::string folder = scratchFolder("command");
  const std::string text = folder + "/drawing.png", white = folder + "/white.png",
                    svg = folder + "/empty.svg";
  writeTextFileAtomically(text, "hello\n");
  cv::imwrite(white, whitePage());
  writeTextFileAtomically(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\"><text>hi</text></svg>");
  const std::vector<std::pair<std::string, std::string>> cases{
      {text, text + ": not an image OpenCV can decode"},
      {white, white + ": no pixel is darker than the threshold 70"},
      {svg, svg + ": the SVG has no path or shape to draw"},
      {folder + "/missing.png", folder + "/missing.png: cannot read the image (no such file)"},
      {"shape:hexagon", "shape:hexagon: no shape called \"hexagon\""}};
  for (const auto& [input, expected] : cases) {
    const CommandResult result = runCommand(program + " strokes '" + input + "' --out '" + folder + "/out'");
    EXPECT_NE(result.status, 0) << input;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
    EXPECT_NE(result.output.find("baxter-draw: " + expected), std::string::npos) << result.output;
  }
}

TEST(StrokeCommand, ShapeGivesItsFiles) {
  const std::string program = drawProgram();
  if (program.empty()) GTEST_SKIP() << "baxter-draw is not built (no MuJoCo backend)";
  const std::string folder = scratchFolder("shape");
  const CommandResult result =
      runCommand(program + " strokes shape:rectangle:300x150 --out '" + folder + "'");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("shape:rectangle:300x150: 1 strokes, pen down 899."), std::string::npos)
      << result.output;
  const std::vector<Stroke> strokes =
      strokesFromJson(readTextFile(folder + "/strokes.json", "strokes"), folder + "/strokes.json");
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_NEAR((strokes[0].points[0] - Eigen::Vector2d(-0.15, -0.075)).norm(), 0, 1e-9);
  EXPECT_FALSE(cv::imread(folder + "/preview.png").empty());
  EXPECT_NE(readTextFile(folder + "/strokes.svg", "strokes").find("<polyline points=\"-150,-75 150,-75"),
            std::string::npos);
}

}  // namespace
}  // namespace baxter
