# The thesis's drawing: rectangle 30 x 15 cm from its upper-left corner, clockwise, at 0.1 m/s, drawn with the operational-space impedance controller
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: rectangle_fast_impedance
description: rectangle 30 x 15 cm from its upper-left corner, clockwise, at 0.1 m/s, impedance controller
seed: 1
input:
  kind: shape
  shape: rectangle
  width_mm: 300
  height_mm: 150
planning:
  max_speed: 0.1
controller:
  type: impedance
