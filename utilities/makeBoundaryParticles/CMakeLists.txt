sph_application(makeBoundaryParticles SOURCES main.C LIBS sph::sph sph::io sph::core)
