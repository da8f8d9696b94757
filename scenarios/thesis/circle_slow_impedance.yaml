# The thesis's drawing: circle of 10 cm diameter from its leftmost point, clockwise, at 0.025 m/s, drawn with the operational-space impedance controller
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: circle_slow_impedance
description: circle of 10 cm diameter from its leftmost point, clockwise, at 0.025 m/s, impedance controller
seed: 1
input:
  kind: shape
  shape: circle
  diameter_mm: 100
planning:
  max_speed: 0.025
controller:
  type: impedance
bounds:
  # The final picture close over the sheet (session.final_picture).
  final_picture_mm_per_px: {max: 0.7}
  # The camera's view, from a run at this seed (0.991, 0.53 mm), with room.
  chamfer_mm: {max: 0.9}
  coverage: {min: 0.95}
  plane_position_error_mm: {max: 2}
  # The best controller's goals, judged by the twin's true ink and force
  # (at this seed: coverage 1.000, chamfer 0.51 mm,
  # spurious 0.000, longest break 0.0 mm,
  # in band 0.992, largest 5.0 N).
  truth_coverage: {min: 0.98}
  truth_chamfer_mm: {max: 1.0}
  truth_spurious_ink: {max: 0.02}
  truth_longest_break_mm: {max: 1.0}
  pen_off_paper_fraction: {max: 0.001}
  pen_force_in_band_fraction_truth: {min: 0.9}
  pen_force_estimate_rms_error_n: {max: 1.0}
  max_pen_force_n: {max: 20}
  # The guard: the true force never above the 20 N limit for 50 ms.
  longest_over_force_limit_s: {max: 0.05}
  # Landing without a gap: the true ink starts at each stroke's first point.
  truth_landing_missing_mm: {max: 0.5}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
