# The best controller at twice the thesis's speed (0.2 m/s instead of
# 0.1): its true ink must still cover 95 % of the drawing.
name: rectangle_fast_impedance_double_speed
description: rectangle 30 x 15 cm from its upper-left corner, clockwise, at 0.2 m/s, twice the thesis's, impedance controller
seed: 1
input:
  kind: shape
  shape: rectangle
  width_mm: 300
  height_mm: 150
planning:
  max_speed: 0.2
controller:
  type: impedance
bounds:
  # At this seed: true coverage 1.000, chamfer 0.30 mm,
  # in band 0.955, largest 8.7 N.
  truth_coverage: {min: 0.95}
  truth_chamfer_mm: {max: 1.0}
  pen_force_in_band_fraction_truth: {min: 0.85}
  max_pen_force_n: {max: 20}
session:
  # The thesis's own sheet estimate: the hand camera's, untouched.
  sheet_estimate: {method: visual}
