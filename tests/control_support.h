// A test rig for the drawing controllers in the twin: places the pen with
// the twin's own position moves, hands the arm to a controller, feeds it a
// pen trajectory tick by tick as a session would, and logs every tick with
// the twin's ground truth for the checks.
#pragma once

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "control/controller_factory.h"
#include "mujoco_twin.h"
#include "twin_motion.h"
#include "vision/pose_solver.h"

namespace baxter::test {

// Heap allocations of this thread, counted by a test binary that replaces
// operator new (control_test does; under AddressSanitizer, through the
// sanitizer's allocation hook); zero elsewhere. Per thread: the twin has
// threads of its own (its renderer is made in the background while the arm
// moves), and what they allocate is no control tick's.
inline thread_local long allocation_count = 0;

// One logged control tick.
struct ControlTick {
  double time = 0.0;                   // s
  PenSample reference;                 // believed sheet frame
  Eigen::Vector3d tip_in_sheet;        // m, the true pen tip in the believed sheet frame
  double true_force = 0.0;             // N, SimulationTruth::truePenForce
  double estimated_force = 0.0;        // N, the controller's pressing force
  double height_offset = 0.0;          // m
  JointVector position;                // rad, measured
  JointVector velocity;                // rad/s, measured
  JointVector effort;                  // N·m, measured
  Eigen::Matrix<double, 6, 1> wrench;  // Baxter's end-point wrench estimate, base frame
  JointVector torque;                  // N·m, commanded (torque mode)
  CommandMode mode = CommandMode::kPosition;
  ControlStatus status = ControlStatus::kOk;
};

// A straight segment at constant speed, one sample per period, starting
// one period after a (a is where the previous piece ended).
inline void appendLine(std::vector<PenSample>& samples, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double speed, bool drawing, double period = 0.002) {
  const int ticks = std::max(1, static_cast<int>(std::ceil((b - a).norm() / speed / period)));
  const Eigen::Vector3d velocity = (b - a) / (ticks * period);
  for (int t = 1; t <= ticks; ++t) {
    PenSample sample;
    sample.position = a + (b - a) * t / ticks;
    sample.velocity = t < ticks ? velocity : Eigen::Vector3d::Zero();
    sample.drawing = drawing;
    sample.stroke = drawing ? 0 : -1;
    samples.push_back(sample);
  }
}

// The pen held still at a point for seconds.
inline void appendHold(std::vector<PenSample>& samples, const Eigen::Vector3d& point, double seconds,
                       bool drawing, double period = 0.002) {
  const int ticks = static_cast<int>(seconds / period);
  for (int t = 0; t < ticks; ++t) {
    PenSample sample;
    sample.position = point;
    sample.drawing = drawing;
    sample.stroke = drawing ? 0 : -1;
    samples.push_back(sample);
  }
}

// A pen-up move from a to b over seconds with a minimum-jerk profile (as a
// planner's travel moves are), one sample per period.
inline void appendSmoothMove(std::vector<PenSample>& samples, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, double seconds, double period = 0.002) {
  const int ticks = std::max(1, static_cast<int>(seconds / period));
  for (int t = 1; t <= ticks; ++t) {
    const double u = static_cast<double>(t) / ticks;
    PenSample sample;
    sample.position = a + (b - a) * (u * u * u * (10 - 15 * u + 6 * u * u));
    sample.velocity = (b - a) * (30 * u * u * (1 - u) * (1 - u)) / (ticks * period);
    samples.push_back(sample);
  }
}

// How one stroke's pen force went: from the first tick the pen touched the
// paper while drawing to the stroke's end.
struct StrokeForce {
  int stroke = -1;
  double first_contact_delay = 0.0;  // s from the stroke's start
  int ticks = 0;                     // drawing ticks from the first contact on
  int in_band = 0;                   // of those, with the true force inside [low, high]
  double max_force = 0.0;            // N, true, over the whole stroke
  double mean_force = 0.0;           // N, true, from the first contact on
};

// The pen force of every stroke in a log.
inline std::vector<StrokeForce> strokeForces(const std::vector<ControlTick>& log, double low, double high,
                                             double period = 0.002) {
  std::vector<StrokeForce> strokes;
  int current = -1, stroke_start = 0;
  bool touched = false;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const ControlTick& tick = log[i];
    if (!tick.reference.drawing) {
      current = -1;
      continue;
    }
    if (current < 0) {
      strokes.push_back({});
      strokes.back().stroke = static_cast<int>(strokes.size()) - 1;
      current = strokes.back().stroke;
      stroke_start = static_cast<int>(i);
      touched = false;
    }
    StrokeForce& s = strokes.back();
    s.max_force = std::max(s.max_force, tick.true_force);
    if (!touched && tick.true_force > 0) {
      touched = true;
      s.first_contact_delay = (static_cast<int>(i) - stroke_start) * period;
    }
    if (touched) {
      ++s.ticks;
      s.in_band += tick.true_force >= low && tick.true_force <= high;
      s.mean_force += tick.true_force;
    }
  }
  for (StrokeForce& s : strokes) s.mean_force = s.ticks > 0 ? s.mean_force / s.ticks : 0.0;
  return strokes;
}

// The twin, one controller and the sheet pose the controller believes.
class ControlRig {
 public:
  ControlRig(const TwinConfig& twin_config, const ControllerConfig& controller_config,
             const Eigen::Isometry3d& believed_rMo)
      // No picture is taken: no renderer is made.
      : twin_(twin_config, "", "", TwinRendering::kOnFirstPicture),
        chain_(twin_.scene().robot().armChain("base", "right_pen_tip")),
        config_(controller_config),
        rMo_(believed_rMo) {
    controller_ = makeController(config_, chain_);
  }

  MujocoTwin& twin() { return twin_; }
  const ArmChain& chain() const { return chain_; }
  const ControllerConfig& config() const { return config_; }
  DrawingController& controller() { return *controller_; }
  const std::vector<ControlTick>& log() const { return log_; }
  double meanUpdateMicroseconds() const { return ticks_ > 0 ? update_seconds_ / ticks_ * 1e6 : 0.0; }
  long allocationsInUpdate() const { return allocations_; }

  // Brings the pen to a point of the believed sheet frame with the twin's
  // own position moves (not the controller), lets it settle, then hands the
  // arm to the controller (reset with the state there).
  void placePen(const Eigen::Vector3d& point_in_sheet, double seconds = 1.5) {
    RobotState state;
    twin_.read(state);
    PoseTarget target;
    target.pose = rMo_ * Eigen::Translation3d(point_in_sheet);
    target.free_rotation_about_z = true;
    const PoseSolution solution = solvePose(chain_, target, state.right.position);
    if (!solution.converged) throw std::runtime_error("start point out of reach in the test");
    moveRightArm(twin_, solution.q, seconds);
    holdFor(twin_, 0.3);
    twin_.read(state);
    controller_->start(twin_, state);
  }

  // Runs the controller along the samples (believed sheet frame), one tick
  // each; stops early on a status other than kOk (as a session would).
  ControlStatus run(const std::vector<PenSample>& samples) {
    ControlInput input;
    ControlOutput output;
    input.rMo = rMo_;
    input.period = twin_.controlPeriod();
    log_.reserve(log_.size() + samples.size());
    const Eigen::Isometry3d oMr = rMo_.inverse();
    for (const PenSample& sample : samples) {
      twin_.read(input.state);
      input.target = toRobotFrame(sample, rMo_);
      const long allocations_before = allocation_count;
      const auto start = std::chrono::steady_clock::now();
      controller_->update(input, output);
      update_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      allocations_ += allocation_count - allocations_before;
      ++ticks_;
      ControlTick tick;
      tick.time = input.state.time;
      tick.reference = sample;
      tick.tip_in_sheet = oMr * twin_.truePenTip();
      tick.true_force = twin_.truePenForce();
      tick.estimated_force = output.normal_force;
      tick.height_offset = output.height_offset;
      tick.position = input.state.right.position;
      tick.velocity = input.state.right.velocity;
      tick.effort = input.state.right.effort;
      tick.wrench = input.state.endpoint.wrench;
      tick.torque = output.commanded_torque;
      tick.mode = output.command.mode;
      tick.status = output.status;
      log_.push_back(tick);
      if (output.status != ControlStatus::kOk) return output.status;
      twin_.write(ArmSide::kRight, output.command);
      twin_.waitForNextTick();
    }
    return ControlStatus::kOk;
  }

 private:
  MujocoTwin twin_;
  ArmChain chain_;
  ControllerConfig config_;
  Eigen::Isometry3d rMo_;
  std::unique_ptr<DrawingController> controller_;
  std::vector<ControlTick> log_;
  double update_seconds_ = 0.0;
  long ticks_ = 0;
  long allocations_ = 0;
};

// Every logged position inside the URDF's joint limits.
inline bool insideJointLimits(const std::vector<ControlTick>& log, const ArmChain& chain,
                              double margin = 0.0) {
  const JointVector low = chain.lowerLimits().array() + margin, high = chain.upperLimits().array() - margin;
  for (const ControlTick& tick : log) {
    if ((tick.position.array() < low.array()).any() || (tick.position.array() > high.array()).any())
      return false;
  }
  return true;
}

// The largest commanded torque of each joint over the log, N·m.
inline JointVector largestTorques(const std::vector<ControlTick>& log) {
  JointVector largest = JointVector::Zero();
  for (const ControlTick& tick : log) largest = largest.cwiseMax(tick.torque.cwiseAbs());
  return largest;
}

// The nominal sheet pose, as the controllers believe it.
inline const Eigen::Isometry3d kNominalSheet = SceneConfig{}.sheet.robotMsheet();

// How closely the true pen tip followed a line, m.
struct LineFigures {
  double worst_tracking = 0.0;  // from the reference point of the same tick
  double worst_path = 0.0;      // from the line itself (across it and in height)
  double final_error = 0.0;     // from the end point after the hold
};

// The default configuration of one controller.
inline ControllerConfig configFor(ControllerType type) {
  ControllerConfig config;
  config.type = type;
  return config;
}

// Checks that hold for every run: every tick ok, no joint limit crossed,
// no torque above its clamp.
inline void expectSafeRun(const ControlRig& rig) {
  const std::vector<ControlTick>& log = rig.log();
  ASSERT_FALSE(log.empty());
  for (const ControlTick& tick : log) {
    ASSERT_EQ(tick.status, ControlStatus::kOk) << "at " << tick.time << " s: " << statusName(tick.status);
  }
  EXPECT_TRUE(insideJointLimits(log, rig.chain())) << "a joint crossed its limit";
  const ControllerConfig& c = rig.config();
  JointVector clamp = rig.chain().effortLimits();
  if (c.type == ControllerType::kJointTorque)
    clamp = clamp.cwiseMin(JointVector::Constant(c.joint_torque.torque_limit));
  if (c.type == ControllerType::kImpedance) {
    for (int i = 0; i < kArmJoints; ++i) clamp[i] = std::min(clamp[i], c.impedance.torque_limit[i]);
  }
  const JointVector largest = largestTorques(log);
  EXPECT_TRUE((largest.array() <= clamp.array() + 1e-9).all())
      << "largest torques " << largest.transpose() << " above the clamp " << clamp.transpose();
}

// A 10 cm line along the sheet's x, 4 cm above the paper, at 0.05 m/s
// (the thesis's slow rectangle speed), from a standstill, then a 0.5 s hold.
inline LineFigures followLineInTheAir(ControlRig& rig) {
  const Eigen::Vector3d a(-0.05, 0.0, -0.04), b(0.05, 0.0, -0.04);
  rig.placePen(a);
  std::vector<PenSample> samples;
  appendHold(samples, a, 0.5, false);
  const std::size_t line_start = samples.size();
  appendLine(samples, a, b, 0.05, false);
  appendHold(samples, b, 0.5, false);
  rig.run(samples);
  LineFigures figures;
  const std::vector<ControlTick>& log = rig.log();
  for (std::size_t i = line_start; i < log.size(); ++i) {
    const Eigen::Vector3d tip = log[i].tip_in_sheet;
    figures.worst_tracking = std::max(figures.worst_tracking, (tip - log[i].reference.position).norm());
    figures.worst_path = std::max(figures.worst_path, std::hypot(tip.y() - a.y(), tip.z() - a.z()));
  }
  figures.final_error = (log.back().tip_in_sheet - b).norm();
  std::cout << rig.controller().name()
            << " controller, 10 cm line in the air at 0.05 m/s: tracking error up to "
            << figures.worst_tracking * 1000 << " mm, off the line up to " << figures.worst_path * 1000
            << " mm, " << figures.final_error * 1000 << " mm from the end after 0.5 s; largest torques "
            << largestTorques(log).transpose() << " N·m\n";
  return figures;
}

// Two strokes on a sheet 3 cm below where the controller believes it, with a
// pen-up move between them; returns the force figures of each stroke.
inline std::vector<StrokeForce> drawTwoStrokesOnALowSheet(ControllerType type, double low, double high,
                                                          ControllerConfig config = {}) {
  TwinConfig twin_config;
  // Base z is up: the sheet goes down, and the table with it (the pen may
  // touch the table too, which truePenForce would not count).
  twin_config.scene.sheet.center.z() -= 0.03;
  twin_config.scene.table.top_height -= 0.03;
  config.type = type;
  ControlRig rig(twin_config, config, kNominalSheet);
  const Eigen::Vector3d a(-0.06, -0.03, 0), b(0.06, -0.03, 0), c(0.06, 0.03, 0), d(-0.06, 0.03, 0);
  const Eigen::Vector3d up(0, 0, -0.04), lift(0, 0, -0.02);
  rig.placePen(a + up);
  std::vector<PenSample> samples;
  appendHold(samples, a + up, 0.5, false);
  appendSmoothMove(samples, a + up, a, 0.6);
  appendLine(samples, a, b, 0.05, true);
  appendSmoothMove(samples, b, b + lift, 0.4);
  appendSmoothMove(samples, b + lift, c + lift, 0.6);
  appendSmoothMove(samples, c + lift, c, 0.4);
  appendLine(samples, c, d, 0.05, true);
  appendSmoothMove(samples, d, d + up, 0.5);
  rig.run(samples);
  expectSafeRun(rig);
  const std::vector<StrokeForce> strokes = strokeForces(rig.log(), low, high);
  int ticks = 0, in_band = 0;
  for (const StrokeForce& s : strokes) {
    ticks += s.ticks;
    in_band += s.in_band;
    std::cout << rig.controller().name() << " controller, sheet 3 cm low, stroke " << s.stroke + 1
              << ": first contact " << s.first_contact_delay << " s into the stroke, true force in [" << low
              << ", " << high << "] N for " << 100.0 * s.in_band / std::max(s.ticks, 1)
              << " % of the drawing time after it, mean " << s.mean_force << " N, max " << s.max_force
              << " N\n";
  }
  std::cout << rig.controller().name()
            << " controller, sheet 3 cm low: " << 100.0 * in_band / std::max(ticks, 1)
            << " % of the drawing time in the band over both strokes\n";
  return strokes;
}

}  // namespace baxter::test
