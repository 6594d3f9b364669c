sph_application(sphDictionary SOURCES main.C LIBS sph::core)
