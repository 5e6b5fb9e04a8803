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

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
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
  src/core/*.cpp src/scene/*.cpp src/accel/*.cpp src/render/*.cpp src/io/*.cpp src/io/gltf/*.cpp src/compare/*.cpp)
add_library(lancer_core STATIC ${LANCER_CORE_SOURCES}
  ${CMAKE_BINARY_DIR}/generated/default_scene.cpp
  ${CMAKE_BINARY_DIR}/generated/version.cpp)
target_include_directories(lancer_core PUBLIC include PRIVATE src)
target_link_libraries(lancer_core
  PUBLIC glm::glm
  PRIVATE embree TBB::tbb OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json fmt::fmt)

file(GLOB LANCER_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(lancer ${LANCER_APP_SOURCES})
target_link_libraries(lancer PRIVATE lancer_core CLI11::CLI11 fmt::fmt TBB::tbb nlohmann_json::nlohmann_json)
target_include_directories(lancer PRIVATE src)

# Procedural meshes for the sample scenes (dense OBJ files are generated, not committed).
add_executable(lancer-mkmesh tools/mkmesh.cpp)
target_link_libraries(lancer-mkmesh PRIVATE glm::glm)
set(LANCER_GENERATED_MESH_DIR ${CMAKE_SOURCE_DIR}/scenes/meshes/generated)
add_custom_command(
  OUTPUT ${LANCER_GENERATED_MESH_DIR}/knot.obj
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LANCER_GENERATED_MESH_DIR}
  COMMAND lancer-mkmesh knot 200000 ${LANCER_GENERATED_MESH_DIR}/knot.obj
  DEPENDS lancer-mkmesh
  COMMENT "Generating scenes/meshes/generated/knot.obj")
add_custom_target(scene_meshes ALL DEPENDS ${LANCER_GENERATED_MESH_DIR}/knot.obj)

if(LANCER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
