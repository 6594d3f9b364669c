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
# VTK: Debian's libvtk9-dev, or the VTK that ParaView ships (paraview-dev) where ParaView's
# Python is installed: python3-paraview conflicts with python3-vtk9, which libvtk9-dev needs,
# so a machine has one or the other (etc/bootstrap picks and says which). SPH_VTK: auto
# (libvtk9-dev if present, else ParaView's), system, paraview.
set(SPH_VTK "auto" CACHE STRING "VTK to build against: auto, system (libvtk9-dev) or paraview (paraview-dev)")
set_property(CACHE SPH_VTK PROPERTY STRINGS auto system paraview)
set(_sphVtkComponents CommonCore CommonDataModel CommonMisc IOXML)
if(VTK_DIR AND NOT EXISTS "${VTK_DIR}/vtk-config.cmake")
  # the package this build was configured with was removed (libvtk9-dev <-> paraview-dev)
  message(STATUS "twoPhaseSph: ${VTK_DIR} is gone; looking for VTK again")
  unset(VTK_DIR CACHE)
endif()
file(GLOB _sphParaViewVtk LIST_DIRECTORIES true
     "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk" "/usr/lib/cmake/paraview-*/vtk")
if(SPH_VTK STREQUAL "paraview")
  if(NOT _sphParaViewVtk)
    message(FATAL_ERROR "SPH_VTK=paraview, but no ParaView VTK (cmake/paraview-*/vtk): install paraview-dev")
  endif()
  list(GET _sphParaViewVtk 0 _dir)
  set(VTK_DIR "${_dir}" CACHE PATH "VTK's CMake package" FORCE)
  find_package(VTK 9 REQUIRED COMPONENTS ${_sphVtkComponents})
elseif(SPH_VTK STREQUAL "system")
  find_package(VTK 9 REQUIRED COMPONENTS ${_sphVtkComponents})
else()
  find_package(VTK 9 QUIET COMPONENTS ${_sphVtkComponents})
  if(NOT VTK_FOUND AND _sphParaViewVtk)
    list(GET _sphParaViewVtk 0 _dir)
    set(VTK_DIR "${_dir}" CACHE PATH "VTK's CMake package" FORCE)
    find_package(VTK 9 REQUIRED COMPONENTS ${_sphVtkComponents})
  elseif(NOT VTK_FOUND)
    message(FATAL_ERROR "VTK 9 not found: install libvtk9-dev, or paraview-dev where ParaView "
                        "(python3-paraview) is installed (etc/bootstrap does either)")
  endif()
endif()
if(VTK_DIR MATCHES "paraview")
  message(STATUS "twoPhaseSph: VTK ${VTK_VERSION} of ParaView (paraview-dev): ${VTK_DIR}")
else()
  message(STATUS "twoPhaseSph: VTK ${VTK_VERSION} (libvtk9-dev): ${VTK_DIR}")
endif()
find_package(Gmsh REQUIRED)

include(SphWarnings)

add_subdirectory(solver)
add_subdirectory(utilities)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
