# core/score: pure scoring functions and the metric registry.
ab_module(score
  SOURCES metrics.cpp trajectory_length.cpp ate.cpp rpe.cpp umbmark.cpp cross_track.cpp drift.cpp
  DEPS ab_geom Eigen3::Eigen)
