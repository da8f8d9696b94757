# The thesis's experiment: circle of 10 cm diameter from its leftmost point, clockwise, at 0.05 m/s, drawn with the thesis's velocity controller with force-adaptive height (Algorithm 4)
# (thesis section 8). Defaults fill every field not given here; the
# effective scenario is written beside the results.
name: circle_fast_velocity
description: circle of 10 cm diameter from its leftmost point, clockwise, at 0.05 m/s, velocity controller
seed: 1
input:
  kind: shape
  shape: circle
  diameter_mm: 100
planning:
  max_speed: 0.05
controller:
  type: velocity
