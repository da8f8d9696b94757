# Runs COMMAND (a ;-list) with the dynamic loader naming every library it
# loads (LD_DEBUG=files, libraries loaded later with dlopen included), and
# checks its exit status is EXPECTED_EXIT, that no library loaded matches
# NOT_LOADED and that one matches LOADED (each when given): a command must
# not load what it does not use (most of a short run's start, paid by each
# of a sweep's runs), and must load what it does.
cmake_minimum_required(VERSION 3.25)  # for the lists of loaded libraries (CMP0007)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${COMMAND}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECTED_EXIT}\nstdout: ${out}\nstderr: ${err}")
endif()
string(REGEX MATCHALL "file=[^ \t\n]+" loaded "${err}")
list(REMOVE_DUPLICATES loaded)
list(LENGTH loaded count)
set(unwanted)
foreach(file IN LISTS loaded)
  if(NOT NOT_LOADED STREQUAL "" AND file MATCHES "${NOT_LOADED}")
    list(APPEND unwanted ${file})
  endif()
endforeach()
if(unwanted)
  list(JOIN unwanted "\n  " unwanted)
  message(FATAL_ERROR "loaded what it does not use:\n  ${unwanted}")
endif()
if(NOT LOADED STREQUAL "" AND NOT loaded MATCHES "${LOADED}")
  list(JOIN loaded "\n  " loaded)
  message(FATAL_ERROR "did not load ${LOADED}; it loaded:\n  ${loaded}")
endif()
message(STATUS "${count} libraries loaded, as expected (not: '${NOT_LOADED}', loaded: '${LOADED}')")
