# The best controller at twice the thesis's speed (0.1 m/s instead of
# 0.05): its true ink must still cover 95 % of the drawing.
name: smiley_impedance_double_speed
description: smiley of about 20 cm (outer circle, eyes, mouth) at 0.1 m/s, twice the thesis's, impedance controller
seed: 1
input:
  kind: shape
  shape: smiley
  size_mm: 200
planning:
  max_speed: 0.1
controller:
  type: impedance
bounds:
  # At this seed: true coverage 1.000, chamfer 0.29 mm,
  # in band 0.961, largest 9.3 N.
  truth_coverage: {min: 0.95}
  truth_chamfer_mm: {max: 1.0}
  pen_force_in_band_fraction_truth: {min: 0.85}
  max_pen_force_n: {max: 20}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
