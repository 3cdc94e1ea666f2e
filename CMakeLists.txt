cmake_minimum_required(VERSION 3.25)
project(uavca VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UAVCA_WERROR "Treat warnings as errors" OFF)
option(UAVCA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(UAVCA_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)
# The Python module (python/): every library is then position-independent, to be linked into it.
option(UAVCA_BUILD_PYTHON "Build the Python module uavca (python/)" ON)
if(UAVCA_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside libstdc++ for `"text" + std::string` at -O2
  # (GCC bug 105329, fixed in 13); the warning is silenced there only.
  add_compile_options(-Wno-restrict)
endif()
if(UAVCA_WERROR)
  add_compile_options(-Werror)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer, for CI's second pass of the suite (a Debug
# build, scripts/sanitize.sh): any report aborts the test that made it, so a clean suite means
# zero reports.
option(UAVCA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(UAVCA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  # A report needs file and line, not variables: line tables only, which halve the debug
  # information's share of the compile.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # The sanitizers' instrumentation makes GCC's -Wmaybe-uninitialized report false positives
    # (GCC's manual says so; here: inside libstdc++'s std::regex at -O1), so it is off here
    # only; the ordinary build keeps it.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # The libraries and the command line run the suite's simulations and studies and are built at
  # -O1 (src/, app/): about twice as fast as -O0 under the sanitizers. The test files, which
  # only drive them, stay at the Debug build's -O0, which compiles in less than half the time.
  set(UAVCA_SANITIZE_OPTIMISATION -O1)
endif()

# valgrind's memcheck (scripts/memcheck.sh): every test binary runs under it, and so does every
# `uavca` an end-to-end test starts; an error, or a leak, fails the test (tests/CMakeLists.txt).
option(UAVCA_MEMCHECK "Run every GoogleTest suite under valgrind's memcheck" OFF)

# libFuzzer fuzz targets for the readers of untrusted input (fuzz/, run by scripts/fuzz.sh).
# Clang only; every library is instrumented for coverage and the sanitizers, so the flags are
# global. A UBSan report aborts, or libFuzzer would not count it as a finding.
option(UAVCA_FUZZ "Build the libFuzzer fuzz targets (clang only)" OFF)
if(UAVCA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "UAVCA_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Line tables only: a finding's stack needs file and line, not variables.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation in Release: the A* search loop calls into the heuristics and the
# dangerous grids across modules, and inlining them there makes a re-plan about 20 % faster.
include(CheckIPOSupported)
check_ipo_supported(RESULT uavca_ipo OUTPUT uavca_ipo_why LANGUAGES CXX)
if(uavca_ipo)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
# COIN-OR CBC for the MILP planner (Debian coinor-libcbc-dev ships pkg-config files, no CMake
# package).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
# GeographicLib for the test bed's geodetic course files (pkg-config only on Debian).
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_package(Threads REQUIRED)

# One library target per module; dependencies run one way:
# core <- world <- detect <- plan <- planners ; sim sees only plan's interfaces ; io knows formats.
add_subdirectory(src)
add_subdirectory(app)

if(UAVCA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# After the tests' enable_testing(), so that its pytest suites are CTest's too.
if(UAVCA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(UAVCA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(UAVCA_FUZZ)
  add_subdirectory(fuzz)
endif()
