# The thesis's experiment: circle of 10 cm diameter from its leftmost point, clockwise, at 0.05 m/s, drawn with the thesis's joint-space torque controller (eq. 27)
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: circle_fast_torque
description: circle of 10 cm diameter from its leftmost point, clockwise, at 0.05 m/s, torque controller
seed: 1
input:
  kind: shape
  shape: circle
  diameter_mm: 100
planning:
  max_speed: 0.05
controller:
  type: torque
bounds:
  # The final picture close over the sheet (session.final_picture).
  final_picture_mm_per_px: {max: 0.7}
  # Regression bounds from a run at this seed, with room for small changes.
  chamfer_mm: {max: 25.2}
  coverage: {min: 0.00}
  planned_chamfer_mm: {max: 21.1}
  plane_position_error_mm: {max: 2}
  # The twin's true ink. The thesis's torque gains press far too hard and
  # draw a sheared scribble (true coverage 0.03 at this seed): a broken
  # drawing fails, and the regression test expects it to until the
  # controller draws.
  truth_coverage: {min: 0.5}
  # The guard: the true force never above the 20 N limit for 50 ms.
  longest_over_force_limit_s: {max: 0.05}
