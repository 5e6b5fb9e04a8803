# libFuzzer targets (configure with --preset fuzz: clang, -DLANCER_FUZZ=ON). Each runs for
# LANCER_FUZZ_SECONDS under CTest (label fuzz) on a copy of its seed corpus.
set(LANCER_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under CTest")
foreach(target scene_json gltf obj)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lancer_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus/${target})
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_COMMAND} -DTARGET=$<TARGET_FILE:fuzz_${target}> -DCORPUS=${corpus} -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
            -DSECONDS=${LANCER_FUZZ_SECONDS} -DREGRESSIONS=${CMAKE_SOURCE_DIR}/tests/fuzz-regressions/${target}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
