# core/scenario: YAML schema, defaults, validation, matrix, seeded randomisation.
ab_module(scenario SOURCES placeholder.cpp DEPS ab_rng ab_geom yaml-cpp)
