# Mesh loading and the shipped docking station. This target compiles the mesh loader and the
# error type directly, so it builds and runs while the rest of the engine is being edited.
# Works as a subdirectory of docksim, or alone: cmake -S tests/mesh -B build-mesh/standalone
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(docksim_mesh_tests LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  get_filename_component(DOCKSIM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  add_library(docksim_flags INTERFACE)
  target_compile_options(docksim_flags INTERFACE -Wall -Wextra -Wpedantic)
else()
  set(DOCKSIM_ROOT ${PROJECT_SOURCE_DIR})
endif()
find_package(assimp REQUIRED)

add_executable(docksim_mesh_tests
  test_mesh.cpp
  ${DOCKSIM_ROOT}/engine/src/mesh/mesh_loader.cpp
  ${DOCKSIM_ROOT}/engine/src/mesh/ply_header.cpp
  ${DOCKSIM_ROOT}/engine/src/io/error.cpp
  ${DOCKSIM_ROOT}/engine/src/io/input_limits.cpp
)
target_include_directories(docksim_mesh_tests PRIVATE ${DOCKSIM_ROOT}/engine/include ${DOCKSIM_ROOT}/engine/src/mesh)
target_compile_features(docksim_mesh_tests PRIVATE cxx_std_20)
target_compile_definitions(docksim_mesh_tests PRIVATE DOCKSIM_SOURCE_DIR="${DOCKSIM_ROOT}")
target_link_libraries(docksim_mesh_tests PRIVATE
  docksim_flags Eigen3::Eigen assimp::assimp GTest::gtest_main)
gtest_discover_tests(docksim_mesh_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The committed station files are exactly what tools/gen_station.py writes.
add_test(NAME station_assets_reproducible
  COMMAND /usr/bin/python3 ${DOCKSIM_ROOT}/tools/gen_station.py --check)
set_tests_properties(station_assets_reproducible PROPERTIES LABELS unit)
