# The two force-adaptive controllers on the smiley and the cross under the
# twin's perturbations drawn at random: a gravity model error, a camera
# mount error along the optical axis, a spring stiffness error and the
# pen's friction. Draw k of each group meets the same perturbations.
#   baxter-draw sweep scenarios/sweeps/controllers_perturbed.yaml --out out/perturbed
name: controllers_perturbed
description: impedance and velocity controllers on the smiley and the cross, perturbed at random
scenarios: [../default.yaml, ../thesis/cross_impedance.yaml]
seed: 1
draws: 10
grid:
  controller.type: [impedance, velocity]
random:
  perturbations.gravity_model_mass_error: {uniform: [0, 0.1]}
  perturbations.camera_offset_mm[2]: {normal: [0, 1], min: -3, max: 3}
  perturbations.spring_stiffness_scale: {log_uniform: [0.8, 1.25]}
  perturbations.pen_friction: {uniform: [0.2, 0.4]}
