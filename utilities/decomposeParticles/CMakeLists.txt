sph_application(decomposeParticles SOURCES main.C LIBS sph::parallel sph::io sph::core)
