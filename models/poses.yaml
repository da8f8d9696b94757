# Named joint poses of both arms, radians, joint order s0 s1 e0 e1 w0 w1 w2.
# neutral and untuck are Baxter's own (baxter_interface move_to_neutral,
# baxter_tools tuck_arms). drawing_ready is solved for the default scene by
# build/bin/baxter-pose-finder: the right pen tip beside the sheet, 13 cm above
# the table, with the pen perpendicular to the sheet (out of the camera's view), the left hand
# camera above the sheet looking straight down at it.
neutral:
  left: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
  right: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
untuck:
  left: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50]
  right: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50]
drawing_ready:
  left: [-0.4960, -0.7473, -1.0353, 1.4959, 0.5656, 1.0836, -0.7790]
  right: [-0.2764, -0.9152, 0.7746, 2.4074, -1.1176, 0.4941, 0.5000]
