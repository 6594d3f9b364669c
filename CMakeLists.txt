cmake_minimum_required(VERSION 3.25)
project(twoPhaseSph VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the solver is useless unoptimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/etc/cmake)

option(SPH_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(SPH_BUILD_TESTS "Build the test suite" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)
find_package(Gmsh REQUIRED)

include(SphWarnings)

add_subdirectory(solver)
add_subdirectory(utilities)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
