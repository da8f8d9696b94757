#include "planning/svg_strokes.h"

#include <rapidxml_ns/rapidxml_ns.hpp>
#include <svgpp/policy/xml/rapidxml_ns.hpp>
#include <svgpp/svgpp.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "io/text_file.h"

namespace baxter {
namespace {

constexpr double kMetresPerCssPixel = 0.0254 / 96.0;
const char* const kSvgNamespace = "http://www.w3.org/2000/svg";

// A problem of the document's content, told as it is (the rest of SVG++'s
// errors are wrapped as unreadable SVG).
struct SvgInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Every coordinate, radius and transformed point must be finite and within
// kMaxSvgCoordinate user units: beyond it no drawing fits a sheet, and the
// flattening's chord counts would grow without bound.
void requireSaneNumber(double value, const char* what) {
  if (!std::isfinite(value) || std::abs(value) > kMaxSvgCoordinate) {
    throw SvgInputError(std::string(what) + " " + number(value) + " is not a number within +-1e6 user units");
  }
}

// One path command as SVG++ hands it over, in the element's own user units.
// Curves are flattened only when the element ends, once its whole transform
// is known, since the attribute order of the file decides when it arrives.
struct PathCommand {
  enum Kind { kMove, kLine, kQuadratic, kCubic, kArc, kClose } kind;
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), p2 = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  double rx = 0, ry = 0, rotation_deg = 0;
  bool large_arc = false, sweep = false;
};

PathCommand pathCommand(PathCommand::Kind kind, const Eigen::Vector2d& end = Eigen::Vector2d::Zero(),
                        const Eigen::Vector2d& p1 = Eigen::Vector2d::Zero(),
                        const Eigen::Vector2d& p2 = Eigen::Vector2d::Zero()) {
  PathCommand command{kind};
  command.end = end;
  command.p1 = p1;
  command.p2 = p2;
  return command;
}

// Receives SVG++'s events for the whole document (one context for every
// element, with a stack of transforms) and turns shapes into strokes.
class SvgFlattener {
 public:
  using length_factory_type = svgpp::factory::length::unitless<>;

  SvgFlattener(double tolerance_px, const length_factory_type& lengths)
      : tolerance_px_(tolerance_px), lengths_(lengths) {
    transforms_.push_back(Eigen::Affine2d::Identity());
  }

  const length_factory_type& length_factory() const { return lengths_; }

  void on_enter_element(svgpp::tag::element::any) {
    transforms_.push_back(transforms_.back());
    commands_.clear();
    rendering_.push_back(rendering_.empty() ? !root_disabled_ : rendering_.back());
  }

  void on_exit_element() {
    if (rendering_.back()) flattenCommands();
    commands_.clear();
    transforms_.pop_back();
    rendering_.pop_back();
  }

  // Transforms: SVG++ joins a transform attribute into one matrix and turns
  // viewports into translations and scalings.
  void transform_matrix(const boost::array<double, 6>& m) {
    Eigen::Affine2d t = Eigen::Affine2d::Identity();
    t.matrix().topRows<2>() << m[0], m[2], m[4], m[1], m[3], m[5];
    transforms_.back() = transforms_.back() * t;
  }
  void transform_translate(double tx, double ty) {
    transforms_.back() = transforms_.back() * Eigen::Translation2d(tx, ty);
  }
  void transform_translate(double tx) { transform_translate(tx, 0.0); }
  void transform_scale(double sx, double sy) {
    transforms_.back() = transforms_.back() * Eigen::Scaling(sx, sy);
  }
  void transform_scale(double s) { transform_scale(s, s); }
  void transform_rotate(double angle_deg) {
    transforms_.back() = transforms_.back() * Eigen::Rotation2Dd(angle_deg * M_PI / 180.0);
  }
  void transform_rotate(double angle_deg, double cx, double cy) {
    transform_translate(cx, cy);
    transform_rotate(angle_deg);
    transform_translate(-cx, -cy);
  }
  void transform_skew_x(double angle_deg) {
    Eigen::Affine2d t = Eigen::Affine2d::Identity();
    t(0, 1) = std::tan(angle_deg * M_PI / 180.0);
    transforms_.back() = transforms_.back() * t;
  }
  void transform_skew_y(double angle_deg) {
    Eigen::Affine2d t = Eigen::Affine2d::Identity();
    t(1, 0) = std::tan(angle_deg * M_PI / 180.0);
    transforms_.back() = transforms_.back() * t;
  }

  // Viewports: the first one is the page.
  void set_viewport(double x, double y, double width, double height) {
    for (const double v : {x, y, width, height}) requireSaneNumber(v, "a viewport's size or position");
    if (have_page_) return;
    have_page_ = true;
    page_origin_ = {x, y};
    page_size_ = {width, height};
  }
  void set_viewbox_size(double, double) {}
  // SVG++ gives the root to this context itself, with no on_enter_element
  // and so no entry of its own: a root of no size disables every element.
  void disable_rendering() {
    if (rendering_.empty()) {
      root_disabled_ = true;
    } else {
      rendering_.back() = false;
    }
  }

  // Path data, absolute coordinates, shorthands expanded by SVG++.
  void path_move_to(double x, double y, svgpp::tag::coordinate::absolute) {
    requirePoint(x, y);
    commands_.push_back(pathCommand(PathCommand::kMove, {x, y}));
  }
  void path_line_to(double x, double y, svgpp::tag::coordinate::absolute) {
    requirePoint(x, y);
    commands_.push_back(pathCommand(PathCommand::kLine, {x, y}));
  }
  void path_quadratic_bezier_to(double x1, double y1, double x, double y, svgpp::tag::coordinate::absolute) {
    requirePoint(x1, y1);
    requirePoint(x, y);
    commands_.push_back(pathCommand(PathCommand::kQuadratic, {x, y}, {x1, y1}));
  }
  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y,
                            svgpp::tag::coordinate::absolute) {
    requirePoint(x1, y1);
    requirePoint(x2, y2);
    requirePoint(x, y);
    commands_.push_back(pathCommand(PathCommand::kCubic, {x, y}, {x1, y1}, {x2, y2}));
  }
  void path_elliptical_arc_to(double rx, double ry, double x_axis_rotation, bool large_arc_flag,
                              bool sweep_flag, double x, double y, svgpp::tag::coordinate::absolute) {
    requireSaneNumber(rx, "an arc's radius");
    requireSaneNumber(ry, "an arc's radius");
    requireSaneNumber(x_axis_rotation, "an arc's rotation");
    requirePoint(x, y);
    PathCommand command = pathCommand(PathCommand::kArc, {x, y});
    command.rx = rx;
    command.ry = ry;
    command.rotation_deg = x_axis_rotation;
    command.large_arc = large_arc_flag;
    command.sweep = sweep_flag;
    commands_.push_back(command);
  }
  void path_close_subpath() { commands_.push_back(pathCommand(PathCommand::kClose)); }
  void path_exit() {}

  void requirePoint(double x, double y) {
    requireSaneNumber(x, "a coordinate");
    requireSaneNumber(y, "a coordinate");
  }

  std::vector<std::vector<Eigen::Vector2d>> takePolylines() { return std::move(polylines_); }
  bool havePage() const { return have_page_; }
  Eigen::Vector2d pageOrigin() const { return page_origin_; }
  Eigen::Vector2d pageSize() const { return page_size_; }

 private:
  void flattenCommands() {
    const Eigen::Affine2d& to_page = transforms_.back();
    // On the page too, so that no transform can blow a sane shape up.
    for (const PathCommand& c : commands_) {
      for (const Eigen::Vector2d* p : {&c.p1, &c.p2, &c.end}) {
        const Eigen::Vector2d q = to_page * *p;
        requireSaneNumber(q.x(), "a coordinate on the page");
        requireSaneNumber(q.y(), "a coordinate on the page");
      }
      if (c.kind == PathCommand::kArc) {
        const double r = std::max(std::abs(c.rx), std::abs(c.ry)) *
                         Eigen::JacobiSVD<Eigen::Matrix2d>(to_page.linear()).singularValues()(0);
        requireSaneNumber(r, "an arc's radius on the page");
      }
    }
    // The largest stretch of the transform turns the page tolerance into the
    // element's own units.
    const double stretch = Eigen::JacobiSVD<Eigen::Matrix2d>(to_page.linear()).singularValues()(0);
    if (!(stretch > 0.0)) return;
    const double tolerance = tolerance_px_ / stretch;
    std::vector<Eigen::Vector2d> local;
    Eigen::Vector2d current = Eigen::Vector2d::Zero(), subpath_start = Eigen::Vector2d::Zero();
    auto finish = [&]() {
      if (local.size() >= 2) {
        point_count_ += local.size();
        if (point_count_ > kMaxSvgPoints) {
          throw SvgInputError("more than " + std::to_string(kMaxSvgPoints) +
                              " points after flattening the curves");
        }
        std::vector<Eigen::Vector2d> page;
        page.reserve(local.size());
        for (const Eigen::Vector2d& p : local) page.push_back(to_page * p);
        polylines_.push_back(std::move(page));
      }
      local.clear();
    };
    auto add = [&](const Eigen::Vector2d& p) {
      if (local.empty() || (p - local.back()).norm() > 1e-12 * (1.0 + p.norm())) local.push_back(p);
    };
    for (const PathCommand& c : commands_) {
      switch (c.kind) {
        case PathCommand::kMove:
          finish();
          add(c.end);
          subpath_start = c.end;
          break;
        case PathCommand::kLine:
          if (local.empty()) add(current);
          add(c.end);
          break;
        case PathCommand::kQuadratic: {
          if (local.empty()) add(current);
          // Wang's bound: n chords of a quadratic stray at most
          // |p0 - 2 p1 + p2| / (4 n^2) from it.
          const double bend = (current - 2 * c.p1 + c.end).norm();
          const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(bend / (4 * tolerance)))));
          for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, s = 1 - t;
            add(s * s * current + 2 * s * t * c.p1 + t * t * c.end);
          }
          break;
        }
        case PathCommand::kCubic: {
          if (local.empty()) add(current);
          // Wang's bound for a cubic: 3/4 of the largest second difference
          // of the control points over n^2.
          const double bend = std::max((current - 2 * c.p1 + c.p2).norm(), (c.p1 - 2 * c.p2 + c.end).norm());
          const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(0.75 * bend / tolerance))));
          for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / n, s = 1 - t;
            add(s * s * s * current + 3 * s * s * t * c.p1 + 3 * s * t * t * c.p2 + t * t * t * c.end);
          }
          break;
        }
        case PathCommand::kArc:
          if (local.empty()) add(current);
          flattenArc(current, c, tolerance, add);
          break;
        case PathCommand::kClose:
          if (local.empty()) add(current);
          add(subpath_start);
          if (local.size() >= 2 && (local.front() - local.back()).norm() > 0) local.push_back(local.front());
          finish();
          current = subpath_start;
          add(current);
          continue;
      }
      current = c.end;
    }
    finish();
  }

  // An elliptical arc (SVG's endpoint form) as chords of equal angle of its
  // parametric ellipse; an ellipse is an affine image of a circle, so the
  // chord error is at most the largest radius times 1 - cos(step / 2).
  template <class Add>
  static void flattenArc(const Eigen::Vector2d& from, const PathCommand& c, double tolerance, Add&& add) {
    double rx = std::abs(c.rx), ry = std::abs(c.ry);
    if (rx == 0.0 || ry == 0.0 || (c.end - from).norm() == 0.0) {
      add(c.end);  // SVG: a zero radius makes the arc a straight line
      return;
    }
    const double phi = c.rotation_deg * M_PI / 180.0;
    double cx = 0, cy = 0, theta1 = 0, theta2 = 0;
    svgpp::arc_endpoint_to_center(from.x(), from.y(), c.end.x(), c.end.y(), rx, ry, phi, c.large_arc, c.sweep,
                                  cx, cy, theta1, theta2);
    if (c.sweep && theta2 < theta1) theta2 += 2 * M_PI;
    if (!c.sweep && theta2 > theta1) theta2 -= 2 * M_PI;
    const double r = std::max(rx, ry);
    const double step = 2 * std::acos(std::max(-1.0, 1.0 - tolerance / r));
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(theta2 - theta1) / step)));
    const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
    for (int i = 1; i < n; ++i) {
      const double theta = theta1 + (theta2 - theta1) * i / n;
      const double ex = rx * std::cos(theta), ey = ry * std::sin(theta);
      add(Eigen::Vector2d(cx + cos_phi * ex - sin_phi * ey, cy + sin_phi * ex + cos_phi * ey));
    }
    add(c.end);  // exactly where the next command starts
  }

  double tolerance_px_;
  const length_factory_type& lengths_;
  std::vector<Eigen::Affine2d, Eigen::aligned_allocator<Eigen::Affine2d>> transforms_;
  std::vector<bool> rendering_;
  std::vector<PathCommand> commands_;
  std::vector<std::vector<Eigen::Vector2d>> polylines_;
  bool have_page_ = false;
  bool root_disabled_ = false;
  size_t point_count_ = 0;
  Eigen::Vector2d page_origin_ = Eigen::Vector2d::Zero(), page_size_ = Eigen::Vector2d::Zero();
};

using ProcessedElements =
    boost::mpl::set<svgpp::tag::element::svg, svgpp::tag::element::g, svgpp::tag::element::a,
                    svgpp::tag::element::switch_, svgpp::tag::element::path, svgpp::tag::element::rect,
                    svgpp::tag::element::circle, svgpp::tag::element::ellipse, svgpp::tag::element::line,
                    svgpp::tag::element::polyline, svgpp::tag::element::polygon>::type;

using ShapeAndTransformAttributes =
    boost::mpl::insert<svgpp::traits::shapes_attributes_by_element, svgpp::tag::attribute::transform>::type;
template <class Attribute>
using OnSvg = boost::mpl::pair<svgpp::tag::element::svg, Attribute>;
using ProcessedAttributes = boost::mpl::fold<
    boost::mpl::vector<OnSvg<svgpp::tag::attribute::x>, OnSvg<svgpp::tag::attribute::y>,
                       OnSvg<svgpp::tag::attribute::width>, OnSvg<svgpp::tag::attribute::height>,
                       OnSvg<svgpp::tag::attribute::viewBox>,
                       OnSvg<svgpp::tag::attribute::preserveAspectRatio>>,
    ShapeAndTransformAttributes, boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type;

// Files from drawing programs carry attributes and elements SVG 1.1 does not
// name (data-*, SVG 2 additions): skipped, as browsers do; malformed values
// of what is drawn still raise.
struct SkipUnknownNames : svgpp::policy::error::raise_exception<SvgFlattener> {
  template <class... Arguments>
  static bool unknown_element(const Arguments&...) {
    return true;
  }
  template <class... Arguments>
  static bool unknown_attribute(const Arguments&...) {
    return true;
  }
};

using Traversal =
    svgpp::document_traversal<svgpp::processed_elements<ProcessedElements>,
                              svgpp::processed_attributes<ProcessedAttributes>,
                              svgpp::viewport_policy<svgpp::policy::viewport::as_transform>,
                              svgpp::length_policy<svgpp::policy::length::forward_to_method<SvgFlattener>>,
                              svgpp::error_policy<SkipUnknownNames>>;

// A viewBox's width and height, when the attribute parses as four numbers.
bool viewBoxSize(const rapidxml_ns::xml_node<>* root, double& width, double& height) {
  const rapidxml_ns::xml_attribute<>* view_box = root->first_attribute("viewBox");
  if (!view_box) return false;
  std::string text(view_box->value(), view_box->value_size());
  std::replace(text.begin(), text.end(), ',', ' ');
  double x = 0, y = 0;
  return std::sscanf(text.c_str(), "%lf %lf %lf %lf", &x, &y, &width, &height) == 4 && width > 0 &&
         height > 0;
}

// Refuses a document nested deeper than kMaxSvgDepth or with more than
// kMaxSvgElements elements by a scan of its markup, before the recursive
// parser sees it. Comments, CDATA, declarations and quoted attribute values
// hold no element; an unterminated construct is left to the parser.
void checkSvgStructure(const std::string& text, const std::string& source_name) {
  size_t depth = 0, elements = 0;
  size_t at = 0;
  const size_t size = text.size();
  auto skipPast = [&](const char* end) {
    const size_t found = text.find(end, at);
    at = found == std::string::npos ? size : found + std::strlen(end);
  };
  while ((at = text.find('<', at)) != std::string::npos) {
    if (text.compare(at, 4, "<!--") == 0) {
      skipPast("-->");
    } else if (text.compare(at, 9, "<![CDATA[") == 0) {
      skipPast("]]>");
    } else if (text.compare(at, 2, "<?") == 0) {
      skipPast("?>");
    } else if (text.compare(at, 2, "<!") == 0) {
      skipPast(">");
    } else if (text.compare(at, 2, "</") == 0) {
      if (depth > 0) --depth;
      skipPast(">");
    } else {
      // A start tag: to its '>' outside quoted attribute values; "/>"
      // closes it at once. A quote opens a value only after an '=' (a
      // stray quote elsewhere, which the parser reads past, would hide
      // every tag up to the next one from the count).
      char quote = 0, last = 0;  // last: the tag's previous character other than a space
      size_t i = at + 1;
      for (; i < size; ++i) {
        const char c = text[i];
        if (quote) {
          if (c == quote) quote = 0;
        } else if ((c == '"' || c == '\'') && last == '=') {
          quote = c;
        } else if (c == '>') {
          break;
        }
        if (!quote && c != ' ' && c != '\t' && c != '\n' && c != '\r') last = c;
      }
      if (i >= size) return;
      if (++elements > kMaxSvgElements) {
        throw std::runtime_error(source_name + ": more than " + std::to_string(kMaxSvgElements) +
                                 " elements");
      }
      if (text[i - 1] != '/' && ++depth > static_cast<size_t>(kMaxSvgDepth)) {
        throw std::runtime_error(source_name + ": elements are nested deeper than " +
                                 std::to_string(kMaxSvgDepth) + " levels");
      }
      at = i + 1;
    }
  }
}

// The root's width and height, when given, must be positive lengths, and
// its viewBox must have an area: SVG draws nothing otherwise, and SVG++
// disables the root's rendering.
void checkRootSize(const rapidxml_ns::xml_node<>* root, const std::string& source_name) {
  for (const char* name : {"width", "height"}) {
    const rapidxml_ns::xml_attribute<>* attribute = root->first_attribute(name);
    if (!attribute) continue;
    const std::string value(attribute->value(), attribute->value_size());
    char* end = nullptr;
    const double length = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || !(length > 0.0) || !std::isfinite(length)) {
      throw std::runtime_error(source_name + ": the <svg> root's " + name + " \"" + value +
                               "\" is not a positive length");
    }
  }
  const rapidxml_ns::xml_attribute<>* view_box = root->first_attribute("viewBox");
  if (!view_box) return;
  const std::string value(view_box->value(), view_box->value_size());
  std::string text = value;
  std::replace(text.begin(), text.end(), ',', ' ');
  double x = 0, y = 0, width = 0, height = 0;
  if (std::sscanf(text.c_str(), "%lf %lf %lf %lf", &x, &y, &width, &height) != 4) return;  // SVG++ says
  for (const double v : {x, y, width, height}) {
    if (!std::isfinite(v) || std::abs(v) > kMaxSvgCoordinate) {
      throw std::runtime_error(source_name + ": the <svg> root's viewBox \"" + value +
                               "\" holds a number beyond +-1e6");
    }
  }
  if (!(width > 0.0) || !(height > 0.0)) {
    throw std::runtime_error(source_name + ": the <svg> root's viewBox \"" + value +
                             "\" has no area (its width and height must be positive)");
  }
}

int countTextElements(const rapidxml_ns::xml_node<>* node) {
  int count = 0;
  for (const rapidxml_ns::xml_node<>* child = node->first_node(); child; child = child->next_sibling()) {
    if (child->type() != rapidxml_ns::node_element) continue;
    if (std::string(child->local_name(), child->local_name_size()) == "text") {
      ++count;
    } else {
      count += countTextElements(child);
    }
  }
  return count;
}

}  // namespace

SvgStrokes parseSvgStrokes(const std::string& svg_text, double tolerance, const std::string& source_name) {
  if (!(tolerance > 0.0)) {
    throw std::runtime_error(source_name + ": the flattening tolerance must be positive, not " +
                             std::to_string(tolerance));
  }
  checkSvgStructure(svg_text, source_name);
  std::string text = svg_text;
  rapidxml_ns::xml_document<> document;
  std::vector<char> buffer;
  auto parse = [&]() {
    buffer.assign(text.begin(), text.end());
    buffer.push_back('\0');
    document.clear();
    try {
      document.parse<rapidxml_ns::parse_default>(buffer.data());
    } catch (const rapidxml_ns::parse_error& e) {
      throw std::runtime_error(source_name + ": not a readable SVG (XML error: " + e.what() + " at byte " +
                               std::to_string(e.where<char>() - buffer.data()) + ")");
    }
  };
  parse();
  rapidxml_ns::xml_node<>* root = document.first_node();
  while (root && root->type() != rapidxml_ns::node_element) root = root->next_sibling();
  if (!root || std::string(root->local_name(), root->local_name_size()) != "svg") {
    throw std::runtime_error(source_name + ": not an SVG document (no <svg> root element)");
  }
  if (root->namespace_uri_size() == 0) {
    // Hand-written files often leave out the namespace, which SVG++ needs to
    // recognise the elements.
    const size_t at = text.find("<svg");
    if (at != std::string::npos) text.insert(at + 4, std::string(" xmlns=\"") + kSvgNamespace + "\"");
    parse();
    root = document.first_node_ns(kSvgNamespace, "svg");
    if (!root) throw std::runtime_error(source_name + ": not an SVG document (no <svg> root element)");
  }

  checkRootSize(root, source_name);

  // A root without width or height takes its viewBox's size, in pixels.
  SvgFlattener::length_factory_type lengths;
  double view_width = 0, view_height = 0;
  const bool sized = root->first_attribute("width") && root->first_attribute("height");
  if (!sized && viewBoxSize(root, view_width, view_height))
    lengths.set_viewport_size(view_width, view_height);

  SvgFlattener flattener(tolerance / kMetresPerCssPixel, lengths);
  try {
    Traversal::load_document(static_cast<const rapidxml_ns::xml_node<>*>(root), flattener);
  } catch (const SvgInputError& e) {
    throw std::runtime_error(source_name + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(source_name + ": not a readable SVG (" + e.what() + ")");
  }

  SvgStrokes result;
  for (auto& polyline : flattener.takePolylines()) {
    Stroke stroke;
    stroke.points.reserve(polyline.size());
    for (const Eigen::Vector2d& p : polyline) stroke.points.push_back(p * kMetresPerCssPixel);
    result.strokes.push_back(std::move(stroke));
  }
  result.skipped_text_elements = countTextElements(root);
  if (result.strokes.empty()) {
    std::string message = source_name +
                          ": the SVG has no path or shape to draw (path, line, polyline, polygon, rect, "
                          "circle, ellipse)";
    if (result.skipped_text_elements > 0) message += "; its text would need converting to paths";
    throw std::runtime_error(message);
  }
  if (flattener.havePage() && (sized || view_width > 0)) {
    result.page_origin = flattener.pageOrigin() * kMetresPerCssPixel;
    result.page_size = flattener.pageSize() * kMetresPerCssPixel;
  }
  return result;
}

SvgStrokes loadSvgStrokes(const std::string& path, double tolerance) {
  return parseSvgStrokes(readTextFile(path, "SVG drawing"), tolerance, path);
}

}  // namespace baxter
