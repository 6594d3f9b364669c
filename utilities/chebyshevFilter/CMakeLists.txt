sph_application(chebyshevFilter SOURCES main.C LIBS sph::sph sph::io sph::core)
