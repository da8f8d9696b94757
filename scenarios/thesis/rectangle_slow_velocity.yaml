# The thesis's experiment: rectangle 30 x 15 cm from its upper-left corner, clockwise, at 0.05 m/s, drawn with the thesis's velocity controller with force-adaptive height (Algorithm 4)
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: rectangle_slow_velocity
description: rectangle 30 x 15 cm from its upper-left corner, clockwise, at 0.05 m/s, velocity controller
seed: 1
input:
  kind: shape
  shape: rectangle
  width_mm: 300
  height_mm: 150
planning:
  max_speed: 0.05
  # The thesis's own timing (METHOD.md 4.1 step 5): constant speed through
  # the corners, which Baxter's lagging velocity loop rounds.
  timing: thesis
controller:
  type: velocity
twin:
  joint_control:
    # Baxter's velocity loop, unpublished, as the thesis saw it: the joints
    # follow with a small shift in time (twin_config.h).
    velocity_mode_time_constant: 0.1
bounds:
  # The final picture close over the sheet (session.final_picture).
  final_picture_mm_per_px: {max: 0.7}
  # Regression bounds from a run at this seed (thesis timing, 0.1 s velocity
  # lag, landing on the band's force), with room for small changes.
  chamfer_mm: {max: 0.7}
  coverage: {min: 0.92}
  planned_chamfer_mm: {max: 0.6}
  plane_position_error_mm: {max: 2}
  # The twin's true ink, from a run at this seed, with room for small changes.
  truth_coverage: {min: 0.93}
  truth_stroke_coverage: {min: 0.97}
  truth_chamfer_mm: {max: 0.7}
  # The guard: the true force never above the 20 N limit for 50 ms.
  longest_over_force_limit_s: {max: 0.05}
  # The force estimate against the truth.
  pen_force_estimate_rms_error_n: {max: 1.0}
  # Landing without a gap: the true ink starts at each stroke's first point.
  truth_landing_missing_mm: {max: 0.5}
  # Every controller: the true pen force a felt tip survives.
  max_pen_force_n: {max: 20}
  # ... and much less at 0.05 m/s (0 at this seed).
  truth_corner_distance_mean_mm: {max: 0.2}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
