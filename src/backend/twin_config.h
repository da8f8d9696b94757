// Everything that makes up one simulated Baxter: the scene, the actuators,
// Baxter's own joint controllers, the ink, the camera and the seeded
// perturbations. Plain data with documented defaults, so that scenarios can
// fill it without knowing about MuJoCo.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "model/scene_config.h"

namespace baxter {

using JointArray = std::array<double, 7>;

// Baxter's own joint controllers as the twin plays them, at 1 kHz on the
// motor side of each series elastic actuator. Baxter's real gains are not
// published; these are chosen so that the link settles within 0.5° and the
// arm still gives under load by its springs. Order s0 s1 e0 e1 w0 w1 w2.
struct JointControllerGains {
  // Motor position loop (collocated, stiff): N·m/rad and N·m·s/rad.
  JointArray motor_stiffness{5000, 5000, 4000, 4000, 800, 800, 800};
  JointArray motor_damping{44, 44, 35, 35, 6.4, 6.4, 6.4};
  // Active damping of the link's swing on its spring, N·m·s/rad: the motor
  // target moves against the link velocity.
  JointArray link_damping{40, 50, 20, 25, 2.5, 2.5, 0.8};
  // Integral action on the link error, 1/s, and its bound on the motor
  // target offset, rad: it removes what the gravity model gets wrong.
  double link_integral_gain = 2.0;
  double link_integral_limit = 0.005;
  // rad: the integral runs only while the link is this close to the reference.
  double link_integral_band = 0.005;
  // Torque mode, a series elastic actuator's torque loop: the commanded
  // torque plus the gravity model is the spring torque the motor servoes,
  // measured by the spring's deflection (with the stiffness the robot
  // believes). Proportional gain on the spring torque error (1: twice the
  // error goes to the motor) and damping of the deflection rate, N·m·s/rad.
  // Baxter's own gains are not published. 3 leaves a quarter of the gears'
  // dry friction in the delivered torque (1 to 2 N·m without the loop); at 5
  // the impedance controller's arm rang at about 45 Hz with the pen up, and
  // 0 is the open loop (gear friction subtracted from every command).
  double torque_mode_spring_gain = 3.0;
  JointArray torque_mode_spring_damping{15, 15, 12, 12, 2, 2, 2};
  // Velocity mode: the time constant, s, of a first-order lag with which the
  // joints' velocity reference follows the command; the reference position
  // is its integral, held by the same loops as position mode. Baxter's
  // velocity loop is not published: 0 (the default) follows the command at
  // once. The thesis saw its joints follow "with a small shift in time" and
  // its rectangles' corners rounded (section 8.3.1); its scenarios use 0.1 s,
  // which rounds a corner by about half of speed × time constant.
  double velocity_mode_time_constant = 0.0;
  // Position and velocity modes: rad by which the reference may lead its
  // link in the direction of a move before it waits for it (0: no bound).
  // Without it the link, once behind, ran faster than the speed asked to
  // catch up: a velocity step overshot by 20-40 %, above the joint's limit
  // for one at the limit. 0.01 rad holds the peak within 10 % of it; larger
  // leads come only from a load, which the reference does not give way to.
  double reference_lead_limit = 0.01;

  // Every field, for scenarios (see scenario/yaml_fields.h for the archive).
  template <class Archive>
  void serialize(Archive& a) {
    a.numbers("motor_stiffness", motor_stiffness, 0, 1e5);
    a.numbers("motor_damping", motor_damping, 0, 1e4);
    a.numbers("link_damping", link_damping, 0, 1e4);
    a.number("link_integral_gain", link_integral_gain, 0, 100);
    a.number("link_integral_limit", link_integral_limit, 0, 0.5);
    a.number("link_integral_band", link_integral_band, 0, 0.5);
    a.number("torque_mode_spring_gain", torque_mode_spring_gain, 0, 100);
    a.numbers("torque_mode_spring_damping", torque_mode_spring_damping, 0, 1e4);
    a.number("velocity_mode_time_constant", velocity_mode_time_constant, 0, 1);
    a.number("reference_lead_limit", reference_lead_limit, 0, 1);
  }
};

// Ink from the felt tip into the paper texture.
struct InkConfig {
  double force_threshold = 0.5;        // N, least normal force that leaves ink
  double width_at_threshold = 0.001;   // m, stroke width at the threshold
  double width_at_full_force = 0.003;  // m
  double full_force = 8.0;             // N, force at which the width stops growing

  template <class Archive>
  void serialize(Archive& a) {
    a.number("force_threshold", force_threshold, 0.01, 50);
    a.number("width_at_threshold", width_at_threshold, 0.0001, 0.02);
    a.number("width_at_full_force", width_at_full_force, 0.0001, 0.02);
    a.number("full_force", full_force, 0.02, 100);
    a.check(full_force > force_threshold, "full_force", "must exceed force_threshold");
  }
};

// Picture effects of the simulated camera, seeded.
struct CameraEffects {
  double noise_sigma = 0.0;  // grey levels (0-255) of Gaussian noise per pixel
  double blur_sigma = 0.0;   // px, Gaussian blur
  double exposure = 1.0;     // gain on the pixel values

  template <class Archive>
  void serialize(Archive& a) {
    a.number("noise_sigma", noise_sigma, 0, 50);
    a.number("blur_sigma", blur_sigma, 0, 20);
    a.number("exposure", exposure, 0.05, 5);
  }
};

// Ways the twin differs from what the robot's software believes.
struct Perturbations {
  // Camera mounting error: the real camera sits at this pose in the nominal
  // camera frame (mm and degrees as one would state it: x y z, roll pitch yaw).
  Eigen::Vector3d camera_offset_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_rotation_deg = Eigen::Vector3d::Zero();
  // The camera's true intrinsics differ from the reported ones by these
  // (focal lengths scaled, principal point shifted in px).
  double focal_length_scale = 1.0;
  double principal_point_shift_x = 0.0;
  double principal_point_shift_y = 0.0;
  // True spring stiffness relative to the nominal one.
  double spring_stiffness_scale = 1.0;
  // Pen tip on paper sliding friction coefficient.
  double pen_friction = 0.3;
  // Sensor noise: measured effort (N·m) and joint position (rad), 1 sigma.
  double effort_noise_sigma = 0.05;
  double position_noise_sigma = 0.0;
  // rad, the step of the joint position readings. Baxter's published
  // joint_states positions are whole multiples of 2 pi / 16384 (a 14-bit
  // encoder; inferred from recorded bags, no specification states it);
  // 0 reads them exactly.
  double position_resolution = 2.0 * M_PI / 16384.0;
  // Relative error of the robot's own mass model (its gravity compensation),
  // each link's mass scaled by 1 + e, e uniform in [-error, +error].
  double gravity_model_mass_error = 0.04;
  // mrad, the joint encoders' calibration error: each joint of each arm
  // reads its true position plus an offset uniform in [-this, +this],
  // drawn from the seed (Baxter's own joint loops servo on the same
  // readings, so the arm stands off by it where commanded).
  double joint_offset_mrad = 0.0;
  // A person moves the sheet (paper, dots and ink) in its own plane during
  // the run: at sheet_move_time_s of the twin's time (0: never), at the
  // first tick after it with the pen off the paper, by sheet_move_mm along
  // the sheet's own x and y and sheet_move_deg about its normal through
  // the drawing zone's centre (SheetInk::moveSheetInPlane).
  double sheet_move_time_s = 0.0;
  std::array<double, 2> sheet_move_mm{0.0, 0.0};
  double sheet_move_deg = 0.0;
  // mm, where the pen's tip truly is from where the robot's model puts it,
  // in the pen's own frame (z along the pen, away from the gripper): a pen
  // held off-centre or tilted in the gripper (x, y) or longer than its
  // model (z). The pen's body, its tip and its contact are moved by it.
  Eigen::Vector3d pen_tip_offset_mm = Eigen::Vector3d::Zero();
  // The pen slips in the gripper: at the first tick after pen_slip_time_s
  // (0: never) with the pen pressing on the paper, it slides along its own
  // axis by pen_slip_mm (negative: into the gripper, the tip nearer the
  // hand), and stays so; the robot's model does not know.
  double pen_slip_time_s = 0.0;
  double pen_slip_mm = 0.0;
  // The left hand camera's lens (plumb_bob k1, k2, p1, p2, k3 on the
  // normalised image coordinates, as Baxter's camera_info states it; its
  // factory calibration: 0.02909, -0.08375, -0.00109, 0.00255, 0.03253):
  // every picture is drawn through it. Reported (the camera's calibration
  // knows it, camera_info's D), the backend takes it out of the pictures as
  // the ROS backend does; not reported, the core sees the distorted picture
  // as a pinhole's.
  std::array<double, 5> lens_distortion{0.0, 0.0, 0.0, 0.0, 0.0};
  bool lens_distortion_reported = true;

  template <class Archive>
  void serialize(Archive& a) {
    a.point("camera_offset_mm", camera_offset_mm, -50, 50);
    a.point("camera_rotation_deg", camera_rotation_deg, -10, 10);
    a.number("focal_length_scale", focal_length_scale, 0.8, 1.2);
    a.number("principal_point_shift_x", principal_point_shift_x, -50, 50);
    a.number("principal_point_shift_y", principal_point_shift_y, -50, 50);
    a.number("spring_stiffness_scale", spring_stiffness_scale, 0.2, 5);
    a.number("pen_friction", pen_friction, 0, 2);
    a.number("effort_noise_sigma", effort_noise_sigma, 0, 5);
    a.number("position_noise_sigma", position_noise_sigma, 0, 0.01);
    a.number("position_resolution", position_resolution, 0, 0.01);
    a.number("gravity_model_mass_error", gravity_model_mass_error, 0, 0.5);
    a.number("joint_offset_mrad", joint_offset_mrad, 0, 50);
    a.number("sheet_move_time_s", sheet_move_time_s, 0, 3600);
    a.numbers("sheet_move_mm", sheet_move_mm, -100, 100);
    a.number("sheet_move_deg", sheet_move_deg, -30, 30);
    a.point("pen_tip_offset_mm", pen_tip_offset_mm, -30, 30);
    a.number("pen_slip_time_s", pen_slip_time_s, 0, 3600);
    a.number("pen_slip_mm", pen_slip_mm, -20, 20);
    a.numbers("lens_distortion", lens_distortion, -1, 1);
    a.boolean("lens_distortion_reported", lens_distortion_reported);
  }
};

// The felt tip on the paper (README, "The felt tip on the paper": where each
// figure comes from): MuJoCo's soft contact along the normal, frictionless in
// MuJoCo's solver, with Coulomb friction applied outside it
// (sim/pen_friction.h); tests/contact_fixture_test.cc holds it to contact
// without loss, a steady force and Coulomb friction while it slides.
struct PenContactConfig {
  // Friction in MuJoCo's constraint solver (condim 3, the cone below) instead
  // of Coulomb friction applied outside it on a frictionless contact
  // (sim/pen_friction.h).
  bool solver_friction = false;
  // With solver_friction: elliptic friction cone (true) or MuJoCo's pyramidal approximation,
  // whose edges mix the normal and the sliding velocity and lift a sliding
  // tip off the paper.
  bool elliptic_cone = true;
  // Ratio of the friction constraints' impedance to the normal one's
  // (MuJoCo's impratio; used with the elliptic cone).
  double impratio = 1.0;
  // solref: time constant (s) and damping ratio of the contact's reference
  // response (0.97 mm indentation at 4 N on the arm's 6.69 kg at the tip).
  // With solver_friction its damping, 2 / (impedance x time constant), also
  // sets how hard a sliding tip is pushed off the paper by MuJoCo's convex
  // contact model.
  double time_constant = 0.03;
  double damping_ratio = 1.0;
  // solimp: impedance at zero and at full indentation, and the indentation
  // (m) over which it rises.
  double impedance_min = 0.3;
  double impedance_max = 0.95;
  double impedance_width = 0.003;

  template <class Archive>
  void serialize(Archive& a) {
    a.boolean("solver_friction", solver_friction);
    a.boolean("elliptic_cone", elliptic_cone);
    a.number("impratio", impratio, 0.01, 1000);
    a.number("time_constant", time_constant, 0.002, 1);
    a.number("damping_ratio", damping_ratio, 0.05, 10);
    a.number("impedance_min", impedance_min, 0.0001, 0.9999);
    a.number("impedance_max", impedance_max, 0.0001, 0.9999);
    a.scaled("impedance_width_mm", impedance_width, 1000.0, 0.01, 50);
    a.check(impedance_min <= impedance_max, "impedance_min", "is above impedance_max");
  }
};

// Only the simulation has it: the robot's program is given a DrawingSetup
// (scenario/scenario.h) and learns the rest by measuring. control_period and
// initial_pose are the set-up's, copied in when a scenario is loaded.
struct TwinConfig {
  SceneConfig scene;
  SeriesElasticConfig actuators;
  JointControllerGains gains;
  InkConfig ink;
  CameraEffects camera_effects;
  Perturbations perturbations;
  PenContactConfig pen_contact;
  double physics_timestep = 0.001;             // s, also Baxter's joint-control period
  double control_period = 0.002;               // s, the user's control tick (500 Hz)
  double command_timeout = 0.2;                // s, Baxter's joint_command_timeout
  double position_speed_ratio = 0.3;           // Baxter's default set_speed_ratio
  std::string initial_pose = "drawing_ready";  // from models/poses.yaml
  std::uint64_t seed = 1;
  // The table, the drawing board and the sheet in the scene; false: an
  // empty room (the served twin's --scene empty; a drawing needs them).
  bool workspace = true;

  // The fields a scenario's "twin" section holds (the scene, the
  // perturbations and the seed have sections of their own: bindTwin).
  template <class Archive>
  void serialize(Archive& a) {
    a.number("physics_timestep", physics_timestep, 1e-4, 0.001);
    a.number("command_timeout", command_timeout, 0.01, 5);
    a.number("position_speed_ratio", position_speed_ratio, 0, 1);
    a.object("actuators", actuators);
    a.object("joint_control", gains);
    a.object("ink", ink);
    a.object("pen_contact", pen_contact);
  }
};

// A TwinConfig as a scenario lays it out: "seed", "scene", "perturbations"
// (with the camera's picture effects as "camera") and "twin" at the root.
template <class Archive>
void bindTwin(Archive& root, TwinConfig& twin) {
  root.integer("seed", twin.seed, 0, std::uint64_t{1} << 30);
  root.object("scene", twin.scene);
  root.group("perturbations", [&](auto& p) {
    twin.perturbations.serialize(p);
    p.object("camera", twin.camera_effects);
  });
  root.object("twin", twin);
}

}  // namespace baxter
