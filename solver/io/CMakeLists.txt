# sph::io: HDF5 state files, VTK output, postProcessing files
file(GLOB SPH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sph_io ${SPH_IO_SOURCES})
add_library(sph::io ALIAS sph_io)
target_include_directories(sph_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# HDF5 and VTK are PUBLIC only so that the unit tests can build and inspect
# files with the libraries' own readers (the io headers do not include them).
target_link_libraries(sph_io PUBLIC sph::core HDF5::HDF5 ${VTK_LIBRARIES})
sph_target_defaults(sph_io)
