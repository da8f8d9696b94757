#include "pen_friction.h"

#include <cmath>

namespace baxter {

PenFriction::PenFriction(const mjModel* m, int pen_geom, double mu)
    : pen_geom_(pen_geom),
      pen_body_(m->geom_bodyid[pen_geom]),
      mu_(mu),
      jac_pen_(3 * m->nv),
      jac_other_(3 * m->nv),
      tangent_rows_(2 * m->nv),
      solved_(2 * m->nv),
      qfrc_(m->nv) {}

void PenFriction::step(const mjModel* m, mjData* d) {
  mj_step1(m, d);
  apply(m, d);
  mj_step2(m, d);
  if (applied_) {
    for (int i = 0; i < m->nv; ++i) d->qfrc_applied[i] -= qfrc_[i];
    applied_ = false;
  }
  readNormalForce(m, d);
}

void PenFriction::apply(const mjModel* m, mjData* d) {
  friction_ = 0.0;
  normal_used_ = 0.0;
  sticking_ = false;
  // The deepest of the tip's contacts (it touches one surface at a time).
  const mjContact* contact = nullptr;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != pen_geom_ && c.geom2 != pen_geom_) continue;
    if (contact == nullptr || c.dist < contact->dist) contact = &c;
  }
  if (contact == nullptr || normal_ <= 0.0 || mu_ <= 0.0) return;
  const int nv = m->nv;
  const int other_body = m->geom_bodyid[contact->geom1 == pen_geom_ ? contact->geom2 : contact->geom1];
  mj_jac(m, d, jac_pen_.data(), nullptr, contact->pos, pen_body_);
  mj_jac(m, d, jac_other_.data(), nullptr, contact->pos, other_body);
  // The tangential rows of the relative velocity's Jacobian, in the
  // contact's frame (frame[0..2] is the normal).
  const mjtNum* t1 = contact->frame + 3;
  const mjtNum* t2 = contact->frame + 6;
  for (int i = 0; i < nv; ++i) {
    double r1 = 0, r2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double j = jac_pen_[k * nv + i] - jac_other_[k * nv + i];
      r1 += t1[k] * j;
      r2 += t2[k] * j;
    }
    tangent_rows_[i] = r1;
    tangent_rows_[nv + i] = r2;
  }
  double v1 = 0, v2 = 0;
  for (int i = 0; i < nv; ++i) {
    v1 += tangent_rows_[i] * d->qvel[i];
    v2 += tangent_rows_[nv + i] * d->qvel[i];
  }
  // The tip's tangential inverse inertia, J M^-1 J' (2 x 2; mj_step1 has
  // factorised M).
  mj_solveM(m, d, solved_.data(), tangent_rows_.data(), 2);
  double a11 = 0, a12 = 0, a22 = 0;
  for (int i = 0; i < nv; ++i) {
    a11 += tangent_rows_[i] * solved_[i];
    a12 += tangent_rows_[i] * solved_[nv + i];
    a22 += tangent_rows_[nv + i] * solved_[nv + i];
  }
  // Regularised a little: a tip that cannot move along one tangent (a
  // fixture on rails) has a singular matrix and no velocity along it.
  const double regularisation = 1e-9 * (a11 + a22);
  a11 += regularisation;
  a22 += regularisation;
  const double det = a11 * a22 - a12 * a12;
  if (!(det > 0)) return;
  // The tangential velocity the step would end with without friction, from
  // the smooth forces (springs, gravity, motors, what a caller applied; the
  // contact's normal force aside), and the force that brings it to rest.
  const double h = m->opt.timestep;
  mj_fwdActuation(m, d);
  double w1 = v1, w2 = v2;
  for (int i = 0; i < nv; ++i) {
    const double smooth = d->qfrc_passive[i] - d->qfrc_bias[i] + d->qfrc_actuator[i] + d->qfrc_applied[i];
    w1 += h * solved_[i] * smooth;
    w2 += h * solved_[nv + i] * smooth;
  }
  double f1 = -(a22 * w1 - a12 * w2) / (det * h);
  double f2 = -(-a12 * w1 + a11 * w2) / (det * h);
  const double limit = mu_ * normal_;
  const double stopping = std::hypot(f1, f2);
  const double speed = std::hypot(v1, v2);
  sticking_ = stopping <= limit;
  if (!sticking_) {
    // Sliding: mu N against the sliding velocity.
    const double scale = limit / (speed > 0 ? speed : 1.0);
    f1 = speed > 0 ? -scale * v1 : f1 * limit / stopping;
    f2 = speed > 0 ? -scale * v2 : f2 * limit / stopping;
  }
  for (int i = 0; i < nv; ++i) qfrc_[i] = tangent_rows_[i] * f1 + tangent_rows_[nv + i] * f2;
  for (int i = 0; i < nv; ++i) d->qfrc_applied[i] += qfrc_[i];
  applied_ = true;
  friction_ = std::hypot(f1, f2);
  normal_used_ = normal_;
}

void PenFriction::readNormalForce(const mjModel* m, mjData* d) {
  normal_ = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != pen_geom_ && c.geom2 != pen_geom_) continue;
    mjtNum wrench[6];
    mj_contactForce(m, d, i, wrench);
    normal_ += wrench[0];
  }
}

}  // namespace baxter
