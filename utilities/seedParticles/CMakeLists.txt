sph_application(seedParticles SOURCES main.C LIBS sph::sph sph::io sph::core)
