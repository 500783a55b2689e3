# MotionPyramid: batched humanoid physics, nn, RL and the motion pyramid.
cmake_minimum_required(VERSION 3.25)
project(MotionPyramid LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MPYR_NATIVE "Compile for this machine's instruction set (-march=native)" ON)
# Replay that holds across machines (docs/physics.md, "Portable builds"): a fixed instruction-set
# level (x86-64-v4: AVX-512 F/BW/CD/DQ/VL, which both CPU kinds of this project have), no FP
# contraction, and nn's GEMM on Eigen with fixed cache sizes instead of a CPU-dispatched library.
option(MPYR_PORTABLE "Portable build: -march=x86-64-v4, -ffp-contract=off, Eigen GEMM" OFF)
if(MPYR_PORTABLE)
  set(MPYR_NATIVE OFF CACHE BOOL "" FORCE)
  set(MPYR_NN_GEMM "eigen" CACHE STRING "" FORCE)
endif()
option(MPYR_WERROR "Treat warnings as errors" OFF)
option(MPYR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/MpyrCompileOptions.cmake)
include(cmake/MpyrPython.cmake)

find_package(OpenMP REQUIRED)
# Data-parallel training (docs/distributed.md): on when an MPI is found (Debian: libopenmpi-dev); without it
# mpyr builds and runs as one process.
find_package(MPI COMPONENTS CXX QUIET)
option(MPYR_MPI "Data-parallel training over MPI (mpirun -np N mpyr train ...)" ${MPI_CXX_FOUND})
if(MPYR_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MPYR_MPI is ON but no MPI for C++ was found (Debian: libopenmpi-dev)")
endif()
message(STATUS "MPYR_MPI: ${MPYR_MPI}")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# Standard formats through Debian's libraries (scripts/setup.sh installs them): the .npz zip
# container (libzip-dev; through pkg-config: Debian 12's libzip CMake config needs the zipcmp tools).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)
# The TOML configs (libtomlplusplus-dev; rl/config_text.cpp).
find_package(tomlplusplus 3 REQUIRED CONFIG)
# JSON (nlohmann-json3-dev, header-only): reading run files, quoting the commands' JSON strings.
find_package(nlohmann_json 3 REQUIRED CONFIG)
# The command line (libcli11-dev, header-only): the commands' options and their --help
# (apps/cli.cpp, apps/main.cpp; found here so that tests/apps sees the target too).
find_package(CLI11 2 REQUIRED CONFIG)

enable_testing()
include(CTest)

# Layers, lowest first. A layer only links the layers listed before it.
foreach(layer engine nn humanoid viz rl pyramid apps python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
