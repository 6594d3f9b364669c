sph_application(listTimes SOURCES main.C LIBS sph::core)
