# The MuJoCo backend: model generation from the URDF, physics, Baxter's own
# joint controllers, ink, offscreen rendering with OSMesa. Only this folder
# includes MuJoCo and OSMesa headers. Every .cc file here belongs to it.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(baxter_sim ${sim_sources})
target_include_directories(baxter_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(baxter_sim PUBLIC baxter_core mujoco::mujoco ${OSMESA_LIBRARY} ${OpenCV_LIBS})
