cmake_minimum_required(VERSION 3.22)
project(tie VERSION 0.1.0 LANGUAGES CXX)

# Release by default: every number we publish is measured on an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Our code and Debian's OMPL and FCL (built with other flags) instantiate the same Eigen inline
# templates. Hidden visibility keeps our instantiations out of
# the dynamic symbol table, so the shared libraries never bind to them (seen: OMPL freeing memory
# with our AVX build of an Eigen allocator).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(TIE_WERROR "Treat warnings as errors" OFF)
option(TIE_NATIVE "Tune the code for the host CPU (-mtune=native; the ISA stays baseline)" ON)
option(TIE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TIE_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(TIE_BUILD_EXAMPLES "Build the examples (examples/; the docs/api.md snippets)" ON)
# libFuzzer targets for the input readers (fuzz/; clang only; tools/ci/fuzz.sh).
option(TIE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

# The Python package (python/, docs/python.md), on by default whenever pybind11 is found. The
# interpreter defaults to Debian's /usr/bin/python3 (the one with numpy and matplotlib), not
# whatever python3 comes first on PATH; -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the tie package is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(TIE_BUILD_PYTHON "Build the tie Python package (needs pybind11)" ${pybind11_FOUND})
if(TIE_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "TIE_BUILD_PYTHON is ON but pybind11 was not found (Debian: pybind11-dev)")
endif()

# Sanitizer builds (CI runs both): TIE_SANITIZE=address,undefined or TIE_SANITIZE=thread. Every
# finding is fatal (no UBSan recovery), and frame pointers keep the reports' stacks whole. TSan
# sees oneTBB's fork/join through tie/engine/fork_join.hpp, automatically in such a build.
set(TIE_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined or thread; empty: none)")
if(TIE_SANITIZE)
  add_compile_options(-fsanitize=${TIE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TIE_SANITIZE})
endif()

add_compile_options(-Wall -Wextra)
# GCC 12's flow-sensitive warnings misfire on Eigen's vectorised paths for small fixed-size
# objects (dead 4-wide loads from a Vector2d) and on std::string concatenation (GCC bugs 105329,
# 105651, 106199); they stay on with newer compilers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-array-bounds -Wno-restrict -Wno-stringop-overflow)
endif()
if(TIE_WERROR)
  add_compile_options(-Werror)
endif()
# Everything is compiled for the baseline ISA (x86-64: SSE2), so that a library, a sample and a plan
# are the same bits on every CPU; the kernels' hot loops carry AVX2 and AVX-512 versions of
# themselves and choose one at run time (kernels/CMakeLists.txt). TIE_NATIVE only tunes the
# instruction scheduling for the host, which changes no result.
if(TIE_NATIVE)
  add_compile_options(-mtune=native)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(nanoflann REQUIRED)  # header-only, used in planners/ sources only
# COIN-OR CLP, the LP solver of the engine's ZOH steering (docs/steering.md; EPL). Debian ships
# pkg-config files only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TieLibrary)

add_subdirectory(engine)
add_subdirectory(kernels)
add_subdirectory(planners)
add_subdirectory(adapters/ompl)
add_subdirectory(frontend)
add_subdirectory(study)
add_subdirectory(apps/tie)
if(TIE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(TieInstall)

# Workloads and the FMA peak kernel shared by the benchmarks and the kernels' tests (not installed).
if(TIE_BUILD_BENCH OR TIE_BUILD_TESTS)
  add_subdirectory(bench/support)
endif()

if(TIE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(TIE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The libFuzzer targets (TIE_BUILD_FUZZERS), or with the tests their corpus replay (fuzz/).
if(TIE_BUILD_FUZZERS OR TIE_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# After the tests block: the examples register CTest tests (they run the docs/api.md snippets).
if(TIE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
