# libFuzzer targets of the inputs a user hands the program: the SVG reader,
# the image path of the stroke planner, the scenario loader. Built only with
# -DBAXTER_FUZZ=ON and clang (tests/CMakeLists.txt compiles the whole core
# with the sanitizers then). Each runs as a ctest labelled fuzz for a bounded
# time from a seed corpus of the repository's own inputs, copied at test
# time; a crash leaves its input in build-fuzz/fuzz/artifacts/TARGET/, to be
# committed under tests/fuzz/regressions/TARGET/ once fixed.
set(fuzz_seeds_svg_fuzz "${CMAKE_SOURCE_DIR}/tests/fixtures/svg/*.svg")
set(fuzz_seeds_image_fuzz "${CMAKE_SOURCE_DIR}/tests/fixtures/images/*.png")
set(fuzz_seeds_scenario_fuzz "${CMAKE_SOURCE_DIR}/scenarios/*.yaml;${CMAKE_SOURCE_DIR}/scenarios/thesis/*.yaml;${CMAKE_SOURCE_DIR}/tests/fixtures/scenarios/*.yaml")
foreach(target svg_fuzz image_fuzz scenario_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE baxter_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${target})
  add_test(NAME fuzz.${target}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DWORK=${work}
                   "-DSEEDS=${fuzz_seeds_${target}}" -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
