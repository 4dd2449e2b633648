# robot/rng: seed derivation and the per-episode generator.
ab_module(rng SOURCES rng.cpp random_streams.cpp)
