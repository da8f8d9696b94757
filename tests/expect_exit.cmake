# Runs COMMAND (a ;-list) and checks its exit status is EXPECTED_EXIT and,
# when EXPECTED_TEXT is given, that its standard error holds that text on
# one line, so that a test tells a clear refusal from a crash.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECTED_EXIT}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECTED_TEXT AND NOT err MATCHES "${EXPECTED_TEXT}")
  message(FATAL_ERROR "standard error does not say '${EXPECTED_TEXT}':\n${err}")
endif()
message(STATUS "exit status ${status} as expected: ${err}")
