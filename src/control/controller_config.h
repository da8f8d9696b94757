// Every gain of every drawing controller as plain data, with the thesis's
// values by default where it gives them (METHOD.md §5), so that scenarios
// can choose a controller and its gains by name without knowing the control
// code.
// Rates are per second; the thesis's per-cycle figures are restated for its
// 2 ms cycle next to each of them.
#pragma once

#include <array>
#include <string>
#include <utility>

namespace baxter {

// Seven per-joint values, order s0 s1 e0 e1 w0 w1 w2.
using JointGains = std::array<double, 7>;

// The controllers a scenario can choose.
enum class ControllerType {
  kPosition,     // IK joint positions in Baxter's position mode (baseline)
  kVelocity,     // the thesis's velocity controller with force-adaptive height (Algorithm 4)
  kJointTorque,  // the thesis's joint-space torque controller (eq. 27)
  kImpedance,    // operational-space impedance with a contact force loop (the thesis's future work)
};

// The names scenarios write.
inline constexpr std::pair<ControllerType, const char*> kControllerTypeNames[] = {
    {ControllerType::kPosition, "position"},
    {ControllerType::kVelocity, "velocity"},
    {ControllerType::kJointTorque, "torque"},
    {ControllerType::kImpedance, "impedance"}};

// "position", "velocity", "torque" or "impedance", as scenarios write them.
const char* controllerTypeName(ControllerType type);

// The type a scenario names; throws std::invalid_argument naming the value
// and the accepted names.
ControllerType controllerTypeFromName(const std::string& name);

// The differential inverse kinematics of METHOD.md eq. 23 and its additions.
struct InverseKinematicsConfig {
  double position_gain = 100.0;     // K_sp, 1/s
  double orientation_gain = 100.0;  // K_nsp, 1/s
  // False: eq. 23 as printed, the orientation step Jor'^+ K_nsp dx_or'
  // projected into the position task's null space. True: the exact
  // task-priority solution (Jor' N)^+ (K_nsp dx_or' - Jor' dq_position),
  // which also cancels the tilt the position motion causes.
  bool exact_orientation_priority = false;
  // The thesis clamps each joint step at 0.001 rad per 2 ms cycle.
  double max_joint_speed = 0.5;  // rad/s
  // Damping of the pseudo-inverses far from singularities (the thesis's
  // "small lambda"), in the units of J J^T (m^2 for the position rows).
  double damping = 1e-4;
  // Extra damping that grows as the smallest singular value of a task's
  // Jacobian falls below singular_value_threshold (m or rad per rad).
  double singular_damping = 0.01;
  double singular_value_threshold = 0.04;
  // rad: the desired joint positions never come closer to a joint limit.
  double joint_limit_margin = 0.05;
  // rad: inside this zone (measured from the margin) a null-space motion
  // pushes the joint away from its limit, up to joint_limit_speed.
  double joint_limit_zone = 0.3;
  double joint_limit_speed = 0.2;  // rad/s
  // The IK reports the target unreachable when its pen tip stays farther
  // than unreachable_distance from the target for unreachable_time.
  double unreachable_distance = 0.02;  // m
  double unreachable_time = 0.3;       // s

  // Every field, for scenarios (see scenario/yaml_fields.h for the archive).
  template <class Archive>
  void serialize(Archive& a) {
    a.number("position_gain", position_gain, 0, 1e4);
    a.number("orientation_gain", orientation_gain, 0, 1e4);
    a.boolean("exact_orientation_priority", exact_orientation_priority);
    a.number("max_joint_speed", max_joint_speed, 0.01, 4.0);
    a.number("damping", damping, 0, 1);
    a.number("singular_damping", singular_damping, 0, 1);
    a.number("singular_value_threshold", singular_value_threshold, 0, 1);
    a.number("joint_limit_margin", joint_limit_margin, 0, 0.5);
    a.number("joint_limit_zone", joint_limit_zone, 0, 1.5);
    a.number("joint_limit_speed", joint_limit_speed, 0, 4.0);
    a.number("unreachable_distance", unreachable_distance, 0.001, 1.0);
    a.number("unreachable_time", unreachable_time, 0.01, 60);
  }
};

// Checks every controller runs around its law.
struct SafetyConfig {
  double pen_force_limit = 20.0;  // N, pressing force that stops the drawing
  // rad: a measured joint this close to a limit stops the drawing (the
  // commands stay joint_limit_margin of the IK away from it).
  double joint_limit_stop_margin = 0.01;
  // rad/s: velocity commands are clamped here (and to the URDF's limits);
  // in torque mode a joint moving faster is braked.
  JointGains max_joint_speed{1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0};
  double overspeed_braking = 20.0;  // N·m·s/rad per rad/s above max_joint_speed
  // N·m/rad: in torque mode a joint inside the IK's joint-limit margin is
  // pushed back by this stiffness.
  double joint_limit_wall_stiffness = 100.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.number("pen_force_limit", pen_force_limit, 1, 200);
    a.number("joint_limit_stop_margin", joint_limit_stop_margin, 0, 0.5);
    a.numbers("max_joint_speed", max_joint_speed, 0.01, 4.0);
    a.number("overspeed_braking", overspeed_braking, 0, 1000);
    a.number("joint_limit_wall_stiffness", joint_limit_wall_stiffness, 0, 1e4);
  }
};

// How the pressing force is read from Baxter's endpoint wrench estimate.
struct ForceEstimateConfig {
  // s, first-order low-pass on the force (noise of the effort sensors).
  double filter_time_constant = 0.01;
  // Baxter's estimate carries the error of its gravity model (a few newtons):
  // while the pen is up the estimate is taken as that bias and removed.
  bool tare_while_pen_up = true;
  double tare_time_constant = 0.2;  // s
  // N: a pen-up estimate farther than this from the bias is taken for a
  // touch (a sheet higher than believed), not for bias, and left out.
  double tare_gate = 1.5;
  // m/s: the tare runs only while the pen tip moves slower than this, so
  // that what is left of the arm's own inertial torques is not taken for bias.
  double tare_speed_max = 0.05;
  // Baxter's estimate is static: it counts the arm's own inertial, Coriolis
  // and joint damping torques as contact force. With this on they are
  // removed with the URDF's dynamics (H ddq + C dq + damping dq).
  bool compensate_arm_dynamics = true;

  template <class Archive>
  void serialize(Archive& a) {
    a.number("filter_time_constant", filter_time_constant, 0, 10);
    a.boolean("tare_while_pen_up", tare_while_pen_up);
    a.number("tare_time_constant", tare_time_constant, 0.001, 60);
    a.number("tare_gate", tare_gate, 0, 50);
    a.number("tare_speed_max", tare_speed_max, 0, 1);
    a.boolean("compensate_arm_dynamics", compensate_arm_dynamics);
  }
};

// The position-mode baseline.
struct PositionControllerConfig {
  // Baxter's set_speed_ratio for the drawing: PositionController::start
  // sets it through RobotBackend::setPositionSpeedRatio. At 1 the
  // robot's own rate limit (ratio x 1.5 rad/s) stays above the IK's
  // 0.5 rad/s, so the IK alone shapes the motion.
  double speed_ratio = 1.0;
  // m, how far below the estimated sheet the pen's target goes while it
  // draws: the arm's series elastic joints turn the depth into the pen's
  // force (no force loop), and the depth covers the estimate's error. With
  // the touched sheet (session.sheet_estimate visual_then_touch, within
  // 0.1 mm of the paper) the thesis's position drawings press with 4-6 N at
  // 1.3 mm, 10 N at 1.5 mm and 3 N at 1.1 mm: the force is that steep.
  double press_depth = 0.0013;
  // s, the time the target takes to go down to that depth at a stroke's
  // start (and back up at its end).
  double press_ramp_time = 0.2;

  template <class Archive>
  void serialize(Archive& a) {
    a.number("speed_ratio", speed_ratio, 0.01, 1.0);
    a.scaled("press_depth_mm", press_depth, 1000.0, 0, 50);
    a.number("press_ramp_time", press_ramp_time, 0, 5);
  }
};

// Algorithm 4: the reference height follows the pressing force.
struct ForceAdaptiveHeightConfig {
  double contact_force_max = 5.0;   // N, above it the reference moves away from the sheet
  double contact_force_min = 3.5;   // N, below it the reference moves into the sheet
  double height_offset_max = 0.10;  // m, largest shift from the planned height (dz_max)
  // m/s per N: the thesis's k = 3e-5 m/N per 2 ms cycle.
  double height_speed_per_newton = 0.015;
  // N: the band is narrowed by this on each side for the estimated force, so
  // that the true force stays inside [min, max] while the estimate is off by
  // less. Algorithm 4 as printed has 0; the force then settles at the band's
  // edge it entered by (the upper one after the landing), where any estimate
  // error puts it outside.
  double force_estimate_margin = 0.5;
  // Keep the height found on one stroke for the next ones (and the pen-up
  // moves between them), so that later strokes start on the paper.
  bool keep_offset_between_strokes = true;

  template <class Archive>
  void serialize(Archive& a) {
    a.number("contact_force_min", contact_force_min, 0, 50);
    a.number("contact_force_max", contact_force_max, 0, 50);
    a.number("height_offset_max", height_offset_max, 0, 0.5);
    a.number("height_speed_per_newton", height_speed_per_newton, 0, 1);
    a.number("force_estimate_margin", force_estimate_margin, 0, 10);
    a.boolean("keep_offset_between_strokes", keep_offset_between_strokes);
    a.check(contact_force_min < contact_force_max, "contact_force_min", "must be below contact_force_max");
    a.check(contact_force_min + force_estimate_margin < contact_force_max - force_estimate_margin,
            "force_estimate_margin", "leaves no band between contact_force_min and contact_force_max");
  }
};

// The thesis's joint-space torque controller, eq. 27.
struct JointTorqueConfig {
  // N·m/rad. The thesis prints Kp = diag(98, 42, 42, 3?, 168, 112, 56) with
  // the e1 value garbled; 42 is used: the text calls only s1 soft, e1 has the
  // same Kv as e0 (28), and every other Kp is a multiple of 14.
  JointGains stiffness{98, 42, 42, 42, 168, 112, 56};
  // N·m per (rad per velocity_period): the thesis's Kv as printed.
  JointGains damping{8, 14, 28, 28, 105, 91, 28};
  // s. The thesis's joint velocity is the difference of successive joint
  // positions of its 500 Hz loop, rad per 2 ms, not rad/s: Kv times this
  // period is the damping in N·m·s/rad (0.016-0.21). That is the range of
  // Rethink's own joint-spring example for Baxter's torque mode (damping
  // 0.1 by default, at most 1-10), where the printed values read as
  // N·m·s/rad (8-105) brake the wrist's 0.0008-0.06 kg·m² within 0.03-3 ms
  // and ring at the torque limit at any loop rate Baxter offers (README,
  // "The joint torque controller's damping"). 1 reads Kv as N·m·s/rad.
  double velocity_period = 0.002;
  // N pushing the pen into the paper while drawing (the thesis's Fz = -4 N,
  // whose sheet z points out of the paper).
  double pen_push_force = 4.0;
  // The thesis does not say how the push comes in. A step of 4 N through J'
  // when the stroke starts throws a pen that still lags centimetres above
  // the paper down onto it (14-17 N peaks). It grows instead as the target
  // comes down the last push_ramp_height above the paper (m), and changes
  // by at most pen_push_force per push_ramp_time (s).
  double push_ramp_height = 0.01;
  double push_ramp_time = 0.2;
  double torque_limit = 5.0;  // N·m, every joint
  // s, first-order low-pass on the finite-difference joint velocities (the
  // thesis mentions filters of unknown characteristics on them).
  double velocity_filter_time_constant = 0.0;
  // Baxter adds its own gravity compensation in torque mode: G(q) is then
  // not added again. False when the session suppresses it.
  bool robot_compensates_gravity = true;

  template <class Archive>
  void serialize(Archive& a) {
    a.numbers("stiffness", stiffness, 0, 5000);
    a.numbers("damping", damping, 0, 1000);
    a.number("velocity_period", velocity_period, 1e-4, 1);
    a.number("pen_push_force", pen_push_force, 0, 50);
    a.number("push_ramp_height", push_ramp_height, 0, 0.3);
    a.number("push_ramp_time", push_ramp_time, 0, 5);
    a.number("torque_limit", torque_limit, 0, 50);
    a.number("velocity_filter_time_constant", velocity_filter_time_constant, 0, 1);
    a.boolean("robot_compensates_gravity", robot_compensates_gravity);
  }
};

// Operational-space impedance: stiff in the sheet plane, soft along the
// normal with a contact force set-point, posture in the null space.
struct ImpedanceConfig {
  // N/m, along the sheet's x and y. 5000: the felt tip's friction (about
  // 1.2 N at 4 N) acts all the time and at 3000 pulled the slow circle and
  // rectangle about a millimetre off the path (README, "The felt tip on the
  // paper").
  double plane_stiffness = 5000.0;
  double normal_stiffness_pen_up = 2000.0;  // N/m, along the normal while the pen is up
  double normal_stiffness = 300.0;          // N/m, along the normal while drawing
  // Damping ratios, each from the inertia of its own direction. The plane's
  // is above 1 so that the pen does not stick and slip on the paper.
  double damping_ratio = 1.5;
  double normal_damping_ratio = 3.0;  // while drawing: a well damped landing and contact
  double tilt_stiffness = 20.0;       // N·m/rad, pen axis tilt from the sheet normal
  double tilt_damping_ratio = 1.0;
  double contact_force = 4.0;  // N, pressing force set-point
  // Proportional force feedback, N per N of force error. Off: it acts on an
  // estimate that lags the contact by tens of milliseconds and makes the
  // landing ring; the set-point and the integral do the work.
  double force_gain = 0.0;
  // Integral force feedback: in contact the normal equilibrium moves into
  // the paper at this speed per newton missing (m/s per N); with the soft
  // normal stiffness that is an integral gain of normal_stiffness times it.
  double force_integral_speed = 0.06;
  // m: the equilibrium stays this close to the pen (anti-windup).
  double equilibrium_lead_max = 0.01;
  // m/s: before the pen touches, the equilibrium moves into the paper at
  // this speed (the search for a sheet lower than believed).
  double landing_speed = 0.03;
  // N: the pen counts as touching above the first, no longer below the second.
  double contact_detection_force = 1.0;
  double contact_release_force = 0.3;
  double height_offset_max = 0.10;  // m, largest shift from the planned height
  bool keep_offset_between_strokes = true;
  // s over which the normal stiffness and the force set-point change when the
  // pen goes down or up.
  double transition_time = 0.05;
  // Null-space posture toward the IK's joint positions.
  JointGains posture_stiffness{30, 30, 15, 15, 4, 4, 2};  // N·m/rad
  JointGains posture_damping{6, 6, 3, 3, 0.6, 0.6, 0.3};  // N·m·s/rad
  JointGains torque_limit{20, 20, 15, 15, 6, 6, 4};       // N·m
  // Each direction's force is turned into the acceleration it asks for and
  // back through the whole task inertia, so that a move along the paper
  // does not push or pull the pen along the normal (the arm's inertia
  // couples them: about 0.2 kg between base x and z in the drawing pose).
  bool decouple_directions = true;
  // Feedback of the measured spring torques (per N·m of shortfall): the
  // torque that reaches each link is closed on what was asked plus the
  // URDF's G(q), which overcomes the gears' dry friction (torque mode
  // otherwise subtracts it from the command) and Baxter's gravity model
  // error. Baxter's torque mode servoes each series spring on the command
  // already (the twin's, TwinConfig joint_control torque_mode_spring_gain 3,
  // leaves a quarter of the gears' friction): 1 here takes out most of the
  // rest and the gravity model's error (the true force in band 0.97-0.99 of
  // the thesis's drawings); 2 with a spring servo of 5 pulled the lines
  // about a millimetre off. On the real arm the s1 support spring carries
  // weight outside the series spring, which this loop would fight until it
  // is modelled.
  double effort_feedback_gain = 1.0;
  // Adds C(q, dq) dq from the URDF (the thesis neglected it).
  bool compensate_coriolis = true;
  bool robot_compensates_gravity = true;  // as JointTorqueConfig

  template <class Archive>
  void serialize(Archive& a) {
    a.number("plane_stiffness", plane_stiffness, 0, 1e5);
    a.number("normal_stiffness", normal_stiffness, 0, 1e5);
    a.number("normal_stiffness_pen_up", normal_stiffness_pen_up, 0, 1e5);
    a.number("damping_ratio", damping_ratio, 0, 10);
    a.number("normal_damping_ratio", normal_damping_ratio, 0, 10);
    a.number("tilt_stiffness", tilt_stiffness, 0, 1000);
    a.number("tilt_damping_ratio", tilt_damping_ratio, 0, 10);
    a.number("contact_force", contact_force, 0, 50);
    a.number("force_gain", force_gain, 0, 10);
    a.number("force_integral_speed", force_integral_speed, 0, 1);
    a.number("equilibrium_lead_max", equilibrium_lead_max, 0, 0.2);
    a.number("landing_speed", landing_speed, 0.001, 0.5);
    a.number("contact_detection_force", contact_detection_force, 0, 50);
    a.number("contact_release_force", contact_release_force, 0, 50);
    a.number("height_offset_max", height_offset_max, 0, 0.5);
    a.boolean("keep_offset_between_strokes", keep_offset_between_strokes);
    a.number("transition_time", transition_time, 0, 5);
    a.numbers("posture_stiffness", posture_stiffness, 0, 1000);
    a.numbers("posture_damping", posture_damping, 0, 1000);
    a.numbers("torque_limit", torque_limit, 0, 100);
    a.boolean("decouple_directions", decouple_directions);
    a.number("effort_feedback_gain", effort_feedback_gain, 0, 20);
    a.boolean("compensate_coriolis", compensate_coriolis);
    a.boolean("robot_compensates_gravity", robot_compensates_gravity);
    a.check(contact_release_force < contact_detection_force, "contact_release_force",
            "must be below contact_detection_force");
  }
};

// One controller with all its gains: what a scenario's "controller" entry
// becomes.
struct ControllerConfig {
  ControllerType type = ControllerType::kVelocity;
  InverseKinematicsConfig ik;
  SafetyConfig safety;
  ForceEstimateConfig force;
  PositionControllerConfig position;
  ForceAdaptiveHeightConfig velocity;
  JointTorqueConfig joint_torque;
  ImpedanceConfig impedance;

  template <class Archive>
  void serialize(Archive& a) {
    a.choice("type", type, kControllerTypeNames);
    a.object("ik", ik);
    a.object("safety", safety);
    a.object("force", force);
    a.object("velocity", velocity);
    a.object("torque", joint_torque);
    a.object("impedance", impedance);
    a.object("position", position);
  }
};

}  // namespace baxter
