# The thesis's drawing: smiley of about 20 cm (outer circle, eyes, mouth) at 0.05 m/s, drawn with the position-mode baseline
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: smiley_position
description: smiley of about 20 cm (outer circle, eyes, mouth) at 0.05 m/s, position controller
seed: 1
input:
  kind: shape
  shape: smiley
  size_mm: 200
planning:
  max_speed: 0.05
controller:
  type: position
bounds:
  # The final picture close over the sheet (session.final_picture).
  final_picture_mm_per_px: {max: 0.7}
  # Regression bounds from a run at this seed, with room for small changes.
  chamfer_mm: {max: 0.8}
  coverage: {min: 0.95}
  planned_chamfer_mm: {max: 1.2}
  plane_position_error_mm: {max: 2}
  # The twin's true ink and force: the target 1.5 mm below the estimated
  # sheet (controller.position.press_depth_mm), the arm's springs press.
  truth_coverage: {min: 0.96}
  truth_chamfer_mm: {max: 0.7}
  pen_off_paper_fraction: {max: 0.02}
  max_pen_force_n: {max: 12}
  # The guard: the true force never above the 20 N limit for 50 ms.
  longest_over_force_limit_s: {max: 0.05}
  # The force estimate against the truth.
  pen_force_estimate_rms_error_n: {max: 1.0}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
