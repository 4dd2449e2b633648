# core/score: pure scoring functions and the metric registry.
ab_module(score SOURCES metrics.cpp DEPS ab_geom Eigen3::Eigen)
