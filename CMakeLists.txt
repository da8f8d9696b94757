cmake_minimum_required(VERSION 3.25)
project(baxter_draw VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the twin must run far faster than real time.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# What a program costs before it does anything is the dynamic loader's work
# on every library it needs (some 300 through ROS, ViSP, OpenCV's codecs and
# GDAL): a sweep pays it for each of its thousands of runs. So programs and
# libraries record only the libraries they call (--as-needed), and the
# project's own libraries are shared, so that a program can load some of
# them only once a command needs them (tools/CMakeLists.txt) and still have
# one copy of the core. Programs and libraries find them in build/lib by a
# path relative to themselves ($ORIGIN), from any working folder.
add_link_options(LINKER:--as-needed)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

option(BAXTER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(BAXTER_BUILD_TESTS "Build the ctest suite" ON)
set(BAXTER_SOURCE_EXCLUDE "" CACHE STRING "Regular expression of src/ and tests/ files to leave out of the build (work in progress)")

find_package(mujoco QUIET)
find_package(roscpp QUIET)
if(mujoco_FOUND)
  set(_mujoco_default ON)
else()
  set(_mujoco_default OFF)
endif()
if(roscpp_FOUND)
  set(_ros_default ON)
else()
  set(_ros_default OFF)
endif()
option(BAXTER_WITH_MUJOCO "Build the MuJoCo simulation backend (sim/)" ${_mujoco_default})
option(BAXTER_WITH_ROS "Build the ROS backend for the real Baxter (hw/)" ${_ros_default})

add_compile_options(-Wall -Wextra -Wpedantic)
# A shared library's functions may otherwise not be inlined into each other
# (another library could replace them), as they were in the static
# libraries before; none of the project's does. Programs are not
# interposed anyway.
add_compile_options(
  $<$<OR:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY>,$<STREQUAL:$<TARGET_PROPERTY:TYPE>,MODULE_LIBRARY>>:-fno-semantic-interposition>)
if(BAXTER_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

# Where the programs find the model files when run from the build tree.
set(BAXTER_MODELS_DIR "${CMAKE_SOURCE_DIR}/models")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
# OpenCV and ViSP by the modules the code includes, each library of the
# project linking those it uses.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc calib3d)
# SVG++ (header-only, Debian's libsvgpp-dev, with its rapidxml_ns parser) on
# Boost's headers: the SVG reader of the stroke planner.
find_path(SVGPP_INCLUDE_DIR svgpp/svgpp.hpp)
find_path(RAPIDXML_NS_INCLUDE_DIR rapidxml_ns/rapidxml_ns.hpp)
find_package(Boost 1.66 REQUIRED)
if(NOT SVGPP_INCLUDE_DIR OR NOT RAPIDXML_NS_INCLUDE_DIR)
  message(FATAL_ERROR "SVG++ (Debian package libsvgpp-dev) is needed to read SVG drawings")
endif()
include_directories(SYSTEM ${SVGPP_INCLUDE_DIR} ${RAPIDXML_NS_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
find_package(nlohmann_json 3 REQUIRED)
find_package(VISP REQUIRED COMPONENTS visp_core visp_blob visp_vision)
# A sweep's results, one table a user queries with plain SQL (libsqlite3-dev).
find_package(SQLite3 REQUIRED)

add_subdirectory(src)
if(BAXTER_WITH_MUJOCO)
  add_subdirectory(sim)
endif()
if(BAXTER_WITH_ROS)
  add_subdirectory(hw)
endif()
add_subdirectory(tools)

if(BAXTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

message(STATUS "baxter-draw: MuJoCo backend ${BAXTER_WITH_MUJOCO}, ROS backend ${BAXTER_WITH_ROS}, tests ${BAXTER_BUILD_TESTS}")
