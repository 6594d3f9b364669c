sph_application(makeBoundaryParticles SOURCES main.C LIBS sph::geometry sph::sph sph::io sph::core)
