// The impedance controller's contact state machine on plain numbers: the
// landing's equilibrium speed and lead, the touch at contact_detection_force
// and the release below contact_release_force (with the hysteresis between),
// the force loop's integral and its anti-windup, the height found kept
// between strokes, a pen pressing while up lifted, the height bound, and the
// ramp of the drawing gains over transition_time.
#include <gtest/gtest.h>

#include <cmath>

#include "control/impedance_contact.h"

namespace baxter {
namespace {

constexpr double kPeriod = 0.002;

class ImpedanceContactTest : public ::testing::Test {
 protected:
  void tick(bool pen_up, double pressing, double depth, double step = kPeriod) {
    contact_.update(pen_up, pressing, depth, kPeriod, step);
  }
  ImpedanceConfig config_;
  ImpedanceContact contact_{config_};
};

TEST_F(ImpedanceContactTest, StartsPenUpWithNoOffset) {
  EXPECT_EQ(contact_.phase(), ContactPhase::kPenUp);
  EXPECT_EQ(contact_.offset(), 0.0);
  EXPECT_EQ(contact_.share(), 0.0);
  EXPECT_FALSE(contact_.inContact());
  tick(true, 0.0, 0.0);
  EXPECT_EQ(contact_.phase(), ContactPhase::kPenUp);
  EXPECT_EQ(contact_.offset(), 0.0);
  EXPECT_EQ(contact_.offsetSpeed(), 0.0);
}

TEST_F(ImpedanceContactTest, LandingMovesTheEquilibriumAtTheLandingSpeedUpToTheLead) {
  // The pen on the plan (depth 0), nothing pressing.
  tick(false, 0.0, 0.0);
  EXPECT_EQ(contact_.phase(), ContactPhase::kLanding);
  EXPECT_NEAR(contact_.offset(), config_.landing_speed * kPeriod, 1e-15);
  EXPECT_NEAR(contact_.offsetSpeed(), config_.landing_speed, 1e-9);
  // The lead: at most equilibrium_lead_max beyond the pen, however long.
  for (int t = 0; t < 1000; ++t) tick(false, 0.0, 0.0);
  EXPECT_NEAR(contact_.offset(), config_.equilibrium_lead_max, 1e-15);
  EXPECT_EQ(contact_.offsetSpeed(), 0.0);
  // The pen follows: the equilibrium moves on at the landing speed.
  tick(false, 0.0, 0.005);
  EXPECT_NEAR(contact_.offset(), config_.equilibrium_lead_max + config_.landing_speed * kPeriod, 1e-15);
  // A pen far above the plan pulls the equilibrium back to the lead at once.
  tick(false, 0.0, -0.02);
  EXPECT_NEAR(contact_.offset(), -0.02 + config_.equilibrium_lead_max, 1e-15);
}

TEST_F(ImpedanceContactTest, TouchesAboveTheDetectionForceAndReleasesBelowTheReleaseForce) {
  tick(false, 0.0, 0.0);
  const double below = config_.contact_detection_force - 0.01;
  const double above = config_.contact_detection_force + 0.01;
  tick(false, below, 0.001);
  EXPECT_EQ(contact_.phase(), ContactPhase::kLanding) << "not yet at the detection force";
  tick(false, above, 0.002);
  EXPECT_EQ(contact_.phase(), ContactPhase::kTouching);
  EXPECT_TRUE(contact_.inContact());
  // Landed: the equilibrium restarts at the pen, then the integral of the
  // missing force.
  EXPECT_NEAR(contact_.offset(),
              0.002 + config_.force_integral_speed * (config_.contact_force - above) * kPeriod, 1e-15);
  EXPECT_EQ(contact_.offsetSpeed(), 0.0) << "no equilibrium speed in the damping while touching";
  EXPECT_EQ(contact_.surfaceDepth(), 0.002);
  // Between the two thresholds it stays touching (hysteresis).
  const double between = 0.5 * (config_.contact_release_force + config_.contact_detection_force);
  tick(false, between, 0.002);
  EXPECT_EQ(contact_.phase(), ContactPhase::kTouching);
  tick(false, config_.contact_release_force + 1e-6, 0.002);
  EXPECT_EQ(contact_.phase(), ContactPhase::kTouching);
  tick(false, config_.contact_release_force - 1e-6, 0.002);
  EXPECT_EQ(contact_.phase(), ContactPhase::kLanding) << "released";
  EXPECT_FALSE(contact_.inContact());
  // Released, it lands again from where it was.
  EXPECT_GT(contact_.offsetSpeed(), 0.0);
}

TEST_F(ImpedanceContactTest, TheForceLoopIntegratesMeasurementsAndStaysNearThePen) {
  tick(false, 0.0, 0.0);
  tick(false, 2.0, 0.0);  // touching, 2 N short of the set-point
  ASSERT_TRUE(contact_.inContact());
  const double step = config_.force_integral_speed * (config_.contact_force - 2.0) * kPeriod;
  const double landed = contact_.offset();
  EXPECT_NEAR(landed, step, 1e-15);
  // A tick that read the same measurement again moves nothing.
  tick(false, 2.0, 0.0, 0.0);
  EXPECT_EQ(contact_.offset(), landed);
  // Two measurement periods at once: twice the step.
  tick(false, 2.0, 0.0, 2 * kPeriod);
  EXPECT_NEAR(contact_.offset(), landed + 2 * step, 1e-15);
  // Anti-windup: the pen stuck at depth 0 cannot pull the equilibrium more
  // than equilibrium_lead_max into the paper.
  for (int t = 0; t < 10000; ++t) tick(false, 2.0, 0.0);
  EXPECT_NEAR(contact_.offset(), config_.equilibrium_lead_max, 1e-15);
  // Pressing too hard: it backs out, and no further than the lead above the pen.
  for (int t = 0; t < 10000; ++t) tick(false, 8.0, 0.0);
  EXPECT_NEAR(contact_.offset(), -config_.equilibrium_lead_max, 1e-15);
}

TEST_F(ImpedanceContactTest, KeepsTheHeightFoundBetweenStrokes) {
  tick(false, 0.0, 0.004);
  tick(false, 3.0, 0.004);  // touching 4 mm beyond the plan
  tick(false, 4.0, 0.005);  // at the set-point, the pen at 5 mm
  ASSERT_TRUE(contact_.inContact());
  tick(true, 0.0, 0.005);
  EXPECT_EQ(contact_.phase(), ContactPhase::kPenUp);
  EXPECT_EQ(contact_.offset(), 0.005) << "the plan shifted to where the pen last pressed";
  tick(true, 0.0, -0.01);
  EXPECT_EQ(contact_.offset(), 0.005) << "held while up";
  EXPECT_EQ(contact_.offsetSpeed(), 0.0);

  ImpedanceConfig forget = config_;
  forget.keep_offset_between_strokes = false;
  ImpedanceContact other(forget);
  other.update(false, 0.0, 0.004, kPeriod, kPeriod);
  other.update(false, 3.0, 0.004, kPeriod, kPeriod);
  other.update(true, 0.0, 0.004, kPeriod, kPeriod);
  EXPECT_EQ(other.offset(), 0.0);
}

TEST_F(ImpedanceContactTest, APenPressingWhileUpIsLifted) {
  tick(true, config_.contact_force + 2.0, 0.0);
  EXPECT_NEAR(contact_.offset(), -config_.force_integral_speed * 2.0 * kPeriod, 1e-15);
  EXPECT_NEAR(contact_.offsetSpeed(), -config_.force_integral_speed * 2.0, 1e-9);
  EXPECT_FALSE(contact_.inContact()) << "never touching while up";
  // At or below the set-point it is left alone.
  const double lifted = contact_.offset();
  tick(true, config_.contact_force, 0.0);
  EXPECT_EQ(contact_.offset(), lifted);
}

TEST_F(ImpedanceContactTest, TheOffsetIsBoundedByTheHeightOffsetMax) {
  tick(false, 0.0, 0.0);
  tick(false, 2.0, 0.5);  // touching half a metre beyond the plan
  EXPECT_EQ(contact_.offset(), config_.height_offset_max);
  tick(true, 50.0, 0.5);
  for (int t = 0; t < 10000; ++t) tick(true, 50.0, 0.5);
  EXPECT_EQ(contact_.offset(), -config_.height_offset_max);
}

TEST_F(ImpedanceContactTest, TheDrawingGainsRampInOverTheTransitionTime) {
  const int ticks = static_cast<int>(std::lround(config_.transition_time / kPeriod));  // 25
  ASSERT_EQ(ticks, 25);
  for (int t = 1; t < ticks; ++t) {
    tick(false, 0.0, 0.0);
    EXPECT_NEAR(contact_.share(), t * kPeriod / config_.transition_time, 1e-12) << t;
    EXPECT_LT(contact_.share(), 1.0);
  }
  tick(false, 0.0, 0.0);
  EXPECT_NEAR(contact_.share(), 1.0, 1e-12);
  tick(false, 0.0, 0.0);
  EXPECT_EQ(contact_.share(), 1.0);
  // And out again when the pen goes up.
  for (int t = 1; t < ticks; ++t) tick(true, 0.0, 0.0);
  EXPECT_GT(contact_.share(), 0.0);
  tick(true, 0.0, 0.0);
  tick(true, 0.0, 0.0);
  EXPECT_EQ(contact_.share(), 0.0);

  // No transition time: at once.
  ImpedanceConfig instant = config_;
  instant.transition_time = 0.0;
  ImpedanceContact other(instant);
  other.update(false, 0.0, 0.0, kPeriod, kPeriod);
  EXPECT_EQ(other.share(), 1.0);
  other.update(true, 0.0, 0.0, kPeriod, kPeriod);
  EXPECT_EQ(other.share(), 0.0);
}

TEST_F(ImpedanceContactTest, ResetGoesBackToPenUp) {
  tick(false, 0.0, 0.0);
  tick(false, 2.0, 0.003);
  contact_.reset();
  EXPECT_EQ(contact_.phase(), ContactPhase::kPenUp);
  EXPECT_EQ(contact_.offset(), 0.0);
  EXPECT_EQ(contact_.share(), 0.0);
  EXPECT_EQ(contact_.surfaceDepth(), 0.0);
}

}  // namespace
}  // namespace baxter
