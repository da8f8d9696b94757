# The pose, twist and estimated wrench of an arm's end point (the gripper
# frame), in the robot's base frame.
Header header
geometry_msgs/Pose pose
geometry_msgs/Twist twist
geometry_msgs/Wrench wrench
