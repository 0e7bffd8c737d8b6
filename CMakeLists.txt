cmake_minimum_required(VERSION 3.25)
# Release optimizes at -O2 rather than CMake's -O3: measured on 2 cores (README, Build), -O2
# compiles every unit about a fifth faster, and `dpcheck verify` runs no slower and writes
# byte-identical results (no -ffast-math either way, so IEEE results do not depend on the
# level). Set before project() so that a cache value the user gives still wins; the
# benchmark keeps -O3 (bench/CMakeLists.txt).
if(NOT DEFINED CACHE{CMAKE_CXX_FLAGS_RELEASE})
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags used by the CXX compiler during RELEASE builds.")
endif()
project(dpcheck VERSION 0.1.0 DESCRIPTION "Verification harness for star-tracker DP-matrix variants" LANGUAGES CXX)

# Tests and benchmarks default on only when dpcheck is the top-level project, so that a
# parent project embedding it with add_subdirectory does not build our test suite.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DPCHECK_TOP_LEVEL ON)
else()
  set(DPCHECK_TOP_LEVEL OFF)
endif()
option(DPCHECK_BUILD_TESTS "Build the dpcheck test suite" ${DPCHECK_TOP_LEVEL})
option(DPCHECK_BUILD_BENCHMARKS "Build the Google Benchmark target" ${DPCHECK_TOP_LEVEL})
option(DPCHECK_WERROR "Treat compiler warnings as errors" OFF)
option(DPCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Unity (jumbo) build: each target's sources compiled a batch at a time, so the headers every
# unit shares (Eigen, Boost.Multiprecision, CLI11, nlohmann-json, rapidcheck) are parsed and
# their templates instantiated and optimized once per batch instead of once per file. Measured
# on 2 cores (README, Build): the largest single saving of compile time available here.
option(DPCHECK_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(DPCHECK_UNITY_BATCH 0 CACHE STRING "Sources per unity batch (0: one batch per target)")
if(DPCHECK_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${DPCHECK_UNITY_BATCH})
endif()

# Added after the Release flags of test executables (cmake/DpcheckTest.cmake); empty keeps
# the Release level for them too.
set(DPCHECK_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimization of the test units in Release builds")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(MPFR 4.1 REQUIRED)
find_package(Arb 2.19 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the configuration
# rapidcheck drives the property library, which `dpcheck verify` runs: not test-only.
find_package(rapidcheck REQUIRED)

# Every dpcheck target links this for its warning and sanitizer flags.
add_library(dpcheck_options INTERFACE)
add_library(dpcheck::options ALIAS dpcheck_options)
target_compile_options(dpcheck_options INTERFACE -Wall -Wextra -Wpedantic
                                                 $<$<BOOL:${DPCHECK_WERROR}>:-Werror>)
# GCC 12 reports a false -Wrestrict inside libstdc++'s std::string whenever Boost's
# number::str() is inlined at -O2 and above (GCC bug 105329, fixed in GCC 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(dpcheck_options INTERFACE -Wno-restrict)
endif()
if(DPCHECK_SANITIZE)
  target_compile_options(dpcheck_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(dpcheck_options INTERFACE -fsanitize=address,undefined)
  # GCC 12 with -fsanitize=address reports a false -Wmaybe-uninitialized inside libstdc++'s
  # std::regex compiler (std::function in _State; GCC bug 105616, open through GCC 14). It
  # stays a warning in the sanitizer build, not an error; the ci build keeps it an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(dpcheck_options INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()
target_include_directories(dpcheck_options INTERFACE "${PROJECT_SOURCE_DIR}")

add_subdirectory(text)
add_subdirectory(distribute)
add_subdirectory(flight)
add_subdirectory(variants)
add_subdirectory(geometry)
add_subdirectory(oracle)
add_subdirectory(properties)
add_subdirectory(mutants)
add_subdirectory(analysis)
add_subdirectory(reports)
add_subdirectory(narrative)
add_subdirectory(verify)
add_subdirectory(cli)

if(DPCHECK_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(DpcheckTest)
  add_subdirectory(tests)
endif()
if(DPCHECK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
