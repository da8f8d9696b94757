# The core library, one subfolder per part (model, backend, vision,
# planning, control, session, evaluation, game, scenario, report, sweep,
# io; README's architecture table). It links none of MuJoCo, OSMesa or ROS;
# tests/src_isolation checks the includes. Every .cc file below here
# belongs to it; includes name the subfolder ("control/ik.h").
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(BAXTER_SOURCE_EXCLUDE)
  list(FILTER core_sources EXCLUDE REGEX "${BAXTER_SOURCE_EXCLUDE}")
endif()
add_library(baxter_core ${core_sources})
target_include_directories(baxter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${urdfdom_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})
target_compile_definitions(baxter_core PRIVATE BAXTER_MODELS_DIR="${BAXTER_MODELS_DIR}")
# OpenCV's and ViSP's modules by name: the images (imgproc, imgcodecs),
# the thinning of drawings (ximgproc), a lens's distortion (calib3d), the
# dots' blobs and the sheet's pose.
target_link_libraries(baxter_core PUBLIC Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} opencv_core opencv_imgproc
                                         opencv_imgcodecs opencv_ximgproc opencv_calib3d visp_core visp_blob visp_vision
                                         nlohmann_json::nlohmann_json SQLite::SQLite3)
