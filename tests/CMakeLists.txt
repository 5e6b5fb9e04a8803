# lancer_tests: unit, loader and render tests (GoogleTest), registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE LANCER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER LANCER_TEST_SOURCES EXCLUDE REGEX "/(assets|stability|oiio)/")
list(APPEND LANCER_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/test_scenes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/gltf_fixture.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/chi_square.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/spherical_grid.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/chi2.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/gltf_render.cpp)
add_executable(lancer_tests ${LANCER_TEST_SOURCES})
target_link_libraries(lancer_tests PRIVATE lancer_core GTest::gtest_main nlohmann_json::nlohmann_json Imath::Imath)
target_include_directories(lancer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lancer_tests PRIVATE
  LANCER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LANCER_BINARY="$<TARGET_FILE:lancer>")
add_dependencies(lancer_tests lancer)
if(LANCER_SANITIZE)
  # under the sanitizers: the unit and loader tests, and a few small renders (label sanitize)
  gtest_discover_tests(lancer_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS sanitize)
  foreach(scene cornell penumbra glossy textured)
    set(file ${CMAKE_SOURCE_DIR}/scenes/${scene}.json)
    if(NOT EXISTS ${file})
      set(file ${CMAKE_SOURCE_DIR}/scenes/${scene}.gltf)
    endif()
    add_test(NAME sanitize.render.${scene} COMMAND lancer render ${file} --width 48 --height 48 --spp 2 -o ${CMAKE_BINARY_DIR}/sanitize-${scene}.exr)
    set_tests_properties(sanitize.render.${scene} PROPERTIES LABELS sanitize)
  endforeach()
else()
  gtest_discover_tests(lancer_tests DISCOVERY_TIMEOUT 60)
endif()

# Image regression: every scene in scenes/ is rendered at the reference settings and compared with
# tests/references/<scene>.exr (regenerate them with scripts/update-references).
set(LANCER_REGRESSION_RENDER_ARGS "--width 128 --height 128 --spp 16" CACHE STRING "lancer render arguments of the references")
set(LANCER_REGRESSION_MAX_RELMSE 1e-5)
set(LANCER_REGRESSION_FAIL_THRESHOLD 0.02)
set(LANCER_REGRESSION_FAIL_PERCENT 0.05)
set(LANCER_REGRESSION_COMPARE_ARGS
    "--max-relmse ${LANCER_REGRESSION_MAX_RELMSE} --fail-threshold ${LANCER_REGRESSION_FAIL_THRESHOLD} --fail-percent ${LANCER_REGRESSION_FAIL_PERCENT}")
set(LANCER_REGRESSION_OUT ${CMAKE_BINARY_DIR}/regression)
find_program(LANCER_OIIOTOOL oiiotool)
target_compile_definitions(lancer_tests PRIVATE
  LANCER_REGRESSION_MAX_RELMSE=${LANCER_REGRESSION_MAX_RELMSE}
  LANCER_REGRESSION_FAIL_THRESHOLD=${LANCER_REGRESSION_FAIL_THRESHOLD}
  LANCER_REGRESSION_FAIL_PERCENT=${LANCER_REGRESSION_FAIL_PERCENT})

add_test(NAME regression.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${LANCER_REGRESSION_OUT})
set_tests_properties(regression.clean PROPERTIES FIXTURES_SETUP regression_out LABELS regression)
file(GLOB LANCER_SCENES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/*.json ${CMAKE_SOURCE_DIR}/scenes/*.gltf
     ${CMAKE_SOURCE_DIR}/scenes/*.glb ${CMAKE_SOURCE_DIR}/scenes/stability/*.json)
foreach(scene IN LISTS LANCER_SCENES)
  get_filename_component(name ${scene} NAME_WE)
  if(scene MATCHES "/stability/")
    set(name stability-${name})
  endif()
  add_test(NAME regression.${name}
    COMMAND ${CMAKE_COMMAND} -DLANCER=$<TARGET_FILE:lancer> -DSCENE=${scene}
            -DREFERENCE=${CMAKE_SOURCE_DIR}/tests/references/${name}.exr -DOUT_DIR=${LANCER_REGRESSION_OUT}
            -DNAME=${name} "-DRENDER_ARGS=${LANCER_REGRESSION_RENDER_ARGS}"
            "-DCOMPARE_ARGS=${LANCER_REGRESSION_COMPARE_ARGS}" -DOIIOTOOL=${LANCER_OIIOTOOL}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/regression/run_regression.cmake)
  set_tests_properties(regression.${name} PROPERTIES LABELS regression FIXTURES_REQUIRED regression_out)
endforeach()

# lancer's EXR and comparison code against OpenImageIO itself (the only test linking it).
file(GLOB LANCER_OIIO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oiio/*_test.cpp)
add_executable(lancer_oiio_tests ${LANCER_OIIO_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_scenes.cpp)
target_link_libraries(lancer_oiio_tests PRIVATE lancer_core GTest::gtest_main OpenImageIO::OpenImageIO)
target_include_directories(lancer_oiio_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(lancer_oiio_tests PRIVATE LANCER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LANCER_BINARY="$<TARGET_FILE:lancer>")
gtest_discover_tests(lancer_oiio_tests DISCOVERY_TIMEOUT 60)

# Optional tier: the Khronos sample models in ../shared/gltf-assets (skips when absent).
add_executable(lancer_gltf_assets_tests assets/gltf_assets_test.cpp)
target_link_libraries(lancer_gltf_assets_tests PRIVATE lancer_core GTest::gtest_main fmt::fmt)
target_compile_definitions(lancer_gltf_assets_tests PRIVATE LANCER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LANCER_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(lancer_gltf_assets_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gltf-assets)

# Numerical stability on hard cases (label stability): docs/stability.md reports their figures.
file(GLOB LANCER_STABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*_test.cpp)
add_executable(lancer_stability_tests ${LANCER_STABILITY_SOURCES})
target_link_libraries(lancer_stability_tests PRIVATE lancer_core GTest::gtest_main fmt::fmt)
target_include_directories(lancer_stability_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lancer_stability_tests PRIVATE LANCER_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LANCER_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(lancer_stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability)

# A real single-node Slurm: job array of tiles + dependent merge (label farm; skips without Slurm).
add_test(NAME farm.slurm_tiles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_test.sh $<TARGET_FILE:lancer> ${CMAKE_SOURCE_DIR})
set_tests_properties(farm.slurm_tiles PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)

# The include graph between source folders follows docs/architecture.md (a lint: fails on any include
# against the layering).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME architecture.layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layers ${CMAKE_SOURCE_DIR})
endif()

# Optional: lancer against Mitsuba 3 with Welch's t-test, and the checks of the cross-check itself
# (docs/mitsuba-crosscheck.md; about an hour on 2 cores with empty caches). Label mitsuba, left out
# of the release preset's default run: `ctest --preset mitsuba`. Skip (77) without a Mitsuba venv.
add_test(NAME mitsuba.crosscheck
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/mitsuba-crosscheck --lancer $<TARGET_FILE:lancer> --out ${CMAKE_BINARY_DIR}/mitsuba-crosscheck)
set_tests_properties(mitsuba.crosscheck PROPERTIES LABELS mitsuba SKIP_RETURN_CODE 77 TIMEOUT 14400 RUN_SERIAL TRUE)
# the environment cross-check alone (issue 15; a few minutes, its reference cached with the others')
add_test(NAME mitsuba.crosscheck.env
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/mitsuba-crosscheck --scenes env-sky --lancer $<TARGET_FILE:lancer> --out ${CMAKE_BINARY_DIR}/mitsuba-crosscheck-env)
set_tests_properties(mitsuba.crosscheck.env PROPERTIES LABELS mitsuba SKIP_RETURN_CODE 77 TIMEOUT 3600 RUN_SERIAL TRUE)
add_test(NAME mitsuba.validate COMMAND ${CMAKE_SOURCE_DIR}/scripts/mitsuba-crosscheck --validate)
set_tests_properties(mitsuba.validate PROPERTIES LABELS mitsuba SKIP_RETURN_CODE 77 TIMEOUT 1800 RUN_SERIAL TRUE)
