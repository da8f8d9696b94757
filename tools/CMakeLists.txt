# The programs people run. They land in build/bin/.
find_package(CLI11 QUIET)
if(NOT CLI11_FOUND AND NOT EXISTS /usr/include/CLI/CLI.hpp)
  message(FATAL_ERROR "CLI11 (Debian package libcli11-dev) is needed for the command-line programs")
endif()

# The commands (camera, strokes, run, report, compare, sweep, play) and the
# one file that knows which backends were built (backends.cc), shared by
# baxter-draw and the bench. baxter-draw is built in every configuration:
# with neither backend it still plans strokes and says which backend a
# command would need. A shared library, which baxter-draw loads only once
# it has read a command (draw_commands.h): loading it, with OpenCV's codecs,
# ViSP, MuJoCo and OSMesa, is most of what a short command costs.
add_library(baxter_commands SHARED backends.cc draw_commands.cc draw_run.cc draw_sweep.cc compare_pool.cc
                                   compare_output.cc draw_play.cc)
target_include_directories(baxter_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(baxter_commands PUBLIC baxter_core)
if(BAXTER_WITH_MUJOCO)
  target_link_libraries(baxter_commands PUBLIC baxter_sim)
  target_compile_definitions(baxter_commands PRIVATE BAXTER_HAVE_MUJOCO)
endif()
if(BAXTER_WITH_ROS)
  # The ROS half of backends.cc, a module of its own (backends_ros.h) that
  # backends.cc loads from beside itself only when a command needs the
  # robot or its bags: the twin's runs never load roscpp and rosbag.
  add_library(baxter_backend_ros MODULE backends_ros.cc)
  target_link_libraries(baxter_backend_ros PRIVATE baxter_hw)
  target_include_directories(baxter_backend_ros PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(baxter_commands baxter_backend_ros)
  target_compile_definitions(baxter_commands PRIVATE BAXTER_HAVE_ROS
                                                     BAXTER_ROS_BACKEND_MODULE="$<TARGET_FILE_NAME:baxter_backend_ros>")
endif()

# The command line alone: compiled with the commands' headers and usage
# requirements, it links none of their libraries and loads the commands'
# library by its path relative to the program (build/lib from build/bin).
add_executable(baxter-draw baxter_draw.cc)
file(RELATIVE_PATH _lib_from_bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
target_include_directories(baxter-draw SYSTEM
                           PRIVATE $<TARGET_PROPERTY:baxter_commands,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(
  baxter-draw PRIVATE $<TARGET_PROPERTY:baxter_commands,INTERFACE_COMPILE_DEFINITIONS>
                      BAXTER_COMMANDS_LIBRARY="${_lib_from_bin}/$<TARGET_FILE_NAME:baxter_commands>")
target_compile_options(baxter-draw PRIVATE $<TARGET_PROPERTY:baxter_commands,INTERFACE_COMPILE_OPTIONS>)
target_link_options(baxter-draw PRIVATE $<TARGET_PROPERTY:baxter_commands,INTERFACE_LINK_OPTIONS>)
target_link_libraries(baxter-draw PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(baxter-draw baxter_commands)

if(BAXTER_WITH_MUJOCO)
  add_executable(baxter-mjcf baxter_mjcf.cc)
  target_link_libraries(baxter-mjcf PRIVATE baxter_sim)

  add_executable(baxter-pose-finder baxter_pose_finder.cc)
  target_link_libraries(baxter-pose-finder PRIVATE baxter_core)

  add_executable(baxter-bench baxter_bench.cc sweep_bench.cc start_bench.cc)
  target_link_libraries(baxter-bench PRIVATE baxter_commands nlohmann_json::nlohmann_json)

  # The generated models, for MuJoCo's viewer and for inspection; rebuilt
  # whenever the URDF, the poses or the generator change.
  set(_models_out ${CMAKE_BINARY_DIR}/models)
  add_custom_command(
    OUTPUT ${_models_out}/baxter_scene.xml ${_models_out}/baxter_rigid.xml
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_models_out}
    COMMAND baxter-mjcf --out ${_models_out}/baxter_scene.xml
    COMMAND baxter-mjcf --rigid --robot-only --out ${_models_out}/baxter_rigid.xml
    DEPENDS baxter-mjcf ${BAXTER_MODELS_DIR}/baxter.urdf ${BAXTER_MODELS_DIR}/poses.yaml
    COMMENT "Generating the MuJoCo models from models/baxter.urdf"
    VERBATIM)
  add_custom_target(baxter_models ALL DEPENDS ${_models_out}/baxter_scene.xml ${_models_out}/baxter_rigid.xml)
endif()
