#include "scenario/scenario.h"

#include <filesystem>
#include <stdexcept>

#include "io/text_file.h"
#include "scenario/yaml_fields.h"

namespace baxter {

const std::vector<std::string>& boundableMetrics() {
  // The one table of metrics (report/metric_table.h) says which may be
  // bounded; declared here so that this file's includes stay as they are.
  const std::vector<std::string>& boundableMetricNames();
  return boundableMetricNames();
}

namespace {

constexpr double kBig = 1e6;

void bindInput(YamlSection s, DrawingInput& in, const std::string& scenario_dir) {
  s.text("kind", in.kind, {"shape", "image", "svg"});
  s.text("shape", in.shape, {"rectangle", "circle", "smiley", "board", "cross", "circle_mark"});
  s.text("path", in.path);
  s.number("width_mm", in.width_mm, 1, 1000);
  s.number("height_mm", in.height_mm, 1, 1000);
  s.number("diameter_mm", in.diameter_mm, 1, 1000);
  s.number("size_mm", in.size_mm, 1, 1000);
  s.number("mm_per_px", in.mm_per_px, 0, 100);
  s.numbers("centre_mm", in.centre_mm, -500, 500);
  s.integer("threshold", in.threshold, 1, 254);
  s.finish();
  if (in.kind != "shape") {
    if (in.path.empty()) s.fail("path", "an " + in.kind + " input needs a path");
    if (!std::filesystem::path(in.path).is_absolute())
      in.path = (std::filesystem::path(scenario_dir) / in.path).string();
  }
}

void bindPlanning(YamlSection s, PlanningConfig& p) {
  s.number("max_speed", p.max_speed, 0.001, 1.0);
  s.number("max_acceleration", p.max_acceleration, 0.01, 20.0);
  s.number("hover_height", p.hover_height, 0.005, 0.3);
  s.number("travel_speed", p.travel_speed, 0.001, 1.0);
  s.text("timing", p.timing, {"smooth", "thesis"});
  s.text("order", p.order, {"auto", "optimise", "keep"});
  s.finish();
}

void bindController(YamlSection s, ControllerConfig& c) {
  std::string type = controllerTypeName(c.type);
  s.text("type", type, {"position", "velocity", "torque", "impedance"});
  c.type = controllerTypeFromName(type);
  {
    YamlSection ik = s.section("ik");
    ik.number("position_gain", c.ik.position_gain, 0, 1e4);
    ik.number("orientation_gain", c.ik.orientation_gain, 0, 1e4);
    ik.boolean("exact_orientation_priority", c.ik.exact_orientation_priority);
    ik.number("max_joint_speed", c.ik.max_joint_speed, 0.01, 4.0);
    ik.number("damping", c.ik.damping, 0, 1);
    ik.number("joint_limit_margin", c.ik.joint_limit_margin, 0, 0.5);
    ik.finish();
  }
  {
    YamlSection safety = s.section("safety");
    safety.number("pen_force_limit", c.safety.pen_force_limit, 1, 200);
    safety.numbers("max_joint_speed", c.safety.max_joint_speed, 0.01, 4.0);
    safety.finish();
  }
  {
    YamlSection v = s.section("velocity");
    v.number("contact_force_min", c.velocity.contact_force_min, 0, 50);
    v.number("contact_force_max", c.velocity.contact_force_max, 0, 50);
    v.number("height_offset_max", c.velocity.height_offset_max, 0, 0.5);
    v.number("height_speed_per_newton", c.velocity.height_speed_per_newton, 0, 1);
    v.boolean("keep_offset_between_strokes", c.velocity.keep_offset_between_strokes);
    v.finish();
    if (c.velocity.contact_force_min >= c.velocity.contact_force_max) {
      v.fail("contact_force_min", "must be below contact_force_max");
    }
  }
  {
    YamlSection t = s.section("torque");
    t.numbers("stiffness", c.joint_torque.stiffness, 0, 5000);
    t.numbers("damping", c.joint_torque.damping, 0, 1000);
    t.number("pen_push_force", c.joint_torque.pen_push_force, 0, 50);
    t.number("torque_limit", c.joint_torque.torque_limit, 0, 50);
    t.finish();
  }
  {
    YamlSection i = s.section("impedance");
    i.number("plane_stiffness", c.impedance.plane_stiffness, 0, 1e5);
    i.number("normal_stiffness", c.impedance.normal_stiffness, 0, 1e5);
    i.number("normal_stiffness_pen_up", c.impedance.normal_stiffness_pen_up, 0, 1e5);
    i.number("damping_ratio", c.impedance.damping_ratio, 0, 10);
    i.number("contact_force", c.impedance.contact_force, 0, 50);
    i.number("force_gain", c.impedance.force_gain, 0, 10);
    i.number("force_integral_speed", c.impedance.force_integral_speed, 0, 1);
    i.numbers("posture_stiffness", c.impedance.posture_stiffness, 0, 1000);
    i.finish();
  }
  {
    YamlSection p = s.section("position");
    p.number("speed_ratio", c.position.speed_ratio, 0.01, 1.0);
    p.finish();
  }
  s.finish();
}

void bindScene(YamlSection s, TwinConfig& t) {
  {
    YamlSection table = s.section("table");
    table.number("top_height", t.scene.table.top_height, -1.0, 0.5);
    table.finish();
  }
  YamlSection sheet = s.section("sheet");
  SheetConfig& sh = t.scene.sheet;
  std::array<double, 3> centre{sh.center.x(), sh.center.y(), sh.center.z()};
  std::array<double, 2> size_mm{sh.width * 1000, sh.height * 1000};
  std::array<double, 2> dots_mm{sh.dot_spacing_x * 1000, sh.dot_spacing_y * 1000};
  std::array<double, 2> tilt_deg{sh.tilt_about_x * 180 / M_PI, sh.tilt_about_y * 180 / M_PI};
  double yaw_deg = sh.yaw * 180 / M_PI;
  bool rest_on_table = true;
  sheet.numbers("centre", centre, -2.0, 2.0);
  sheet.numbers("size_mm", size_mm, 50, 1000);
  sheet.numbers("dot_spacing_mm", dots_mm, 20, 1000);
  sheet.number("yaw_deg", yaw_deg, -45, 45);
  sheet.numbers("tilt_deg", tilt_deg, -30, 30);
  sheet.boolean("rest_on_table", rest_on_table);
  sheet.finish();
  sh.center = Eigen::Vector3d(centre[0], centre[1], centre[2]);
  sh.width = size_mm[0] / 1000;
  sh.height = size_mm[1] / 1000;
  sh.dot_spacing_x = dots_mm[0] / 1000;
  sh.dot_spacing_y = dots_mm[1] / 1000;
  if (sh.dot_spacing_x + sh.dot_diameter > sh.width || sh.dot_spacing_y + sh.dot_diameter > sh.height) {
    sheet.fail("dot_spacing_mm", "the dots do not fit on a sheet of " + std::to_string(size_mm[0]) + " x " +
                                     std::to_string(size_mm[1]) + " mm");
  }
  sh.yaw = yaw_deg * M_PI / 180;
  sh.tilt_about_x = tilt_deg[0] * M_PI / 180;
  sh.tilt_about_y = tilt_deg[1] * M_PI / 180;
  if (rest_on_table) sh.restOnTable(t.scene.table.top_height);
}

void bindPerturbations(YamlSection s, TwinConfig& t) {
  Perturbations& p = t.perturbations;
  std::array<double, 3> offset{p.camera_offset_mm.x(), p.camera_offset_mm.y(), p.camera_offset_mm.z()};
  std::array<double, 3> rotation{p.camera_rotation_deg.x(), p.camera_rotation_deg.y(),
                                 p.camera_rotation_deg.z()};
  s.numbers("camera_offset_mm", offset, -50, 50);
  s.numbers("camera_rotation_deg", rotation, -10, 10);
  p.camera_offset_mm = Eigen::Vector3d(offset[0], offset[1], offset[2]);
  p.camera_rotation_deg = Eigen::Vector3d(rotation[0], rotation[1], rotation[2]);
  s.number("focal_length_scale", p.focal_length_scale, 0.8, 1.2);
  s.number("principal_point_shift_x", p.principal_point_shift_x, -50, 50);
  s.number("principal_point_shift_y", p.principal_point_shift_y, -50, 50);
  s.number("spring_stiffness_scale", p.spring_stiffness_scale, 0.2, 5);
  s.number("pen_friction", p.pen_friction, 0, 2);
  s.number("effort_noise_sigma", p.effort_noise_sigma, 0, 5);
  s.number("position_noise_sigma", p.position_noise_sigma, 0, 0.01);
  s.number("gravity_model_mass_error", p.gravity_model_mass_error, 0, 0.5);
  {
    YamlSection camera = s.section("camera");
    camera.number("noise_sigma", t.camera_effects.noise_sigma, 0, 50);
    camera.number("blur_sigma", t.camera_effects.blur_sigma, 0, 20);
    camera.number("exposure", t.camera_effects.exposure, 0.05, 5);
    camera.finish();
  }
  s.finish();
}

void bindBounds(YamlSection s, std::vector<MetricBound>& bounds) {
  for (const std::string& metric : boundableMetrics()) {
    if (!s.has(metric)) continue;
    YamlSection b = s.section(metric);
    MetricBound bound;
    bound.metric = metric;
    if (b.has("min")) b.number("min", bound.min, -kBig, kBig);
    if (b.has("max")) b.number("max", bound.max, -kBig, kBig);
    b.finish();
    if (bound.min > bound.max) b.fail("min", "is above max");
    bounds.push_back(bound);
  }
  s.finish();
}

}  // namespace

Scenario loadScenarioText(const std::string& text, const std::string& name_for_errors,
                          const std::string& base_dir) {
  const YAML::Node document = loadYamlText(text, name_for_errors);
  Scenario scenario;
  scenario.file = name_for_errors;
  scenario.name = std::filesystem::path(name_for_errors).stem().string();
  YamlSection root(document, name_for_errors, "");
  root.text("name", scenario.name);
  root.text("description", scenario.description);
  int seed = static_cast<int>(scenario.twin.seed);
  root.integer("seed", seed, 0, 1 << 30);
  scenario.twin.seed = static_cast<std::uint64_t>(seed);
  bindInput(root.section("input"), scenario.input, base_dir.empty() ? "." : base_dir);
  bindPlanning(root.section("planning"), scenario.planning);
  bindController(root.section("controller"), scenario.controller);
  bindScene(root.section("scene"), scenario.twin);
  bindPerturbations(root.section("perturbations"), scenario.twin);
  bindBounds(root.section("bounds"), scenario.bounds);
  root.finish();
  scenario.effective = root.effective();
  return scenario;
}

Scenario loadScenario(const std::string& path) {
  return loadScenarioText(readTextFile(path, "scenario"), path,
                          std::filesystem::path(path).parent_path().string());
}

std::string effectiveScenarioText(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::Comment("The effective scenario: " + scenario.file + " with every default filled in.");
  out << scenario.effective;
  return std::string(out.c_str()) + "\n";
}

}  // namespace baxter
