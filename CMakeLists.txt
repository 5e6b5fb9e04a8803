# lancer: a command-line Whitted ray tracer on Embree, OpenImageIO, GLM and tinygltf.
cmake_minimum_required(VERSION 3.25)
project(lancer VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LANCER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LANCER_BUILD_BENCH "Build the Google Benchmark micro-benchmarks (bench/)" ON)
option(LANCER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LANCER_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(LANCER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LANCER_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_compile_options(-Wall -Wextra)

# The built-in default scene is scenes/cornell.json, compiled into the binary.
file(READ ${CMAKE_SOURCE_DIR}/scenes/cornell.json LANCER_DEFAULT_SCENE_JSON)
configure_file(src/io/default_scene.cpp.in ${CMAKE_BINARY_DIR}/generated/default_scene.cpp @ONLY)
configure_file(src/core/version.cpp.in ${CMAKE_BINARY_DIR}/generated/version.cpp @ONLY)

file(GLOB_RECURSE LANCER_CORE_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/texture/*.cpp src/scene/*.cpp src/light/*.cpp src/bsdf/*.cpp src/accel/*.cpp src/render/*.cpp src/io/*.cpp src/io/gltf/*.cpp src/compare/*.cpp)
add_library(lancer_core STATIC ${LANCER_CORE_SOURCES}
  ${CMAKE_BINARY_DIR}/generated/default_scene.cpp
  ${CMAKE_BINARY_DIR}/generated/version.cpp)
target_include_directories(lancer_core PUBLIC include PRIVATE src)
target_link_libraries(lancer_core
  PUBLIC glm::glm
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR OpenEXR::OpenEXRCore TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fmt::fmt ${CMAKE_DL_LIBS})

# OpenImageIO lives in a module that lancer loads (dlopen) only for the formats other than EXR:
# linking it would cost every process 0.3-0.6 s of dynamic linking (docs/startup.md). It is
# looked for next to the binary (build tree), then in LIBDIR/lancer relative to BINDIR (install).
include(GNUInstallDirs)
add_library(lancer_oiio MODULE src/modules/oiio/oiio_module.cpp)
target_include_directories(lancer_oiio PRIVATE include src)
target_link_libraries(lancer_oiio PRIVATE OpenImageIO::OpenImageIO)
target_compile_definitions(lancer_oiio PRIVATE LANCER_VERSION="${PROJECT_VERSION}")
set_target_properties(lancer_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(NOT LANCER_SANITIZE AND NOT LANCER_FUZZ)
  target_link_options(lancer_oiio PRIVATE -Wl,--no-undefined)
endif()
file(RELATIVE_PATH LANCER_MODULE_RELATIVE_DIR /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/lancer)
set_source_files_properties(src/io/image_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "LANCER_MODULE_RELATIVE_DIR=\"${LANCER_MODULE_RELATIVE_DIR}\";LANCER_BUILD_MODULE_DIR=\"${CMAKE_BINARY_DIR}\"")
add_dependencies(lancer_core lancer_oiio)

# The commit for `lancer --version`, refreshed at every build (the file changes only with the commit).
add_custom_target(lancer_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/commit.cpp -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/commit.cpp
  COMMENT "Recording the git commit")

file(GLOB_RECURSE LANCER_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(lancer ${LANCER_APP_SOURCES} ${CMAKE_BINARY_DIR}/generated/commit.cpp)
add_dependencies(lancer lancer_commit)
target_link_libraries(lancer PRIVATE lancer_core CLI11::CLI11 fmt::fmt TBB::tbb nlohmann_json::nlohmann_json)
target_include_directories(lancer PRIVATE src)
# tinygltf has no version macro: its package version, for `lancer --version`
target_compile_definitions(lancer PRIVATE LANCER_TINYGLTF_VERSION="${TinyGLTF_VERSION}")

install(TARGETS lancer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS lancer_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lancer)

# Procedural meshes for the sample scenes (dense OBJ files are generated into the build folder,
# next to the binary, where scenes find them: see include/lancer/io/asset_path.h).
add_executable(lancer-mkmesh tools/mkmesh.cpp)
target_link_libraries(lancer-mkmesh PRIVATE glm::glm)
set(LANCER_GENERATED_MESH_DIR ${CMAKE_BINARY_DIR}/scenes/meshes/generated)
add_custom_command(
  OUTPUT ${LANCER_GENERATED_MESH_DIR}/knot.obj
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LANCER_GENERATED_MESH_DIR}
  COMMAND lancer-mkmesh knot 200000 ${LANCER_GENERATED_MESH_DIR}/knot.obj
  DEPENDS lancer-mkmesh
  COMMENT "Generating ${LANCER_GENERATED_MESH_DIR}/knot.obj")
add_custom_target(scene_meshes ALL DEPENDS ${LANCER_GENERATED_MESH_DIR}/knot.obj)

if(LANCER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LANCER_BUILD_BENCH AND NOT LANCER_FUZZ)
  add_subdirectory(bench)
endif()

# lancer's own glTF sample scenes are generated by this tool (scripts/make-gltf-scenes) and committed.
add_executable(lancer-mkgltf tools/mkgltf.cpp)
target_link_libraries(lancer-mkgltf PRIVATE glm::glm nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)

if(LANCER_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
