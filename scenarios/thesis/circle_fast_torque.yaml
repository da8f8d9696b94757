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
  plane_position_error_mm: {max: 2}
  # The thesis's torque gains (damping per 2 ms cycle, README "The joint
  # torque controller's damping") draw the shape a few millimetres off and
  # short, as the thesis saw: true chamfer 6.45-7.16 mm over seeds 1-3, so coverage
  # within a millimetre is not asked. A broken gain (the damping read per
  # second) scribbles at 8-27 mm and presses 26-35 N.
  truth_chamfer_mm: {max: 9.5}
  chamfer_mm: {max: 9.5}
  planned_chamfer_mm: {max: 9.5}
  # A felt tip survives it (12.5 N at most over seeds 1-3), and the guard
  # never lets the true force stay above the 20 N limit.
  max_pen_force_n: {max: 20}
  longest_over_force_limit_s: {max: 0.05}
  pen_force_estimate_rms_error_n: {max: 1}
  # The pen waits above each stroke until the swing has died, never
  # running into the 2 s timeout.
  settle_timeouts: {max: 0}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
