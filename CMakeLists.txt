cmake_minimum_required(VERSION 3.25)
project(docksim VERSION 0.1.0 LANGUAGES CXX)

option(DOCKSIM_NATIVE "Compile with -march=native (fastest; results may differ in the last bits across CPUs)" ON)
option(DOCKSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DOCKSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
# libFuzzer harnesses for the readers (tests/fuzz): clang only, with the `fuzz` preset's flags.
option(DOCKSIM_FUZZ "Build the libFuzzer harnesses (tests/fuzz; needs clang and -fsanitize=fuzzer-no-link)" OFF)
option(DOCKSIM_TSAN_TESTS "Build docksim_tsan_tests: the threaded code's tests in one program, for ThreadSanitizer (cmake --preset tsan)" OFF)
if(DOCKSIM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DOCKSIM_FUZZ needs clang (Debian: clang-14 and libclang-rt-14-dev; cmake --preset fuzz), "
                      "not ${CMAKE_CXX_COMPILER_ID}")
endif()
# The Python package (python/): on by default when pybind11 (Debian's pybind11-dev) is found.
# Debian's /usr/bin/python3, not whatever python3 comes first on PATH, unless one is given.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
set(docksim_python_default ${pybind11_FOUND})
if(CMAKE_CXX_FLAGS MATCHES "fsanitize")
  set(docksim_python_default OFF)  # a sanitized extension does not load into a plain python3
endif()
option(DOCKSIM_PYTHON "Build the Python package docksim (python/; needs pybind11)" ${docksim_python_default})
if(DOCKSIM_PYTHON)
  # The extension is a shared object: every static library it links must be position-independent
  # code (-fno-semantic-interposition on docksim_flags below keeps results bit-identical).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# MPI (OpenMPI: Debian's libopenmpi-dev): data-parallel PPO and `docksim sweep --executor mpi`
# (agents/mpi/). On when found, off under the sanitizers (OpenMPI's own allocations are not
# LeakSanitizer-clean); without it both say which packages to install.
set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C API from C++ (not the removed C++ bindings)
find_package(MPI COMPONENTS CXX QUIET)
set(docksim_mpi_default ${MPI_CXX_FOUND})
if(CMAKE_CXX_FLAGS MATCHES "fsanitize")
  set(docksim_mpi_default OFF)
endif()
option(DOCKSIM_MPI "Build with MPI: data-parallel PPO, docksim sweep --executor mpi (needs OpenMPI)" ${docksim_mpi_default})

# Flags shared by every docksim target.
add_library(docksim_flags INTERFACE)
target_compile_features(docksim_flags INTERFACE cxx_std_20)
# GCC 12 reports false -Wmaybe-uninitialized / -Wrestrict inside Eigen AVX-512 and libstdc++.
target_compile_options(docksim_flags INTERFACE -Wall -Wextra -Wpedantic
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict> $<$<CONFIG:Release>:-O3>)
if(DOCKSIM_NATIVE)
  target_compile_options(docksim_flags INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-march=native>)
endif()
if(DOCKSIM_PYTHON)
  # Position-independent libraries without interposable functions: the optimiser sees them as it
  # sees the default PIE executables, so the CLI's results do not change (golden hashes).
  target_compile_options(docksim_flags INTERFACE -fno-semantic-interposition)
endif()

# `cmake --install build --prefix P`: P/bin/docksim, its data in P/share/docksim (found relative
# to the executable: tools/docksim/data_dir.h), the Python package in
# P/lib/python3/dist-packages/docksim when it is built (python/CMakeLists.txt).
include(GNUInstallDirs)
set(DOCKSIM_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/docksim)
install(DIRECTORY scenarios assets configs DESTINATION ${DOCKSIM_INSTALL_DATADIR})

add_subdirectory(engine)
add_subdirectory(agents)
add_subdirectory(tools)
if(DOCKSIM_PYTHON)
  add_subdirectory(python)
endif()

if(DOCKSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DOCKSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DOCKSIM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
