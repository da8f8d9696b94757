# The ctest suite, in layers: core unit tests (no MuJoCo), parity of the
# core's kinematics and dynamics with MuJoCo's, the contract and the twin,
# rendering. Each tests/<topic>_test.cc is one executable whose test names
# start with "<topic>." so that `ctest -R parity` and the like select a
# layer. A test file that uses the twin (it includes a sim/ header) is built
# only with the MuJoCo backend.
find_package(GTest REQUIRED)
include(GoogleTest)

# The sanitizer build (tools/fuzz.sh): the whole core and everything on it
# under AddressSanitizer and UndefinedBehaviorSanitizer, instrumented for
# libFuzzer, and the fuzz targets of tests/fuzz/.
option(BAXTER_FUZZ "Build with clang's sanitizers and the libFuzzer targets of tests/fuzz/" OFF)
if(BAXTER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BAXTER_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  target_compile_options(baxter_core PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                                            -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(baxter_core PUBLIC -fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()

# The fuzz targets' entry points in an ordinary program that replays the
# inputs that once crashed them (tests/fuzz/regressions/TARGET/), and the
# seed inputs, in every build.
foreach(target svg_fuzz image_fuzz scenario_fuzz)
  add_executable(${target}_replay fuzz/${target}.cc fuzz/replay_main.cc)
  target_link_libraries(${target}_replay PRIVATE baxter_core)
  add_test(NAME fuzz_regressions.${target} COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
endforeach()
# A hang is a failure too: yaml-cpp once never returned on a scenario.
set_tests_properties(fuzz_regressions.svg_fuzz fuzz_regressions.image_fuzz fuzz_regressions.scenario_fuzz
                     PROPERTIES TIMEOUT 60)

add_test(NAME src_isolation.no_backend_headers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
# The check itself must catch an offending include.
add_test(NAME src_isolation.catches_a_mujoco_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/backend_include
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/src_isolation.cmake)
set_tests_properties(src_isolation.catches_a_mujoco_include PROPERTIES WILL_FAIL TRUE)

# What a command does not use it does not load: the loader's work on some
# 300 libraries is most of a short command's time, and each of a sweep's
# runs pays it. baxter-draw's help and the command line's refusals load
# none of the project's libraries; the twin's runs load no ROS, which a
# robot's bag does. (expect_libraries.cmake: COMMAND, EXPECTED_EXIT, and
# the regular expressions of the libraries that must not, and must, load.)
function(baxter_expect_libraries name expected_exit not_loaded loaded)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:baxter-draw>;${ARGN}"
                                -DEXPECTED_EXIT=${expected_exit} "-DNOT_LOADED=${not_loaded}"
                                "-DLOADED=${loaded}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_libraries.cmake)
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endfunction()
set(_project_libraries "lib(baxter_|opencv_|visp_|mujoco|OSMesa|gdal|roscpp|rosbag)")
baxter_expect_libraries(process_start.help_loads_no_library 0 "${_project_libraries}" "" --help)
baxter_expect_libraries(process_start.a_commands_help_loads_no_library 0 "${_project_libraries}" "" run --help)
baxter_expect_libraries(process_start.a_refused_command_line_loads_no_library 1 "${_project_libraries}" ""
                        run x.yaml --nope)
baxter_expect_libraries(process_start.a_misspelt_command_loads_no_library 1 "${_project_libraries}" "" rnu)
if(BAXTER_WITH_MUJOCO)
  baxter_expect_libraries(process_start.the_twin_loads_no_ros 0 "lib(roscpp|rosbag)" "libOSMesa" camera --out
                          ${CMAKE_BINARY_DIR}/process_start/camera)
endif()
if(BAXTER_WITH_ROS)
  # Not a bag: the command fails, having loaded the ROS backend to read it.
  baxter_expect_libraries(process_start.a_bag_loads_ros 1 "" "librosbag" report
                          ${CMAKE_SOURCE_DIR}/scenarios/default.yaml --out ${CMAKE_BINARY_DIR}/process_start/report)
endif()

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
  # ROS tests: Baxter's messages, the backend, the twin served over ROS.
  set(needs_ros FALSE)
  if(content MATCHES "#include [<\"](ros_|baxter_core_msgs/)")
    set(needs_ros TRUE)
  endif()
  # A ROS test that serves the twin (baxter-twin-ros) needs the twin too.
  if(content MATCHES "baxter-twin-ros")
    set(needs_twin TRUE)
  endif()
  # The command tests (and the sweep's) run the built baxter-draw in the twin.
  set(needs_program FALSE)
  if(name STREQUAL "commands_test" OR name STREQUAL "sweep_command_test")
    set(needs_program TRUE)
    set(needs_twin TRUE)
  endif()
  if((needs_twin AND NOT BAXTER_WITH_MUJOCO) OR (needs_ros AND NOT BAXTER_WITH_ROS))
    continue()
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE BAXTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(needs_twin)
    target_link_libraries(${name} PRIVATE baxter_sim GTest::gtest_main)
  else()
    target_link_libraries(${name} PRIVATE baxter_core GTest::gtest_main)
  endif()
  set(properties)
  if(needs_program)
    add_dependencies(${name} baxter-draw)
    target_compile_definitions(${name} PRIVATE BAXTER_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                               BAXTER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/command_tests")
  endif()
  if(needs_ros)
    target_link_libraries(${name} PRIVATE baxter_hw baxter_core_msgs)
    target_compile_definitions(${name} PRIVATE BAXTER_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                               BAXTER_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/ros_tests")
    # The ones that run the robot's loop in real time run alone: a loaded
    # machine is not what they measure.
    if(content MATCHES "ChildProcess")
      set(properties PROPERTIES RUN_SERIAL TRUE)
    endif()
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${topic}." DISCOVERY_TIMEOUT 60 ${properties})
endforeach()

# Scenario regression: the thesis's drawings at fixed seeds, each run through
# baxter-draw and held to the metric bounds in its scenario file (exit
# status 2 when one is missed). Label "regression" marks the short ones,
# "matrix" every scenario; `ctest -L regression` runs the first.
if(BAXTER_WITH_MUJOCO AND TARGET baxter-draw)
  set(short_scenarios circle_fast_impedance smiley_impedance cross_torque circle_mark_impedance rectangle_fast_velocity)
  file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/thesis/*.yaml)
  file(GLOB double_speed_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/double_speed/*.yaml)
  list(APPEND scenario_files ${CMAKE_SOURCE_DIR}/scenarios/default.yaml ${double_speed_files})
  foreach(file IN LISTS scenario_files)
    if(NOT EXISTS ${file})
      continue()
    endif()
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME regression.${name}
             COMMAND baxter-draw run ${file} --out ${CMAKE_BINARY_DIR}/regression/${name} --quiet)
    set(labels matrix)
    if(name IN_LIST short_scenarios OR name STREQUAL "default")
      list(APPEND labels regression)
    endif()
    set_tests_properties(regression.${name} PROPERTIES LABELS "${labels}" TIMEOUT 300)
  endforeach()
  # The command's refusals: exit status and one clear line.
  function(baxter_expect name expected_exit expected_text)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:baxter-draw>;${ARGN}"
                                  -DEXPECTED_EXIT=${expected_exit} "-DEXPECTED_TEXT=${expected_text}"
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
    set_tests_properties(${name} PROPERTIES LABELS "regression;matrix" TIMEOUT 300)
  endfunction()
  set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/scenarios)
  set(out ${CMAKE_BINARY_DIR}/regression)
  # A broken gain must make the best controller miss its bounds.
  baxter_expect(regression.broken_gain_misses_the_bounds 2 "bound missed: (chamfer_mm|coverage)"
                run ${fixtures}/broken_gain.yaml --out ${out}/broken_gain --quiet)
  # The thesis's torque gains with the damping read per second instead of
  # per control cycle: the bounds the torque scenarios meet must fail.
  baxter_expect(regression.a_torque_damping_read_per_second_fails 2
                "bound missed: (truth_chamfer_mm|max_pen_force_n)"
                run ${fixtures}/broken_torque_damping.yaml --out ${out}/broken_torque_damping --quiet)
  # Without the hold on each stroke's first point a lagging arm sets off
  # before it presses: the landing bound the thesis scenarios meet fails.
  baxter_expect(regression.a_landing_without_the_hold_misses_ink 2 "bound missed: truth_landing_missing_mm"
                run ${fixtures}/no_landing_hold.yaml --out ${out}/no_landing_hold --quiet)
  # A blank sheet fails the run, whatever the bounds.
  baxter_expect(regression.a_blank_drawing_fails 2 "the drawing is blank"
                run ${fixtures}/blank_drawing.yaml --out ${out}/blank_drawing --quiet)
  baxter_expect(run_errors.missing_scenario 1 "no such scenario file" run ${fixtures}/no_such.yaml --out ${out}/x)
  baxter_expect(run_errors.missing_image 1 "no_such_drawing.png" run ${fixtures}/missing_image.yaml --out ${out}/x)
  baxter_expect(run_errors.sheet_out_of_reach 1 "out of the right arm's reach"
                run ${fixtures}/sheet_out_of_reach.yaml --out ${out}/unreachable --quiet)
  baxter_expect(run_errors.dots_not_visible 1 "dots were not found"
                run ${fixtures}/dots_not_visible.yaml --out ${out}/dark --quiet)
  baxter_expect(run_errors.output_folder_not_writable 1 "cannot be written"
                run ${CMAKE_SOURCE_DIR}/scenarios/thesis/cross_torque.yaml --out /proc/baxter-draw/out --quiet)
  baxter_expect(run_errors.bad_field 1 "planning.max_speed: 'fast' is not a number"
                run ${fixtures}/bad_field.yaml --out ${out}/x)
  # The command line's refusals exit 1, as the help says (not CLI11's own
  # 104-109), with the reason; a misspelt command is named as one.
  baxter_expect(cli_errors.misspelt_command 1
                "unknown command 'rnu' \\(commands: camera, strokes, run, calibrate, report, compare, sweep, sweep-task, sweep-status, sweep-collect, play\\)" rnu x.yaml)
  baxter_expect(cli_errors.no_command 1 "A subcommand is required")
  baxter_expect(cli_errors.help_is_not_an_error 0 "^$" --help)
  baxter_expect(cli_errors.unknown_option 1 "not expected: --nope" run x.yaml --nope)
  baxter_expect(cli_errors.negative_run_seed 1 "--seed: Value -1 not in range"
                run ${CMAKE_SOURCE_DIR}/scenarios/default.yaml --seed -1 --out ${out}/x --quiet)
  baxter_expect(cli_errors.negative_play_seed 1 "--seed: Value -1 not in range" play --seed -1 --out ${out}/x)
  baxter_expect(cli_errors.strokes_nan_centre 1 "--center: 'nan,0' is not X,Y in finite numbers"
                strokes shape:circle --center nan,0 --out ${out}/x)
  baxter_expect(cli_errors.strokes_nan_speed 1 "--speed: 'nan' is not a finite number"
                strokes shape:circle --speed nan --out ${out}/x)
  function(baxter_bench_expect name expected_exit expected_text)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:baxter-bench>;${ARGN}"
                                  -DEXPECTED_EXIT=${expected_exit} "-DEXPECTED_TEXT=${expected_text}"
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
    set_tests_properties(${name} PROPERTIES LABELS "regression;matrix" TIMEOUT 60)
  endfunction()
  baxter_bench_expect(cli_errors.bench_negative_frames 1 "--frames: Value -5 not in range 1 to 10000" --frames -5)
  baxter_bench_expect(cli_errors.bench_nan_seconds 1 "--sim-seconds: 'nan' is not a finite number"
                      --sim-seconds nan)
  baxter_bench_expect(cli_errors.bench_zero_seconds 1 "--sim-seconds: Value 0 not in range" --sim-seconds 0)
  baxter_bench_expect(cli_errors.bench_not_a_number 1 "--frames: Value x not in range" --frames x)

  # The strokes command's refusals of numbers out of range and drawings off
  # the sheet: one line each, before any work.
  baxter_expect(strokes_errors.centre_not_a_number 1 "--center: .nan,0. is not X,Y in finite numbers"
                strokes shape:smiley --center nan,0 --out ${out}/strokes_bad)
  baxter_expect(strokes_errors.scale_beyond_range 1 "--mm-per-px 1e\\+308: not a finite number"
                strokes shape:smiley --mm-per-px 1e308 --out ${out}/strokes_bad)
  baxter_expect(strokes_errors.circle_beyond_range 1 "shape:circle:1e308: the size \"1e308\" is not a positive number"
                strokes shape:circle:1e308 --out ${out}/strokes_bad)
  baxter_expect(strokes_errors.rectangle_not_a_number 1 "shape:rectangle:infx10: the size must be WxH"
                strokes shape:rectangle:infx10 --out ${out}/strokes_bad)
  baxter_expect(strokes_errors.circle_larger_than_the_sheet 1
                "shape:circle:1000: the drawing \\(1000.0 x 1000.0 mm\\) is larger than the sheet \\(420.0 x 297.0 mm\\)"
                strokes shape:circle:1000 --out ${out}/strokes_bad)
  baxter_expect(strokes_errors.drawing_off_the_sheet 1 "shape:circle:100: the drawing .* reaches off the sheet"
                strokes shape:circle:100 --center 200,0 --out ${out}/strokes_bad)

  # Tic-tac-toe end to end: a scripted person who loses to minimax (the
  # game test derives the same script from the game's logic), and the
  # command's refusals.
  add_test(NAME game.play_end_to_end
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:baxter-draw>;play;--first;person;--mark;x;--opponent;script:1,2,4;--seed;3;--out;${out}/play;--quiet"
                   -DOUT_DIR=${out}/play -DEXPECTED_WINNER=robot -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_game_json.cmake)
  set_tests_properties(game.play_end_to_end PROPERTIES LABELS "regression;matrix" TIMEOUT 300)
  baxter_expect(game.play_rejects_a_bad_script_cell 1 "script:1,2,x: 'x' is not a cell"
                play --opponent script:1,2,x --out ${out}/play_bad)
  baxter_expect(game.play_rejects_a_taken_script_cell 1 "cell 1 is already taken"
                play --first robot --opponent script:1 --out ${out}/play_taken --quiet)
  if(BAXTER_WITH_ROS)
    # A game on the robot needs a person at a terminal; ctest gives none.
    baxter_expect(game.play_ros_needs_a_terminal 1 "needs the person at a terminal"
                  play --backend ros --out ${out}/play_ros)
  else()
    baxter_expect(game.play_ros_backend_not_built 1 "has no ROS backend"
                  play --backend ros --out ${out}/play_ros)
  endif()
endif()
