# One bounded fuzz run (cmake -P): replay the committed crash regressions, then fuzz for SECONDS
# starting from the seed corpus; a crash fails the test and leaves crash-* files in CORPUS/..
file(MAKE_DIRECTORY ${CORPUS})
# leaks inside OpenImageIO's, TBB's and Embree's process-lifetime state are not lancer's
get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
# intercept_tls_get_addr=0: see tests/sanitize/lsan.supp (LeakSanitizer's tracer crash on dynamic TLS)
set(ENV{ASAN_OPTIONS} "intercept_tls_get_addr=0")
set(ENV{LSAN_OPTIONS} "suppressions=${here}/../tests/sanitize/lsan.supp:print_suppressions=0")
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${CORPUS})
file(GLOB regressions ${REGRESSIONS}/*)
if(regressions)
  execute_process(COMMAND ${TARGET} ${regressions} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a committed crash input crashes again")
  endif()
endif()
get_filename_component(parent ${CORPUS} DIRECTORY)
execute_process(COMMAND ${TARGET} ${CORPUS} -max_total_time=${SECONDS} -rss_limit_mb=4096 -timeout=10
                        -print_final_stats=1 -artifact_prefix=${parent}/
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" execs "${err}")
message(STATUS "${TARGET}: ${execs}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a failure:\n${err}")
endif()
