// Coulomb friction of the pen's felt tip on what it touches, applied outside
// MuJoCo's constraint solver. The pen's contact pairs are frictionless
// (condim 1): MuJoCo's soft convex contact couples a sliding contact's
// friction into its normal force and lifts a sliding tip off the paper
// (README, "The felt tip on the paper"). This adds, every physics step, the
// friction at the contact point as a force on the pen: static friction up to
// mu N (the force that brings the tip to rest at the end of the step, from
// its tangential inverse inertia and the step's other forces), kinetic
// friction mu N against the sliding velocity beyond it. N is the normal force of the previous step's
// solution (one step, 1 ms, late).
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace baxter {

class PenFriction {
 public:
  // The pen's contact geom; mu, the friction coefficient of the tip on every
  // surface it touches.
  PenFriction(const mjModel* m, int pen_geom, double mu);

  // One physics step (mj_step1, the friction into qfrc_applied, mj_step2,
  // the friction taken out again): what a caller has put in qfrc_applied
  // stays as it was. No allocation.
  void step(const mjModel* m, mjData* d);

  // N, the friction force of the last step (magnitude) and the normal force
  // it was computed from.
  double frictionForce() const { return friction_; }
  double normalForce() const { return normal_used_; }
  // Whether the last step held the tip (static friction) rather than let it slide.
  bool sticking() const { return sticking_; }

 private:
  void apply(const mjModel* m, mjData* d);
  void readNormalForce(const mjModel* m, mjData* d);

  int pen_geom_;
  int pen_body_;
  double mu_;
  double normal_ = 0.0;       // N, of the previous step's solution
  double normal_used_ = 0.0;  // N
  double friction_ = 0.0;     // N
  bool sticking_ = false;
  bool applied_ = false;
  std::vector<mjtNum> jac_pen_, jac_other_, tangent_rows_, solved_, qfrc_;
};

}  // namespace baxter
