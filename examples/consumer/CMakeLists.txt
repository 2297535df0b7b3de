# A project of its own that uses an installed tie:
#
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<tie's install prefix>
#   cmake --build build-consumer && build-consumer/tie_consumer && build-consumer/tie_consumer_planner
#
# It needs no flags of tie's: the targets carry their include directories, the compile definitions
# that fix Eigen's layout, and every library they link (also the private ones of the static
# libraries). tests/apps/install_consumer.sh builds and runs it against a fresh install in CI; the regions
# between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
cmake_minimum_required(VERSION 3.22)
project(tie_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# doc:begin find_package
find_package(tie 0.1 REQUIRED)  # tie::engine, tie::kernels, tie::planners, tie::ompl

# The reachability library from matrices, batched Alg. 1 samples and a batched Alg. 2 decision.
add_executable(tie_consumer main.cpp)
target_link_libraries(tie_consumer PRIVATE tie::kernels)  # and tie::engine, through it

# tie's planner and its OMPL glue (FCL, OMPL and Boost come with the targets).
add_executable(tie_consumer_planner planner.cpp)
target_link_libraries(tie_consumer_planner PRIVATE tie::planners tie::ompl)
# doc:end find_package
message(STATUS "tie ${tie_VERSION} from ${tie_DIR}")
