sph_application(sphToVTK SOURCES main.C LIBS sph::io sph::core)
