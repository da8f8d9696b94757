// SVG drawings: every path command, the basic shapes, transforms and units,
// flattening within the tolerance, the planner's sizing, and clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/text_file.h"
#include "planning/stroke_files.h"
#include "planning/stroke_plan.h"
#include "planning/svg_strokes.h"

namespace baxter {
namespace {

constexpr double kPixel = 0.0254 / 96;  // m per CSS pixel

std::string svgDocument(const std::string& body, const std::string& root_attributes = "") {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" " + root_attributes + ">" + body + "</svg>";
}

SvgStrokes parse(const std::string& body, const std::string& root_attributes = "", double tolerance = 1e-5) {
  return parseSvgStrokes(svgDocument(body, root_attributes), tolerance, "test.svg");
}

// Points in CSS pixels, for comparing with the document's own numbers.
std::vector<Eigen::Vector2d> pixels(const Stroke& stroke) {
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector2d& p : stroke.points) points.push_back(p / kPixel);
  return points;
}

void expectPoints(const Stroke& stroke, const std::vector<Eigen::Vector2d>& expected) {
  const std::vector<Eigen::Vector2d> got = pixels(stroke);
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR((got[i] - expected[i]).norm(), 0, 1e-9) << "point " << i;
}

double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = 1e300;
  for (size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector2d ab = line[i] - line[i - 1];
    const double t = std::clamp((p - line[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[i - 1] + t * ab - p).norm());
  }
  return best;
}

std::string errorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SvgStrokes, CircleWithinATenthOfAMillimetre) {
  const double tolerance = 5e-5;
  const SvgStrokes svg = parse("<circle cx=\"100\" cy=\"80\" r=\"50\"/>",
                               "width=\"200mm\" height=\"160mm\" viewBox=\"0 0 200 160\"", tolerance);
  ASSERT_EQ(svg.strokes.size(), 1u);
  const Stroke& circle = svg.strokes[0];
  EXPECT_TRUE(isClosed(circle));
  const Eigen::Vector2d centre(0.100, 0.080);
  double worst_vertex = 0, worst_chord = 0;
  for (size_t i = 0; i < circle.points.size(); ++i) {
    worst_vertex = std::max(worst_vertex, std::abs((circle.points[i] - centre).norm() - 0.05));
    if (i > 0) {
      const Eigen::Vector2d middle = (circle.points[i] + circle.points[i - 1]) / 2;
      worst_chord = std::max(worst_chord, std::abs((middle - centre).norm() - 0.05));
    }
  }
  EXPECT_LT(worst_vertex, 1e-9) << "points on the circle";
  EXPECT_LE(worst_chord, tolerance) << "chords within the tolerance";
  EXPECT_LT(worst_chord, 1e-4);
  EXPECT_NEAR(strokeLength(circle), 2 * M_PI * 0.05, 1e-4);
  EXPECT_NEAR((svg.page_size - Eigen::Vector2d(0.2, 0.16)).norm(), 0, 1e-12);
}

TEST(SvgStrokes, StraightPathCommandsAbsoluteAndRelative) {
  const std::vector<Eigen::Vector2d> expected{{10, 10}, {50, 10}, {50, 30}, {30, 30},
                                              {30, 40}, {10, 40}, {10, 10}};
  const SvgStrokes absolute = parse("<path d=\"M10 10 L50,10 H50 V30 H30 V40 L10 40 Z\"/>");
  ASSERT_EQ(absolute.strokes.size(), 1u);
  // H50 after L50,10 goes nowhere and is dropped.
  expectPoints(absolute.strokes[0], expected);
  const SvgStrokes relative = parse("<path d=\"m10 10 l40 0 v20 h-20 v10 l-20 0 z\"/>");
  ASSERT_EQ(relative.strokes.size(), 1u);
  expectPoints(relative.strokes[0], expected);
  // Two subpaths, the second after a close, relative to where Z left off.
  const SvgStrokes two = parse("<path d=\"M0 0 L10 0 L10 10 Z m 20 0 l 5 5\"/>");
  ASSERT_EQ(two.strokes.size(), 2u);
  expectPoints(two.strokes[1], {{20, 0}, {25, 5}});
}

TEST(SvgStrokes, CurvesAndArcsFollowTheirTrueShape) {
  const double tolerance = 1e-5;  // m
  // A cubic and its smooth continuation (S mirrors the last control point).
  const SvgStrokes cubic = parse("<path d=\"M0 0 C 0 60 100 60 100 0 S 200 -60 200 0\"/>", "", tolerance);
  ASSERT_EQ(cubic.strokes.size(), 1u);
  const auto c = pixels(cubic.strokes[0]);
  EXPECT_NEAR((c.front() - Eigen::Vector2d(0, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((c.back() - Eigen::Vector2d(200, 0)).norm(), 0, 1e-9);
  // Every point of the true curves lies within the tolerance of the
  // polyline: the first cubic, and the second with S's mirrored control.
  auto cubicAt = [](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                    const Eigen::Vector2d& p3, double t) {
    const double u = 1 - t;
    return Eigen::Vector2d(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
  };
  double worst = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 2000.0;
    worst = std::max(worst, distanceToPolyline(cubicAt({0, 0}, {0, 60}, {100, 60}, {100, 0}, t), c));
    worst = std::max(worst, distanceToPolyline(cubicAt({100, 0}, {100, -60}, {200, -60}, {200, 0}, t), c));
  }
  EXPECT_LE(worst, tolerance / kPixel);
  EXPECT_GT(worst, 0.1 * tolerance / kPixel) << "no more points than needed";

  // A quadratic and its smooth continuation: a parabola's apex at half height.
  const SvgStrokes quadratic = parse("<path d=\"M0 0 Q 50 100 100 0 T 200 0\"/>", "", tolerance);
  double apex = 0, trough = 0;
  for (const Eigen::Vector2d& p : pixels(quadratic.strokes[0])) {
    apex = std::max(apex, p.y());
    trough = std::min(trough, p.y());
  }
  EXPECT_NEAR(apex, 50, tolerance / kPixel);
  EXPECT_NEAR(trough, -50, tolerance / kPixel);

  // A half circle of radius 50 from (0, 50) to (100, 50), sweeping with the
  // positive angle (clockwise as seen): over the top.
  const SvgStrokes arc = parse("<path d=\"M0 50 A 50 50 0 0 1 100 50\"/>", "", tolerance);
  for (const Eigen::Vector2d& p : pixels(arc.strokes[0])) {
    EXPECT_NEAR((p - Eigen::Vector2d(50, 50)).norm(), 50, 1e-9);
    EXPECT_LE(p.y(), 50 + 1e-9);
  }
  // The same with a relative arc, the large-arc flag and a rotated ellipse.
  const SvgStrokes rotated = parse("<path d=\"M0 0 a 40 20 90 1 0 0 80\"/>", "", tolerance);
  const auto r = pixels(rotated.strokes[0]);
  EXPECT_NEAR((r.back() - Eigen::Vector2d(0, 80)).norm(), 0, 1e-9);
  for (const Eigen::Vector2d& p : r) {
    // Rotated by 90 degrees: semi-axis 40 along y, 20 along x, centre (0, 40).
    const Eigen::Vector2d q = p - Eigen::Vector2d(0, 40);
    EXPECT_NEAR(q.y() * q.y() / 1600 + q.x() * q.x() / 400, 1.0, 1e-9);
  }
}

TEST(SvgStrokes, BasicShapesAndTransforms) {
  const SvgStrokes svg = parse(
      "<line x1=\"0\" y1=\"0\" x2=\"30\" y2=\"40\"/>"
      "<polyline points=\"0,0 10,0 10,10\"/>"
      "<polygon points=\"0,0 10,0 10,10\"/>"
      "<rect x=\"5\" y=\"6\" width=\"20\" height=\"10\"/>"
      "<ellipse cx=\"50\" cy=\"50\" rx=\"30\" ry=\"10\"/>"
      "<g transform=\"translate(100 0) scale(2)\"><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/></g>"
      "<g transform=\"rotate(90)\"><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/></g>");
  ASSERT_EQ(svg.strokes.size(), 7u);
  expectPoints(svg.strokes[0], {{0, 0}, {30, 40}});
  expectPoints(svg.strokes[1], {{0, 0}, {10, 0}, {10, 10}});
  expectPoints(svg.strokes[2], {{0, 0}, {10, 0}, {10, 10}, {0, 0}});
  EXPECT_TRUE(isClosed(svg.strokes[3]));
  EXPECT_NEAR(strokeLength(svg.strokes[3]) / kPixel, 60, 1e-9);
  for (const Eigen::Vector2d& p : pixels(svg.strokes[4])) {
    const Eigen::Vector2d q = p - Eigen::Vector2d(50, 50);
    EXPECT_NEAR(q.x() * q.x() / 900 + q.y() * q.y() / 100, 1.0, 1e-9);
  }
  expectPoints(svg.strokes[5], {{100, 0}, {120, 0}});
  expectPoints(svg.strokes[6], {{0, 0}, {0, 10}});
}

TEST(SvgStrokes, UnitsAndViewBoxGiveTheDocumentSize) {
  // 200 user units across a 100 mm wide page: half a millimetre each.
  const SvgStrokes mm = parse("<line x1=\"0\" y1=\"10\" x2=\"200\" y2=\"10\"/>",
                              "width=\"100mm\" height=\"50mm\" viewBox=\"0 0 200 100\"");
  EXPECT_NEAR(strokeLength(mm.strokes[0]), 0.100, 1e-12);
  EXPECT_NEAR(mm.strokes[0].points[0].y(), 0.005, 1e-12);
  // Without width and height the viewBox is the size, in CSS pixels.
  const SvgStrokes view_box = parse("<line x1=\"0\" y1=\"0\" x2=\"96\" y2=\"0\"/>", "viewBox=\"0 0 192 96\"");
  EXPECT_NEAR(strokeLength(view_box.strokes[0]), 0.0254, 1e-12);
  EXPECT_NEAR(view_box.page_size.x(), 2 * 0.0254, 1e-12);
  // Inches and unitless pixels.
  const SvgStrokes inches = parse("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>",
                                  "width=\"2in\" height=\"1in\" viewBox=\"0 0 20 10\"");
  EXPECT_NEAR(strokeLength(inches.strokes[0]), 0.0254, 1e-12);
}

TEST(SvgStrokes, FilesWithoutTheNamespaceStillRead) {
  const SvgStrokes svg = parseSvgStrokes(
      "<?xml version=\"1.0\"?>\n<svg width=\"100\" height=\"100\"><line x1=\"0\" "
      "y1=\"0\" x2=\"10\" y2=\"0\"/></svg>",
      1e-5, "plain.svg");
  ASSERT_EQ(svg.strokes.size(), 1u);
  EXPECT_NEAR(strokeLength(svg.strokes[0]), 10 * kPixel, 1e-12);
}

TEST(SvgStrokes, NamesOutsideSvgOneOneAreSkipped) {
  const SvgStrokes svg = parse(
      "<metadata><title>drawn elsewhere</title></metadata><foo bar=\"1\"/>"
      "<g data-name=\"Layer 1\"><path data-id=\"7\" d=\"M0 0 L 10 0\"/></g>");
  ASSERT_EQ(svg.strokes.size(), 1u);
  expectPoints(svg.strokes[0], {{0, 0}, {10, 0}});
}

TEST(SvgStrokes, BadDocumentsSayWhatIsWrong) {
  EXPECT_EQ(errorOf([] { parse("<text x=\"0\" y=\"10\">hello</text>"); }),
            "test.svg: the SVG has no path or shape to draw (path, line, polyline, polygon, rect, circle, "
            "ellipse); "
            "its text would need converting to paths");
  EXPECT_EQ(errorOf([] { parse(""); }),
            "test.svg: the SVG has no path or shape to draw (path, line, polyline, polygon, rect, circle, "
            "ellipse)");
  EXPECT_EQ(errorOf([] {
              parseSvgStrokes("<svg><path d=\"M0 0 L1 1\"", 1e-5, "cut.svg");
            }).rfind("cut.svg: not a readable SVG (XML error: ", 0),
            0u);
  EXPECT_EQ(errorOf([] { parseSvgStrokes("<html><body/></html>", 1e-5, "page.svg"); }),
            "page.svg: not an SVG document (no <svg> root element)");
  EXPECT_EQ(errorOf([] { parse("<path d=\"M0 0 L 10 zz\"/>"); }).rfind("test.svg: not a readable SVG (", 0),
            0u);
  EXPECT_EQ(errorOf([] {
              loadSvgStrokes("/nonexistent/drawing.svg", 1e-5);
            }).rfind("/nonexistent/drawing.svg: no such SVG drawing file", 0),
            0u);
}

TEST(SvgStrokes, ARootOfNoSizeIsRefused) {
  EXPECT_EQ(
      errorOf([] { parse("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>", "viewBox=\"0 0 0 0\""); }),
      "test.svg: the <svg> root's viewBox \"0 0 0 0\" has no area (its width and height must be positive)");
  EXPECT_EQ(
      errorOf([] { parse("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>", "width=\"0\" height=\"0\""); }),
      "test.svg: the <svg> root's width \"0\" is not a positive length");
  EXPECT_EQ(
      errorOf([] { parse("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>", "width=\"100\" height=\"-5mm\""); }),
      "test.svg: the <svg> root's height \"-5mm\" is not a positive length");
}

TEST(SvgStrokes, DeepOrHugeDocumentsAreRefusedBeforeParsing) {
  // The XML parser recurses once per level: 100,000 levels would overflow
  // the stack.
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<g>";
  deep += "<path d=\"M0 0 L1 1\"/>";
  for (int i = 0; i < 100000; ++i) deep += "</g>";
  EXPECT_EQ(errorOf([&] { parse(deep); }), "test.svg: elements are nested deeper than 256 levels");
  // A stray quote outside an attribute value (the parser reads past it)
  // hides no tag from the count (a fuzzer's find, 17,750 levels deep:
  // tests/fuzz/regressions/svg_fuzz/nested_groups_after_a_stray_quote.svg).
  std::string stray = "<g><'><g a=\"x\">";
  for (int i = 0; i < 1000; ++i) stray += "<g>";
  stray += "<g'>\"<path d=\"M0 0 L1 1\"/>";
  EXPECT_EQ(errorOf([&] { parse(stray); }), "test.svg: elements are nested deeper than 256 levels");
  std::string many;
  for (int i = 0; i < 200001; ++i) many += "<path d=\"M0 0 L1 1\"/>";
  EXPECT_EQ(errorOf([&] { parse(many); }), "test.svg: more than 200000 elements");
  // Markup in comments, CDATA and attribute values is no element.
  const SvgStrokes quoted =
      parse("<!-- <g><g><g> --><![CDATA[<g><g>]]><g data-x=\"<g>\"><path d=\"M0 0 L1 1\"/></g>");
  EXPECT_EQ(quoted.strokes.size(), 1u);
  std::string nested;
  for (int i = 0; i < 200; ++i) nested += "<g transform=\"translate(1 0)\">";
  nested += "<path d=\"M0 0 L1 0\"/>";
  for (int i = 0; i < 200; ++i) nested += "</g>";
  const SvgStrokes two_hundred = parse(nested);
  ASSERT_EQ(two_hundred.strokes.size(), 1u);
  expectPoints(two_hundred.strokes[0], {{200, 0}, {201, 0}});
}

TEST(SvgStrokes, AbsurdNumbersAreRefused) {
  for (const std::string& body :
       {std::string("<path d=\"M0 0 L 2e6 0\"/>"), std::string("<circle cx=\"0\" cy=\"0\" r=\"1e7\"/>"),
        std::string("<path d=\"M0 0 C 0 0 5 -3e6 10 0\"/>"),
        std::string("<g transform=\"scale(1e300)\"><path d=\"M0 0 L 1 0\"/></g>"),
        std::string("<g transform=\"scale(1e5)\"><path d=\"M0 0 L 100 0\"/></g>"),
        std::string("<path d=\"M0 0 A 1e9 1 0 0 1 10 0\"/>")}) {
    const std::string error = errorOf([&] { parse(body); });
    EXPECT_EQ(error.rfind("test.svg: ", 0), 0u) << body << ": " << error;
    EXPECT_NE(error.find("1e6"), std::string::npos) << body << ": " << error;
  }
  // A number beyond a double's range does not parse at all.
  EXPECT_EQ(errorOf([] { parse("<path d=\"M0 0 L 1e400 0\"/>"); }).rfind("test.svg: not a readable SVG (", 0),
            0u);
  // Large but sane numbers still read.
  EXPECT_EQ(parse("<path d=\"M0 0 L 9e5 0\"/>").strokes.size(), 1u);
}

TEST(SvgStrokes, WrittenStrokesReadBackAsTheSame) {
  std::vector<Stroke> strokes{{{{-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.05}}}, {{{0.0, 0.0}, {0.02, 0.01}}}};
  const SvgStrokes back = parseSvgStrokes(strokesSvg(strokes, SheetConfig{}), 1e-5, "strokes.svg");
  ASSERT_EQ(back.strokes.size(), 2u);
  // The written SVG's user units are sheet millimetres with the origin at
  // the page centre.
  const Eigen::Vector2d page_centre = back.page_origin + back.page_size / 2;
  EXPECT_NEAR((back.page_size - Eigen::Vector2d(0.42, 0.297)).norm(), 0, 1e-9);
  for (size_t i = 0; i < strokes.size(); ++i) {
    ASSERT_EQ(back.strokes[i].points.size(), strokes[i].points.size());
    for (size_t k = 0; k < strokes[i].points.size(); ++k) {
      EXPECT_NEAR((back.strokes[i].points[k] - page_centre - strokes[i].points[k]).norm(), 0, 1e-9);
    }
  }
}

TEST(SvgStrokes, PlannerSizesAnSvgOnTheSheet) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("baxter_svg_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "circle.svg").string();
  writeTextFileAtomically(path,
                          svgDocument("<circle cx=\"10\" cy=\"10\" r=\"5\"/>", "viewBox=\"0 0 20 20\""));
  StrokePlanConfig config;
  config.fit_size = {0.10, 0.0};
  config.centre = {0.02, -0.01};
  config.svg_tolerance = 5e-5;
  const StrokePlan plan = planStrokes(path, config);
  EXPECT_EQ(plan.kind, StrokeInputKind::kSvg);
  ASSERT_EQ(plan.strokes.size(), 1u);
  // A 10 cm circle at the centre asked for, within the tolerance on the
  // sheet even though the document is 50 times smaller.
  double worst_chord = 0;
  const auto& p = plan.strokes[0].points;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR((p[i] - config.centre).norm(), 0.05, 1e-9);
    if (i > 0) worst_chord = std::max(worst_chord, 0.05 - ((p[i] + p[i - 1]) / 2 - config.centre).norm());
  }
  EXPECT_LE(worst_chord, config.svg_tolerance);
  // At its own size (20 CSS pixels across the page), page centre at the
  // centre asked for.
  config.fit_size = Eigen::Vector2d::Zero();
  const StrokePlan natural = planStrokes(path, config);
  EXPECT_NEAR(strokeBounds(natural.strokes).size().x(), 10 * kPixel, 1e-9);
  EXPECT_NEAR((strokeBounds(natural.strokes).centre() - config.centre).norm(), 0, 1e-9);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace baxter
