sph_application(chebyshevFilter SOURCES main.C LIBS sph::signal sph::io sph::core)
