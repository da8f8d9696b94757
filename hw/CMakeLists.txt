# The ROS backend (roscpp): Baxter's messages, generated here from hw/msg/
# with Debian's gencpp, the backend that drives a real Baxter, its bag
# recording, and the twin served over ROS as a stand-in Baxter. Only this
# folder includes ROS headers.
find_package(roscpp REQUIRED)
# rosbag's own CMake configuration drags in pluginlib and ament (ROS 2's
# build tools, which need Python modules): the libraries are found directly.
find_library(ROSBAG_LIBRARY rosbag)
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h)
if(NOT ROSBAG_LIBRARY OR NOT ROSBAG_STORAGE_LIBRARY OR NOT ROSBAG_INCLUDE_DIR)
  message(FATAL_ERROR "the ROS backend records bags: it needs Debian's librosbag-dev")
endif()
set(rosbag_INCLUDE_DIRS ${ROSBAG_INCLUDE_DIR})
set(rosbag_LIBRARIES ${ROSBAG_LIBRARY} ${ROSBAG_STORAGE_LIBRARY})
# Debian's rosbag headers include ROS 2's pluginlib, which includes
# class_loader, ament_index_cpp, rcpputils and rcutils, each installed in a
# folder of its own under /usr/include.
foreach(part pluginlib class_loader ament_index_cpp rcpputils rcutils)
  find_path(_${part}_dir ${part} PATHS /usr/include/${part} NO_DEFAULT_PATH)
  if(_${part}_dir)
    list(APPEND rosbag_INCLUDE_DIRS ${_${part}_dir})
  endif()
  find_library(_${part}_library ${part})
  if(_${part}_library)
    list(APPEND rosbag_LIBRARIES ${_${part}_library})
  endif()
endforeach()

# Message generation. Debian's generators need Debian's own Python (the
# first python3 on the PATH may lack the ROS modules).
set(BAXTER_ROS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with Debian's genmsg and gencpp")
find_file(GENCPP_SCRIPT gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
find_path(STD_MSGS_MSG_DIR Header.msg PATHS /usr/share/std_msgs/msg NO_DEFAULT_PATH)
find_path(GEOMETRY_MSGS_MSG_DIR Pose.msg PATHS /usr/share/geometry_msgs/msg NO_DEFAULT_PATH)
find_path(SENSOR_MSGS_MSG_DIR JointState.msg PATHS /usr/share/sensor_msgs/msg NO_DEFAULT_PATH)
find_file(GENPY_MSG_SCRIPT genmsg_py.py PATHS /usr/lib/genpy NO_DEFAULT_PATH)
find_file(GENPY_SRV_SCRIPT gensrv_py.py PATHS /usr/lib/genpy NO_DEFAULT_PATH)
if(NOT GENCPP_SCRIPT OR NOT GENCPP_TEMPLATES OR NOT STD_MSGS_MSG_DIR OR NOT GEOMETRY_MSGS_MSG_DIR
   OR NOT SENSOR_MSGS_MSG_DIR OR NOT GENPY_MSG_SCRIPT OR NOT GENPY_SRV_SCRIPT)
  message(FATAL_ERROR "the ROS backend needs Debian's python3-gencpp, python3-genpy, libstd-msgs-dev, "
                      "libgeometry-msgs-dev and libsensor-msgs-dev (tools/install-dependencies.sh installs them)")
endif()

set(_msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg)
set(_srv_dir ${CMAKE_CURRENT_SOURCE_DIR}/srv)
set(_gen_root ${CMAKE_CURRENT_BINARY_DIR}/include)
set(_gen_dir ${_gen_root}/baxter_core_msgs)
file(GLOB _msgs CONFIGURE_DEPENDS ${_msg_dir}/*.msg)
file(GLOB _srvs CONFIGURE_DEPENDS ${_srv_dir}/*.srv)
set(_include_paths -Ibaxter_core_msgs:${_msg_dir} -Istd_msgs:${STD_MSGS_MSG_DIR}
                   -Igeometry_msgs:${GEOMETRY_MSGS_MSG_DIR} -Isensor_msgs:${SENSOR_MSGS_MSG_DIR})
set(_headers)
foreach(definition IN LISTS _msgs _srvs)
  get_filename_component(name ${definition} NAME_WE)
  add_custom_command(
    OUTPUT ${_gen_dir}/${name}.h
    COMMAND ${BAXTER_ROS_PYTHON} ${GENCPP_SCRIPT} -p baxter_core_msgs -o ${_gen_dir} -e ${GENCPP_TEMPLATES}
            ${_include_paths} ${definition}
    DEPENDS ${_msgs} ${_srvs}
    COMMENT "Generating baxter_core_msgs/${name}.h"
    VERBATIM)
  list(APPEND _headers ${_gen_dir}/${name}.h)
endforeach()

# The same messages and services for rospy clients (Baxter's own Python SDK
# among them), generated with Debian's genpy into build/python;
# build/setup.sh puts that folder on PYTHONPATH.
set(BAXTER_PYTHON_MESSAGES_DIR ${CMAKE_BINARY_DIR}/python)
set(_py_dir ${BAXTER_PYTHON_MESSAGES_DIR}/baxter_core_msgs)
set(_py_files)
foreach(msg IN LISTS _msgs)
  get_filename_component(name ${msg} NAME_WE)
  list(APPEND _py_files ${_py_dir}/msg/_${name}.py)
endforeach()
foreach(srv IN LISTS _srvs)
  get_filename_component(name ${srv} NAME_WE)
  list(APPEND _py_files ${_py_dir}/srv/_${name}.py)
endforeach()
add_custom_command(
  OUTPUT ${_py_files} ${_py_dir}/__init__.py ${_py_dir}/msg/__init__.py ${_py_dir}/srv/__init__.py
  COMMAND ${BAXTER_ROS_PYTHON} ${GENPY_MSG_SCRIPT} -p baxter_core_msgs -o ${_py_dir}/msg ${_include_paths} ${_msgs}
  COMMAND ${BAXTER_ROS_PYTHON} ${GENPY_MSG_SCRIPT} --initpy -p baxter_core_msgs -o ${_py_dir}/msg
  COMMAND ${BAXTER_ROS_PYTHON} ${GENPY_SRV_SCRIPT} -p baxter_core_msgs -o ${_py_dir}/srv ${_include_paths} ${_srvs}
  COMMAND ${BAXTER_ROS_PYTHON} ${GENPY_SRV_SCRIPT} --initpy -p baxter_core_msgs -o ${_py_dir}/srv
  COMMAND ${CMAKE_COMMAND} -E touch ${_py_dir}/__init__.py
  DEPENDS ${_msgs} ${_srvs}
  COMMENT "Generating the Python modules of baxter_core_msgs"
  VERBATIM)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/setup.sh.in ${CMAKE_BINARY_DIR}/setup.sh @ONLY)
add_custom_target(baxter_core_msgs_generate ALL DEPENDS ${_headers} ${_py_files})
add_library(baxter_core_msgs INTERFACE)
add_dependencies(baxter_core_msgs baxter_core_msgs_generate)
target_include_directories(baxter_core_msgs SYSTEM INTERFACE ${_gen_root} ${roscpp_INCLUDE_DIRS}
                                                             ${rosbag_INCLUDE_DIRS})
target_link_libraries(baxter_core_msgs INTERFACE ${roscpp_LIBRARIES} ${rosbag_LIBRARIES})

# The backend for a real Baxter (and the bag reader of `baxter-draw report`).
add_library(baxter_hw ros_backend.cc ros_runtime.cc ros_recording.cc ros_conversions.cc ros_bench.cc)
add_dependencies(baxter_hw baxter_core_msgs_generate)
target_include_directories(baxter_hw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(baxter_hw PUBLIC baxter_core PRIVATE baxter_core_msgs)

# The twin behind Baxter's ROS interface.
if(BAXTER_WITH_MUJOCO)
  find_path(TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
  if(NOT TF2_MSGS_INCLUDE_DIR)
    message(FATAL_ERROR "the served twin publishes /tf: it needs Debian's libtf2-msgs-dev")
  endif()
  add_library(baxter_twin_ros twin_ros_server.cc twin_peripherals.cc twin_pose_ik.cc)
  add_dependencies(baxter_twin_ros baxter_core_msgs_generate)
  target_link_libraries(baxter_twin_ros PUBLIC baxter_hw baxter_sim PRIVATE baxter_core_msgs)
  add_executable(baxter-twin-ros baxter_twin_ros.cc)
  target_link_libraries(baxter-twin-ros PRIVATE baxter_twin_ros baxter_core_msgs)
endif()
