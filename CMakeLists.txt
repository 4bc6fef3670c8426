cmake_minimum_required(VERSION 3.18)
project(bitsim VERSION 0.1.0 LANGUAGES CXX)

# One folder = one target = one namespace (docs/design.md, "Layout").
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Geometry code is unusably slow without optimisation; Release is the default.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every library links into the Python module (python/), a shared object, too. Without semantic
# interposition the compiler still inlines and specialises their functions as it does for the
# executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Same input, same bytes out: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off -Wall -Wextra -Wpedantic)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(BITSIM_ASSERTS "Keep internal invariant checks (assert) in optimised builds" OFF)
if(BITSIM_ASSERTS)
  add_compile_options(-UNDEBUG)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer for every target (the `sanitize` preset):
# memory errors and undefined behaviour stop the program with a report.
option(BITSIM_SANITIZE "Build with ASan and UBSan" OFF)
# CI's sanitizer job (the `sanitize-ci` preset) leaves the exact engine's CGAL units as the release
# build compiles them, so ccache gives them back instead of compiling them for minutes each
# again; everything else, the command line's code included, is instrumented.
option(BITSIM_SANITIZE_EXACT_ENGINE "With BITSIM_SANITIZE, instrument brep/ too" ON)
set(BITSIM_SANITIZER_OPTIONS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(BITSIM_SANITIZE)
  add_compile_options(${BITSIM_SANITIZER_OPTIONS})
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)

# libFuzzer targets for every reader of user files (clang only; the `fuzz` preset). Such a build
# holds the core library and the fuzz targets alone, instrumented with ASan and UBSan.
option(BITSIM_FUZZ "Build only the libFuzzer targets (clang)" OFF)
if(BITSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BITSIM_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

option(BITSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BITSIM_BUILD_BENCH "Build the benchmarks" ON)

find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(voxel)
add_subdirectory(brep)
add_subdirectory(engines)
add_subdirectory(report)
add_subdirectory(tools)
add_subdirectory(python)
include(cmake/install.cmake)
if(BITSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BITSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
