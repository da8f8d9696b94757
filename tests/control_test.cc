// The drawing controllers in the twin: each follows a line in the air; the
// force-adaptive velocity controller finds a sheet lower than believed and
// keeps the true pen force in its band; the safety checks stop on a pen
// force above the limit, a non-finite value, a joint at its limit and an
// unreachable target; an update allocates nothing and takes microseconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <new>

#include "control/guarded_controller.h"
#include "control/velocity_force_controller.h"
#include "control_support.h"
#include "model/joint_poses.h"
#include "model/model_files.h"
#include "mujoco_twin.h"

// Counts every heap allocation of this test binary, in the thread that
// makes it, so that the tests can check that a control tick makes none.
#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer the allocator is the sanitizer's: an operator new
// replaced beside it pairs some libraries' allocations (LLVM's, in OSMesa,
// as the twin makes its renderer in the background) with the wrong free.
// The sanitizer's own hook counts them instead, every malloc and new.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void countAllocation(const volatile void*, std::size_t) { ++baxter::test::allocation_count; }
void ignoreFree(const volatile void*) {}
// Both hooks must be given, or none is installed.
const int allocation_hook = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
void* operator new(std::size_t size) {
  ++baxter::test::allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace baxter {
namespace {

using test::configFor;
using test::expectSafeRun;
using test::followLineInTheAir;
using test::kNominalSheet;
using test::LineFigures;

TEST(Control, PositionControllerFollowsALineInTheAir) {
  test::ControlRig rig(TwinConfig{}, configFor(ControllerType::kPosition), kNominalSheet);
  const LineFigures f = followLineInTheAir(rig);
  expectSafeRun(rig);
  // Baxter's joint controllers lag their reference by about 55 ms on the
  // series springs (2.8 mm at 0.05 m/s); the lag is along the line, so the
  // pen stays within a millimetre of it and settles on the end point.
  EXPECT_LT(f.worst_tracking, 0.005);
  EXPECT_LT(f.worst_path, 0.0015);
  EXPECT_LT(f.final_error, 0.0005);
}

TEST(Control, VelocityControllerFollowsALineInTheAir) {
  test::ControlRig rig(TwinConfig{}, configFor(ControllerType::kVelocity), kNominalSheet);
  const LineFigures f = followLineInTheAir(rig);
  expectSafeRun(rig);
  // The same joint controllers integrate the IK's velocities: as position.
  EXPECT_LT(f.worst_tracking, 0.005);
  EXPECT_LT(f.worst_path, 0.0015);
  EXPECT_LT(f.final_error, 0.0005);
}

TEST(Control, JointTorqueControllerFollowsALineInTheAirWithTheThesisGains) {
  test::ControlRig rig(TwinConfig{}, configFor(ControllerType::kJointTorque), kNominalSheet);
  const LineFigures f = followLineInTheAir(rig);
  expectSafeRun(rig);
  // The thesis's Kp of 42 N·m/rad on s1, e0 and e1 against the gears' dry
  // friction and Baxter's 4 % gravity model error leave millimetres at the
  // pen: the line lags by about 15 mm and ends short by about 4 mm, as the
  // thesis's torque lines did, but stays within 5 mm of the line. Its Kv,
  // per 2 ms cycle, damp without ringing: no joint comes near the 5 N·m
  // clamp. Read as N·m·s/rad the wrist's 105, 91 and 28 rang at the clamp
  // and the pen strayed 24 mm off the line.
  EXPECT_LT(f.worst_tracking, 0.025);
  EXPECT_LT(f.worst_path, 0.0075);
  EXPECT_LT(f.final_error, 0.0075);
  EXPECT_GT(f.final_error, 0.001) << "the thesis's gains should leave the line's end short";
  double largest = 0.0;
  for (const test::ControlTick& tick : rig.log())
    largest = std::max(largest, tick.torque.cwiseAbs().maxCoeff());
  EXPECT_LT(largest, 0.5 * configFor(ControllerType::kJointTorque).joint_torque.torque_limit);
}

using test::drawTwoStrokesOnALowSheet;

TEST(Control, VelocityControllerFindsALowSheetAndKeepsTheTrueForceInItsBand) {
  const ForceAdaptiveHeightConfig band;
  const std::vector<test::StrokeForce> strokes =
      drawTwoStrokesOnALowSheet(ControllerType::kVelocity, band.contact_force_min, band.contact_force_max);
  ASSERT_EQ(strokes.size(), 2u);
  int ticks = 0, in_band = 0;
  for (const test::StrokeForce& s : strokes) {
    EXPECT_GT(s.ticks, 0) << "stroke " << s.stroke + 1 << " never touched the paper";
    EXPECT_LT(s.max_force, 10.0);
    ticks += s.ticks;
    in_band += s.in_band;
  }
  // The first stroke starts 3 cm above the paper: Algorithm 4 brings the pen
  // down at k F_min (about 6 cm/s) and the landing costs a few tenths of a
  // second out of the band; the second starts on the paper, at the height
  // the first one found.
  EXPECT_GT(strokes[0].first_contact_delay, 0.3);
  EXPECT_LT(strokes[0].first_contact_delay, 1.0);
  EXPECT_LT(strokes[1].first_contact_delay, 0.05);
  EXPECT_GE(static_cast<double>(in_band) / ticks, 0.9);
}

// s: the longest run of logged ticks with the true force above the limit.
double longestTrueForceAbove(const std::vector<test::ControlTick>& log, double limit) {
  double longest = 0.0, start = -1.0;
  for (const test::ControlTick& tick : log) {
    if (tick.true_force > limit) {
      if (start < 0) start = tick.time;
      longest = std::max(longest, tick.time - start);
    } else {
      start = -1.0;
    }
  }
  return longest;
}

TEST(Control, PenForceAboveTheLimitStopsTheDrawing) {
  // The position controller asked to draw 3 cm inside the paper presses
  // harder and harder: the guard stops it at the limit.
  test::ControlRig rig(TwinConfig{}, configFor(ControllerType::kPosition), kNominalSheet);
  const Eigen::Vector3d a(0.0, 0.0, -0.01), deep(0.0, 0.0, 0.03);
  rig.placePen(a);
  std::vector<PenSample> samples;
  test::appendLine(samples, a, deep, 0.02, true);
  const ControlStatus status = rig.run(samples);
  const test::ControlTick& last = rig.log().back();
  std::cout << "stopped with " << statusName(status) << " at an estimated " << last.estimated_force
            << " N, true force " << last.true_force << " N\n";
  EXPECT_EQ(status, ControlStatus::kPenForceLimit);
  EXPECT_GT(last.estimated_force, SafetyConfig{}.pen_force_limit);
  EXPECT_LT(last.true_force, 30.0);
  EXPECT_LT(longestTrueForceAbove(rig.log(), SafetyConfig{}.pen_force_limit), 0.05);
  EXPECT_EQ(last.mode, CommandMode::kPosition) << "the safe stop holds in position mode";
}

TEST(Control, TheGuardStopsAControllerPressingTooHardBeforeTheTrueForceStaysAboveTheLimit) {
  // Algorithm 4 with a broken band (26-30 N) drives the pen ever deeper: the
  // guard, on the force estimate, must stop it before the true force has
  // been above the 20 N limit for 50 ms. Without the guard it presses on.
  ControllerConfig config = configFor(ControllerType::kVelocity);
  config.velocity.contact_force_min = 26.0;
  config.velocity.contact_force_max = 30.0;
  test::ControlRig rig(TwinConfig{}, config, kNominalSheet);
  const Eigen::Vector3d a(-0.05, 0.0, -0.01), b(0.05, 0.0, 0.0);
  rig.placePen(a);
  std::vector<PenSample> samples;
  test::appendSmoothMove(samples, a, Eigen::Vector3d(-0.05, 0.0, 0.0), 0.3);
  test::appendLine(samples, Eigen::Vector3d(-0.05, 0.0, 0.0), b, 0.02, true);
  const ControlStatus status = rig.run(samples);
  const double limit = SafetyConfig{}.pen_force_limit;
  double largest = 0.0;
  for (const test::ControlTick& tick : rig.log()) largest = std::max(largest, tick.true_force);
  const double above = longestTrueForceAbove(rig.log(), limit);
  std::cout << "pressing for 26-30 N: stopped with " << statusName(status) << " after "
            << rig.log().back().time - rig.log().front().time << " s; true force above " << limit << " N for "
            << above * 1000 << " ms at most, largest " << largest << " N\n";
  EXPECT_EQ(status, ControlStatus::kPenForceLimit);
  EXPECT_LT(above, 0.05);
  EXPECT_LT(largest, 30.0);

  // The same with the guard's limit out of the way: the true force stays
  // above 20 N, so the stop above is the guard's doing.
  config.safety.pen_force_limit = 200.0;
  test::ControlRig unguarded(TwinConfig{}, config, kNominalSheet);
  unguarded.placePen(a);
  unguarded.run(samples);
  const double unguarded_above = longestTrueForceAbove(unguarded.log(), limit);
  std::cout << "the same without the limit: true force above " << limit << " N for " << unguarded_above * 1000
            << " ms\n";
  EXPECT_GT(unguarded_above, 0.05);
}

// One synthetic tick of a controller just reset in the drawing-ready pose,
// the arm still and nothing touching: the guard's checks need no physics.
class GuardTest : public ::testing::TestWithParam<ControllerType> {
 protected:
  void SetUp() override {
    chain_ = RobotModel::fromUrdfFile(defaultUrdfPath()).armChain("base", "right_pen_tip");
    input_.state.right.position = JointPoses::load(defaultPosesPath()).get("drawing_ready").right;
    input_.state.right.effort = chain_.gravityTorques(input_.state.right.position);
    input_.state.endpoint.pose = chain_.tipPose(input_.state.right.position);
    controller_ = makeController(configFor(GetParam()), chain_);
    controller_->reset(input_.state);
    input_.rMo = kNominalSheet;
    input_.target.position = input_.state.endpoint.pose.translation();
    input_.target.axis = kNominalSheet.linear().col(2);
  }
  ArmChain chain_;
  std::unique_ptr<DrawingController> controller_;
  ControlInput input_;
  ControlOutput output_;
};

TEST_P(GuardTest, ANonFiniteValueIsASafeStopHoldingTheLastPosition) {
  const JointVector last = input_.state.right.position;
  controller_->update(input_, output_);
  ASSERT_EQ(output_.status, ControlStatus::kOk);
  ControlInput bad = input_;
  bad.state.right.velocity[3] = std::nan("");
  controller_->update(bad, output_);
  EXPECT_EQ(output_.status, ControlStatus::kNonFiniteValue);
  EXPECT_EQ(output_.command.mode, CommandMode::kPosition);
  EXPECT_TRUE(output_.command.values.isApprox(last));
  bad = input_;
  bad.target.position.x() = std::numeric_limits<double>::infinity();
  controller_->update(bad, output_);
  EXPECT_EQ(output_.status, ControlStatus::kNonFiniteValue);
  EXPECT_TRUE(output_.command.values.allFinite());
}

TEST_P(GuardTest, AJointAtItsLimitIsASafeStop) {
  ControlInput at_limit = input_;
  at_limit.state.right.position[3] = chain_.lowerLimits()[3] + 0.005;  // e1, inside the stop margin
  controller_->update(at_limit, output_);
  EXPECT_EQ(output_.status, ControlStatus::kJointLimit);
  EXPECT_EQ(output_.command.mode, CommandMode::kPosition);
}

TEST_P(GuardTest, APressingForceAboveTheLimitIsASafeStop) {
  // The paper pushing the pen back out with 25 N (the estimate is the force
  // on the pen, base frame: up, against the sheet's z).
  ControlInput pressed = input_;
  pressed.state.endpoint.wrench.head<3>() += -25.0 * kNominalSheet.linear().col(2);
  ControlStatus status = ControlStatus::kOk;
  for (int t = 0; t < 20 && status == ControlStatus::kOk; ++t) {
    pressed.state.time += pressed.period;  // a new measurement every tick
    controller_->update(pressed, output_);
    status = output_.status;
  }
  EXPECT_EQ(status, ControlStatus::kPenForceLimit);
}

TEST_P(GuardTest, TheForceEstimateMovesWithMeasurementsNotTicks) {
  // Over ROS a tick may read the same joint state again, or come after two:
  // the estimate integrates the time between measurements.
  ControlInput pressed = input_;
  pressed.state.endpoint.wrench.head<3>() += -2.0 * kNominalSheet.linear().col(2);
  const ArmChain chain = chain_;
  PenForceEstimate estimate(chain, ForceEstimateConfig{});
  estimate.reset(input_.state);
  pressed.state.time += pressed.period;
  estimate.update(pressed.state, pressed.rMo, false, pressed.period);
  EXPECT_DOUBLE_EQ(estimate.measurementStep(), pressed.period);
  const double once = estimate.pressingForce();
  EXPECT_GT(once, 0.0);
  estimate.update(pressed.state, pressed.rMo, false, pressed.period);  // the same measurement
  EXPECT_EQ(estimate.measurementStep(), 0.0);
  EXPECT_EQ(estimate.pressingForce(), once);
  pressed.state.time += 2 * pressed.period;  // one measurement missed
  estimate.update(pressed.state, pressed.rMo, false, pressed.period);
  EXPECT_NEAR(estimate.measurementStep(), 2 * pressed.period, 1e-12);
  EXPECT_GT(estimate.pressingForce(), once);
}

TEST_P(GuardTest, AnUnreachableTargetIsReportedWithBoundedCommands) {
  ControlInput far = input_;
  far.target.position += Eigen::Vector3d(1.5, 0.0, 0.0);
  const SafetyConfig safety;
  ControlStatus status = ControlStatus::kOk;
  int ticks = 0;
  for (; ticks < 500 && status == ControlStatus::kOk; ++ticks) {
    controller_->update(far, output_);
    status = output_.status;
    if (status != ControlStatus::kOk) break;
    if (output_.command.mode == CommandMode::kVelocity) {
      for (int i = 0; i < kArmJoints; ++i)
        ASSERT_LE(std::abs(output_.command.values[i]), safety.max_joint_speed[i]);
    }
    if (output_.command.mode == CommandMode::kTorque) {
      ASSERT_TRUE((output_.command.values.cwiseAbs().array() <= chain_.effortLimits().array()).all());
    }
  }
  EXPECT_EQ(status, ControlStatus::kUnreachable);
  EXPECT_LT(ticks * 0.002, 0.5) << "reported within half a second";
}

INSTANTIATE_TEST_SUITE_P(EveryController, GuardTest,
                         ::testing::Values(ControllerType::kPosition, ControllerType::kVelocity,
                                           ControllerType::kJointTorque, ControllerType::kImpedance),
                         [](const ::testing::TestParamInfo<ControllerType>& info) {
                           return std::string(controllerTypeName(info.param));
                         });

TEST(Control, AnUpdateAllocatesNothingAndTakesMicroseconds) {
  // The counter counts (a call of operator new is never left out).
  const long counted = test::allocation_count;
  void* allocated = ::operator new(64);
  EXPECT_EQ(test::allocation_count, counted + 1);
  ::operator delete(allocated);
  for (const ControllerType type : {ControllerType::kPosition, ControllerType::kVelocity,
                                    ControllerType::kJointTorque, ControllerType::kImpedance}) {
    test::ControlRig rig(TwinConfig{}, configFor(type), kNominalSheet);
    const Eigen::Vector3d a(-0.02, 0.0, -0.04), b(0.02, 0.0, -0.04);
    rig.placePen(a, 0.8);
    std::vector<PenSample> samples;
    test::appendLine(samples, a, b, 0.05, false);
    rig.run(samples);
    std::cout << rig.controller().name() << " controller: " << rig.meanUpdateMicroseconds()
              << " µs per update on average, " << rig.allocationsInUpdate() << " allocations in "
              << rig.log().size() << " updates\n";
    EXPECT_EQ(rig.allocationsInUpdate(), 0) << controllerTypeName(type);
    // Far inside a 2 ms tick even on a loaded machine (the figure itself is
    // the bench's to measure, not a test's); the sanitizers' build runs
    // several times slower, beside the twin's renderer being made.
#if defined(__SANITIZE_ADDRESS__)
    constexpr double kUpdateBoundUs = 5000.0;
#else
    constexpr double kUpdateBoundUs = 500.0;
#endif
    EXPECT_LT(rig.meanUpdateMicroseconds(), kUpdateBoundUs) << controllerTypeName(type);
  }
}

TEST(Control, TheFactoryBuildsEachControllerByItsScenarioName) {
  const ArmChain chain = RobotModel::fromUrdfFile(defaultUrdfPath()).armChain("base", "right_pen_tip");
  for (const char* name : {"position", "velocity", "torque", "impedance"}) {
    ControllerConfig config;
    config.type = controllerTypeFromName(name);
    EXPECT_STREQ(controllerTypeName(config.type), name);
    EXPECT_EQ(makeController(config, chain)->name(), name);
  }
  try {
    controllerTypeFromName("admittance");
    FAIL() << "no error for an unknown controller";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("admittance"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(statusName(ControlStatus::kPenForceLimit), "pen_force_limit");
}

TEST(Control, AlgorithmFourMovesTheHeightOutsideTheBandOnly) {
  ForceAdaptiveHeightConfig c;
  c.force_estimate_margin = 0.0;
  const double period = 0.002, k = 3e-5;  // the thesis's k, m/N per 2 ms cycle
  EXPECT_NEAR(adaptHeightOffset(0.0, 0.0, c, false, period), k * 3.5, 1e-12);
  EXPECT_NEAR(adaptHeightOffset(0.0, 7.0, c, false, period), -k * 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(adaptHeightOffset(0.01, 4.0, c, false, period), 0.01);
  EXPECT_DOUBLE_EQ(adaptHeightOffset(0.01, 0.0, c, true, period), 0.01) << "pen up: never towards the paper";
  EXPECT_DOUBLE_EQ(adaptHeightOffset(0.1, 0.0, c, false, period), 0.1) << "dz_max";
  c.force_estimate_margin = 0.5;
  EXPECT_NEAR(adaptHeightOffset(0.0, 3.8, c, false, period), k * 0.2, 1e-12);
}

}  // namespace
}  // namespace baxter
