// The felt tip on the paper with no controller: the drawing model's pen,
// felt tip, paper and contact (written by the same MJCF writer) hung from a
// carrier that presses it with a constant 4 N and drags it along the sheet
// at constant speed, or pushed sideways. A contact that hops, chatters, rubs
// with the wrong friction or lets a tip slide below mu N fails here, before
// any controller is blamed. The friction is the twin's own, PenFriction.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "mjcf_writer.h"
#include "model/model_files.h"
#include "mujoco_model.h"
#include "pen_friction.h"
#include "twin_scene.h"

namespace baxter {
namespace {

constexpr double kPushForce = 4.0;  // N, the middle of the drawings' force band

// The mass the right arm's link side presents at the pen tip along the
// sheet's normal in the drawing pose, (n' J M^-1 J' n)^-1: what the felt
// tip carries when it lands and rides the paper.
double armMassAtThePenTip() {
  TwinScene scene;
  scene.resetToPose("drawing_ready");
  const mjModel* m = scene.model();
  mjData* d = scene.data();
  const int tip = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jacSite(m, d, jacp.data(), nullptr, tip);
  const Eigen::Vector3d normal = scene.mjcfOptions().scene.sheet.robotMsheet().linear().col(2);
  std::vector<mjtNum> row(m->nv), solved(m->nv);
  for (int i = 0; i < m->nv; ++i) {
    row[i] = normal.x() * jacp[i] + normal.y() * jacp[m->nv + i] + normal.z() * jacp[2 * m->nv + i];
  }
  mj_solveM(m, d, solved.data(), row.data(), 1);
  double inverse_mass = 0;
  for (int i = 0; i < m->nv; ++i) inverse_mass += row[i] * solved[i];
  return 1.0 / inverse_mass;
}

// What the felt tip did over one part of a drag.
struct DragFigures {
  double mean_normal_force = 0;     // N
  double normal_force_spread = 0;   // largest |N - mean| / mean
  double longest_contact_loss = 0;  // s
  double mean_friction_ratio = 0;   // mean of F_t / (mu N)
  double worst_friction_error = 0;  // largest |F_t - mu N| / (mu N)
  int samples = 0;
  int sliding_samples = 0;
};

// The figures of a drag from its start (the carrier starting to move, so
// that a lift at the onset of sliding counts) and of its steady part.
struct Drag {
  DragFigures from_start;
  DragFigures steady;
  double indentation = 0;  // m, the tip's deepest penetration riding steadily
};

// Friction is held to mu N only where the tip slides at the carrier's full
// speed (sliding[i]); below it the tip may stick, as Coulomb allows.
DragFigures figuresOf(const std::vector<double>& normal, const std::vector<double>& friction,
                      const std::vector<bool>& sliding, double mu, double timestep) {
  DragFigures figures;
  figures.samples = static_cast<int>(normal.size());
  double loss = 0;
  for (double n : normal) {
    figures.mean_normal_force += n / normal.size();
    loss = n > 0 ? 0 : loss + timestep;
    figures.longest_contact_loss = std::max(figures.longest_contact_loss, loss);
  }
  for (size_t i = 0; i < normal.size(); ++i) {
    const double spread = std::abs(normal[i] - figures.mean_normal_force) / figures.mean_normal_force;
    figures.normal_force_spread = std::max(figures.normal_force_spread, spread);
    if (!sliding[i]) continue;
    const double expected = mu * std::max(normal[i], 1e-9);
    figures.mean_friction_ratio += friction[i] / expected;
    figures.worst_friction_error =
        std::max(figures.worst_friction_error, std::abs(friction[i] - expected) / expected);
    ++figures.sliding_samples;
  }
  if (figures.sliding_samples > 0) figures.mean_friction_ratio /= figures.sliding_samples;
  return figures;
}

Drag drag(double speed, double carrier_mass, const MjcfOptions& options) {
  const std::string xml = buildPenOnPaperMjcf(defaultUrdfPath(), options, carrier_mass);
  std::vector<std::string> warnings;
  MjModelPtr model = loadMjcf(xml, "pen-on-paper fixture", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  mjModel* m = model.get();
  MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  const int pen = mujocoId(m, mjOBJ_GEOM, "right_pen_tip_contact");
  const int paper = mujocoId(m, mjOBJ_GEOM, "paper");
  const int x_joint = mujocoId(m, mjOBJ_JOINT, kPenCarrierSlideX);
  const int x_actuator = mujocoId(m, mjOBJ_ACTUATOR, kPenCarrierSlideX);
  const int z_actuator = mujocoId(m, mjOBJ_ACTUATOR, kPenCarrierSlideZ);
  const int x_qpos = m->jnt_qposadr[x_joint];
  const int x_dof = m->jnt_dofadr[x_joint];
  const double mu = options.pen_friction;
  std::unique_ptr<PenFriction> coulomb;
  if (!options.pen_contact.solver_friction) coulomb = std::make_unique<PenFriction>(m, pen, mu);

  // Land and settle, then speed up over 50 ms and drag for a second. The
  // steady part starts 0.3 s after the carrier reached its speed; the
  // figures from the start include the onset of sliding, where MuJoCo's own
  // solver friction lifts the tip (README, "The felt tip on the paper").
  const double settle = 0.3, ramp = 0.05, transient = 0.3;
  const double end = settle + ramp + transient + 1.0;
  // The carrier follows x(t) through a stiff servo (about 30 Hz for this
  // mass), as a hand would; the friction it overcomes is read at the tip.
  const double servo_frequency = 2 * M_PI * 30;
  const double kp = carrier_mass * servo_frequency * servo_frequency;
  const double kd = 2 * carrier_mass * servo_frequency;
  double reference = 0, reference_speed = 0;
  std::vector<double> normal, friction, steady_normal, steady_friction;
  std::vector<bool> sliding, steady_sliding;
  double indentation = 0;
  while (d->time < end) {
    const double t = d->time;
    reference_speed = t < settle ? 0 : speed * std::min(1.0, (t - settle) / ramp);
    reference += reference_speed * m->opt.timestep;
    d->ctrl[x_actuator] = kp * (reference - d->qpos[x_qpos]) + kd * (reference_speed - d->qvel[x_dof]);
    d->ctrl[z_actuator] = kPushForce;
    if (coulomb) {
      coulomb->step(m, d);
    } else {
      mj_step(m, d);
    }
    if (d->time < settle) continue;
    double n = 0, f = 0, depth = 0;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (!((c.geom1 == pen && c.geom2 == paper) || (c.geom1 == paper && c.geom2 == pen))) continue;
      mjtNum wrench[6];
      mj_contactForce(m, d, i, wrench);
      n += wrench[0];
      f += std::hypot(wrench[1], wrench[2]);
      depth = std::max(depth, -c.dist);
    }
    if (coulomb) f = coulomb->frictionForce();
    normal.push_back(n);
    friction.push_back(f);
    sliding.push_back(d->time >= settle + ramp);
    if (d->time >= settle + ramp + transient) {
      indentation = std::max(indentation, depth);
      steady_normal.push_back(n);
      steady_friction.push_back(f);
      steady_sliding.push_back(true);
    }
  }
  return {figuresOf(normal, friction, sliding, mu, m->opt.timestep),
          figuresOf(steady_normal, steady_friction, steady_sliding, mu, m->opt.timestep), indentation};
}

class ContactFixture : public ::testing::TestWithParam<double> {};

TEST_P(ContactFixture, ThePressedPenKeepsContactWithSteadyForceAndCoulombFriction) {
  static const double carrier_mass = armMassAtThePenTip();
  const double speed = GetParam();
  MjcfOptions options;
  options.pen_contact = PenContactConfig{};  // the twin's: Coulomb friction outside the solver
  const Drag result = drag(speed, carrier_mass, options);
  for (const auto& [part, f] :
       {std::make_pair("from start", result.from_start), std::make_pair("steady", result.steady)}) {
    std::printf(
        "contact fixture, %.3f m/s, carrier %.2f kg, %s: mean N %.3f N, spread %.1f %%, longest loss %.1f "
        "ms, "
        "F_t/(mu N) mean %.3f, worst error %.1f %% (%d samples)\n",
        speed, carrier_mass, part, f.mean_normal_force, 100 * f.normal_force_spread,
        1000 * f.longest_contact_loss, f.mean_friction_ratio, 100 * f.worst_friction_error, f.samples);
  }
  std::printf("contact fixture, %.3f m/s: indentation %.3f mm at %.0f N\n", speed, 1000 * result.indentation,
              kPushForce);
  ASSERT_GT(result.steady.samples, 900);
  // From the first move on: never off the paper longer than 2 ms, and,
  // once at speed, the friction is Coulomb's at every step.
  EXPECT_LE(result.from_start.longest_contact_loss, 0.002);
  EXPECT_LE(result.from_start.worst_friction_error, 0.10);
  // Riding steadily, the push is the whole normal force, and steady.
  EXPECT_NEAR(result.steady.mean_normal_force, kPushForce, 0.1 * kPushForce);
  EXPECT_LE(result.steady.normal_force_spread, 0.10);
  EXPECT_LE(result.steady.worst_friction_error, 0.10);
}

INSTANTIATE_TEST_SUITE_P(Speeds, ContactFixture, ::testing::Values(0.025, 0.05, 0.1),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "at_" + std::to_string(static_cast<int>(std::lround(info.param * 1000))) +
                                  "_mm_per_s";
                         });

// Why the friction is outside the solver: MuJoCo 2.2's own friction, on the
// pyramidal cone at the same softness, lifts the sliding tip off the paper.
TEST(ContactFixture, TheSolversPyramidalFrictionLiftsASlidingTip) {
  MjcfOptions options;
  options.pen_contact.solver_friction = true;
  options.pen_contact.elliptic_cone = false;
  const Drag result = drag(0.05, armMassAtThePenTip(), options);
  std::printf("solver friction, pyramidal cone, 0.05 m/s: longest loss %.1f ms, F_t/(mu N) %.3f\n",
              1000 * result.from_start.longest_contact_loss, result.from_start.mean_friction_ratio);
  EXPECT_GT(result.from_start.longest_contact_loss, 0.002);
}

// The tip pressed with 4 N and pushed sideways by a constant force: below
// mu N static friction holds it (it creeps by less than a tenth of a
// millimetre in a second), above it the tip slides against mu N.
TEST(ContactFixture, StaticFrictionHoldsBelowMuNAndTheTipSlidesAboveIt) {
  const double carrier_mass = armMassAtThePenTip();
  MjcfOptions options;
  const std::string xml = buildPenOnPaperMjcf(defaultUrdfPath(), options, carrier_mass);
  MjModelPtr model = loadMjcf(xml, "pen-on-paper fixture");
  mjModel* m = model.get();
  const int pen = mujocoId(m, mjOBJ_GEOM, "right_pen_tip_contact");
  const int x_joint = mujocoId(m, mjOBJ_JOINT, kPenCarrierSlideX);
  const int x_actuator = mujocoId(m, mjOBJ_ACTUATOR, kPenCarrierSlideX);
  const int z_actuator = mujocoId(m, mjOBJ_ACTUATOR, kPenCarrierSlideZ);
  const double mu_n = options.pen_friction * kPushForce;
  for (const double share : {0.5, 0.9, 1.5}) {
    MjDataPtr data(mj_makeData(m));
    mjData* d = data.get();
    PenFriction friction(m, pen, options.pen_friction);
    double start = 0, friction_sum = 0;
    int samples = 0;
    while (d->time < 1.3) {
      const bool pushing = d->time >= 0.3;  // landed and settled first
      d->ctrl[z_actuator] = kPushForce;
      d->ctrl[x_actuator] = pushing ? share * mu_n : 0.0;
      if (!pushing) start = d->qpos[m->jnt_qposadr[x_joint]];
      friction.step(m, d);
      if (pushing) {
        friction_sum += friction.frictionForce();
        ++samples;
      }
    }
    const double moved = d->qpos[m->jnt_qposadr[x_joint]] - start;
    const double mean_friction = friction_sum / samples;
    std::printf("pushed sideways with %.1f mu N: moved %.4f mm in 1 s, mean friction %.3f N (mu N %.3f N)\n",
                share, 1000 * moved, mean_friction, mu_n);
    if (share < 1) {
      EXPECT_LT(std::abs(moved), 1e-4) << share;
      EXPECT_NEAR(mean_friction, share * mu_n, 0.05 * mu_n) << share;
    } else {
      // Sliding: a = (F - mu N) / m over the second.
      const double expected = 0.5 * (share - 1) * mu_n / carrier_mass;
      EXPECT_NEAR(moved, expected, 0.1 * expected) << share;
      EXPECT_NEAR(mean_friction, mu_n, 0.05 * mu_n) << share;
    }
  }
}

}  // namespace
}  // namespace baxter
