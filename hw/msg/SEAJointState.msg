# The state of an arm's series elastic joints, with the robot's own models
# (published on /robot/limb/<side>/gravity_compensation_torques).
Header header

string[] name
float64[] commanded_position
float64[] commanded_velocity
float64[] commanded_acceleration
float64[] commanded_effort
float64[] actual_position
float64[] actual_velocity
float64[] actual_effort
# gravity and feed-forward torques of the robot's model
float64[] gravity_model_effort
# the static gravity torques alone
float64[] gravity_only
float64[] hysteresis_model_effort
float64[] crosstalk_model_effort
float64   hystState
