# Runs one libFuzzer target for a bounded time: a fresh corpus of the seed
# files (SEEDS, a ;-list of globs) and the committed regressions, copied
# here so that the fuzzer's additions never land in the source tree.
file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${SEEDS} ${REGRESSIONS}/*)
foreach(seed IN LISTS seeds)
  if(NOT IS_DIRECTORY ${seed})
    string(MD5 name "${seed}")
    configure_file(${seed} ${WORK}/corpus/${name} COPYONLY)
  endif()
endforeach()
list(LENGTH seeds count)
message(STATUS "${count} seed inputs")
execute_process(COMMAND ${FUZZER} -seed=1 -max_total_time=30 -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a crash (exit status ${status}); its input is in ${WORK}/artifacts/")
endif()
