# The core library: kinematics, dynamics, scene description and (later)
# vision, strokes, control and the drawing session. It links none of MuJoCo,
# OSMesa or ROS; tests/src_isolation checks the includes.
add_library(baxter_core
  arm_chain.cc
  joint_poses.cc
  model_files.cc
  pose_solver.cc
  robot_backend.cc
  robot_model.cc
  scene_config.cc
  text_file.cc
)
target_include_directories(baxter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(baxter_core PRIVATE BAXTER_MODELS_DIR="${BAXTER_MODELS_DIR}")
target_link_libraries(baxter_core PUBLIC Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} ${OpenCV_LIBS})
