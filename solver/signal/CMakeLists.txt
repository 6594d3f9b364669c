# sph::signal: post-processing of time series for chebyshevFilter (the
# paper's Chebyshev low-pass filter, resampling, blocks of a series).
file(GLOB SPH_SIGNAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sph_signal ${SPH_SIGNAL_SOURCES})
add_library(sph::signal ALIAS sph_signal)
target_include_directories(sph_signal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_signal PUBLIC sph::io sph::core)
sph_target_defaults(sph_signal)
