sph_application(probeParticles SOURCES main.C LIBS sph::sph sph::io sph::core)
