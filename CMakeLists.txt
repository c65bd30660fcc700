cmake_minimum_required(VERSION 3.22)
project(dkgrasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DKGRASP_BUILD_TESTS "Build the unit tests" ON)
option(DKGRASP_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(DKGRASP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DKGRASP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)  # defines dkgrasp_warnings (interface target every target links)
include(PrecompiledHeaders)  # dkgrasp_precompile(target headers...)
include(Stages)  # dkgrasp_add_stage(target ...): one library per stage folder

if(DKGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DKGRASP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DKGRASP_BUILD_FUZZERS needs -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every project target; the fuzzers link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nanoflann 1.4 REQUIRED)
find_package(Qhull 8.0 REQUIRED)  # Debian's libqhull-dev: the hull behind the grasp ε
find_package(PkgConfig REQUIRED)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(tools)  # nothing built by default

if(DKGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(DKGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)  # the fuzz target: its replay test, and the fuzzer itself on request
