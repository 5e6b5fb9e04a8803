# lancer_tests: unit, loader and render tests (GoogleTest), registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE LANCER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(APPEND LANCER_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/test_scenes.cpp)
add_executable(lancer_tests ${LANCER_TEST_SOURCES})
target_link_libraries(lancer_tests PRIVATE lancer_core GTest::gtest_main)
target_include_directories(lancer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lancer_tests PRIVATE
  LANCER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LANCER_BINARY="$<TARGET_FILE:lancer>")
add_dependencies(lancer_tests lancer)
gtest_discover_tests(lancer_tests DISCOVERY_TIMEOUT 60)
