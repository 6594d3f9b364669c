sph_application(reconstructParticles SOURCES main.C LIBS sph::parallel sph::io sph::core)
