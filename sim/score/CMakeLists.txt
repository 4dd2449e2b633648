# sim/score: pure scoring functions and the metric registry. Globbed: one file per score.
file(GLOB score_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ab_module(score SOURCES ${score_sources} DEPS ab_geom Eigen3::Eigen)
