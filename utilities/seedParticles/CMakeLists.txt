sph_application(seedParticles SOURCES main.C LIBS sph::geometry sph::sph sph::io sph::core)
