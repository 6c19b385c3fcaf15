cmake_minimum_required(VERSION 3.22)
project(hector LANGUAGES CXX VERSION 0.1.0)

# HECTOR control stack: MuJoCo simulation and force-and-moment MPC controller.
# Build: cmake -S . -B build && cmake --build build -j2 && ctest --test-dir build -j2

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HECTOR_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(HECTOR_NATIVE "Compile with -march=native (benchmarks only; off by default)" OFF)
option(HECTOR_BUILD_TESTS "Build the unit and scenario tests" ON)
option(HECTOR_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(HECTOR_BUILD_VIEWER "Build the GLFW viewer" ON)

include(cmake/HectorHelpers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(HECTOR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(HECTOR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# absolute path to the repository, compiled into tests and the CLI to find models/ and config/
set(HECTOR_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
# the QP test data of the repository (tests/data/qp: one .tar.xz per set, README there),
# unpacked into the build tree at configure time; HECTOR_QP_DATA_DIR holds maros/, mpc/, hector/
hector_unpack_qp_data(HECTOR_QP_DATA_DIR)

add_subdirectory(src/hector)
if(HECTOR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HECTOR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
