sph_application(twoPhaseSph SOURCES main.C CaseRunner.C ParallelRun.C LIBS sph::sph sph::parallel sph::io sph::core)
target_include_directories(twoPhaseSph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
