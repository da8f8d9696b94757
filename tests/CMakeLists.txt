# The ctest suite, in layers: core unit tests (no MuJoCo), parity of the
# core's kinematics and dynamics with MuJoCo's, the contract and the twin,
# rendering. Each tests/<topic>_test.cc is one executable whose test names
# start with "<topic>." so that `ctest -R parity` and the like select a
# layer. A test file that uses the twin (it includes a sim/ header) is built
# only with the MuJoCo backend.
find_package(GTest REQUIRED)
include(GoogleTest)

add_test(NAME src_isolation.no_backend_headers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
# The check itself must catch an offending include.
add_test(NAME src_isolation.catches_a_mujoco_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/backend_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
set_tests_properties(src_isolation.catches_a_mujoco_include PROPERTIES WILL_FAIL TRUE)

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
if(BAXTER_SOURCE_EXCLUDE)
  list(FILTER test_sources EXCLUDE REGEX "${BAXTER_SOURCE_EXCLUDE}")
endif()
foreach(source IN LISTS test_sources)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_test$" "" topic ${name})
  file(READ ${source} content)
  set(needs_twin FALSE)
  if(content MATCHES "#include \"(mujoco_|twin_|mjcf_|offscreen_)")
    set(needs_twin TRUE)
  endif()
  if(needs_twin AND NOT BAXTER_WITH_MUJOCO)
    continue()
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(needs_twin)
    target_link_libraries(${name} PRIVATE baxter_sim GTest::gtest_main)
  else()
    target_link_libraries(${name} PRIVATE baxter_core GTest::gtest_main)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${topic}." DISCOVERY_TIMEOUT 60)
endforeach()
