# The MuJoCo backend: model generation from the URDF, physics, offscreen
# rendering with OSMesa. Only this folder includes MuJoCo and OSMesa headers.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
add_library(baxter_sim
  mjcf_writer.cc
  mujoco_model.cc
  mujoco_twin.cc
  offscreen_renderer.cc
  twin_scene.cc
)
target_include_directories(baxter_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(baxter_sim PUBLIC baxter_core mujoco::mujoco ${OSMESA_LIBRARY} ${OpenCV_LIBS})
