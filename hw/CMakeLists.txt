# The ROS backend for the real Baxter (roscpp). It arrives with the ROS
# issue; until then the option only records that roscpp was found.
message(STATUS "baxter-draw: the ROS backend has no sources yet")
