# The ctest suite, in layers: core unit tests (no MuJoCo), parity of the
# core's kinematics and dynamics with MuJoCo's, the twin's model, rendering.
# Every test name starts with its topic so that `ctest -R parity` and the
# like select a layer.
find_package(GTest REQUIRED)
include(GoogleTest)

add_test(NAME src_isolation.no_backend_headers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
# The check itself must catch an offending include.
add_test(NAME src_isolation.catches_a_mujoco_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/backend_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
set_tests_properties(src_isolation.catches_a_mujoco_include PROPERTIES WILL_FAIL TRUE)

function(baxter_test name prefix)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} TEST_PREFIX "${prefix}." DISCOVERY_TIMEOUT 60)
endfunction()

baxter_test(kinematics_test kinematics kinematics_test.cc)
target_link_libraries(kinematics_test PRIVATE baxter_core)

if(BAXTER_WITH_MUJOCO)
  baxter_test(parity_test parity parity_test.cc)
  target_link_libraries(parity_test PRIVATE baxter_sim)
  baxter_test(twin_model_test twin_model twin_model_test.cc)
  target_link_libraries(twin_model_test PRIVATE baxter_sim)
  baxter_test(contract_test contract contract_test.cc)
  target_link_libraries(contract_test PRIVATE baxter_sim)
  baxter_test(twin_test twin twin_test.cc)
  target_link_libraries(twin_test PRIVATE baxter_sim)
  baxter_test(ink_test ink ink_test.cc)
  target_link_libraries(ink_test PRIVATE baxter_sim)
  baxter_test(camera_render_test camera_render camera_render_test.cc)
  target_link_libraries(camera_render_test PRIVATE baxter_sim)
endif()
