# whirl: linear stability and run-ups of rotors in hydrodynamic journal bearings.
cmake_minimum_required(VERSION 3.20)
# C is enabled because SUNDIALS' CMake config needs the OpenMP C target.
project(whirl VERSION 0.1.0 LANGUAGES C CXX)

option(WHIRL_BUILD_TESTS "Build the tests" ON)
option(WHIRL_BUILD_BENCH "Build the benchmarks" ON)
option(WHIRL_WITH_MPI "Build MPI-distributed screening" OFF)
option(WHIRL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(WHIRL_FUZZ "Build the case-reader fuzz target (clang, libFuzzer)" OFF)
option(WHIRL_PYTHON "Build the Python module (pybind11) into build/python" OFF)
option(WHIRL_NATIVE "Compile for this CPU (-march=native); binaries may not run on others" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-use-after-free)
endif()
if(WHIRL_NATIVE)
  add_compile_options(-march=native)
endif()

if(WHIRL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra 1.0 REQUIRED CONFIG)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS
  cvode ida nvecserial sunmatrixdense sunmatrixsparse sunlinsoldense sunlinsolklu)
find_package(tomlplusplus 3.3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

include(cmake/whirl_suitesparse.cmake)
# Exported as whirl::suitesparse; an installed config sets its paths again (whirlConfig.cmake).
add_library(whirl_suitesparse INTERFACE)
set_target_properties(whirl_suitesparse PROPERTIES EXPORT_NAME suitesparse)
target_include_directories(whirl_suitesparse SYSTEM INTERFACE $<BUILD_INTERFACE:${SUITESPARSE_INCLUDE_DIR}>)
target_link_libraries(whirl_suitesparse INTERFACE $<BUILD_INTERFACE:${SUITESPARSE_LIBRARIES}>)

if(WHIRL_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

add_subdirectory(src)
add_subdirectory(stability)
add_subdirectory(transient)
add_subdirectory(api)
add_subdirectory(src/cli)
include(cmake/install.cmake)
if(WHIRL_PYTHON)
  # Debian's python3 by default: the one apt's pybind11, numpy, pytest and matplotlib are for
  # (a python3 earlier on PATH, e.g. pyenv's, lacks them); another: -DPython3_EXECUTABLE=...
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  # The static libraries go into the module: position-independent (the executables stay as they are).
  set_target_properties(whirl_core whirl_stability whirl_transient whirl_api PROPERTIES
    POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()

if(WHIRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WHIRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WHIRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WHIRL_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  add_subdirectory(tests/fuzz)
endif()
