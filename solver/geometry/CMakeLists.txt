# sph::geometry: pre-processing for seedParticles and makeBoundaryParticles
# (gmsh geometry, lattice seeding, wall layers, the initial state's subsets).
# Not part of the physics library: the solver does not link gmsh.
file(GLOB SPH_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sph_geometry ${SPH_GEOMETRY_SOURCES})
add_library(sph::geometry ALIAS sph_geometry)
target_include_directories(sph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph_geometry PUBLIC sph::sph sph::io sph::core PRIVATE Gmsh::Gmsh)
sph_target_defaults(sph_geometry)
